bfsi_add_test(test_cli SOURCES test_cli.cpp DEPS bfsi_core LABELS unit)
target_compile_definitions(test_cli PRIVATE BFSI_EXECUTABLE="$<TARGET_FILE:bfsi>")
add_dependencies(test_cli bfsi)
