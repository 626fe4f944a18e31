bfsi_add_test(test_io SOURCES test_schema.cpp test_enum_registry.cpp test_files.cpp test_checkpoint.cpp DEPS bfsi_io LABELS unit)
