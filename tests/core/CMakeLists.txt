bfsi_add_test(test_core SOURCES test_strings.cpp test_progress.cpp DEPS bfsi_core LABELS unit)
