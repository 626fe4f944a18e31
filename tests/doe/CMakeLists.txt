# Tests of the DOE library: designs, analysis against textbook examples, the paper's strip case.
bfsi_add_test(test_doe_unit
  SOURCES test_designs.cpp test_analysis.cpp test_inverse_optimize.cpp
  DEPS bfsi_doe
  LABELS unit)
bfsi_add_test(test_doe_sensitivity_unit
  SOURCES test_sensitivity.cpp
  DEPS bfsi_doe
  LABELS unit)
bfsi_add_test(test_doe_sensitivity_verification
  SOURCES test_sensitivity_verification.cpp
  DEPS bfsi_doe
  LABELS verification)
bfsi_add_test(test_doe_paper
  SOURCES test_paper_strip.cpp
  DEPS bfsi_doe
  LABELS verification)
# The doe library stays independent of the simulator: no include of mesh, structure, body, fluid,
# coupling or sim in src/doe.
add_test(NAME doe.independent_of_simulator
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src/doe -P ${CMAKE_CURRENT_SOURCE_DIR}/check_independent.cmake)
set_tests_properties(doe.independent_of_simulator PROPERTIES LABELS unit)
bfsi_add_test(test_doe_cli
  SOURCES test_doe_cli.cpp
  DEPS bfsi_io
  LABELS unit)
target_compile_definitions(test_doe_cli PRIVATE BFSI_EXECUTABLE="$<TARGET_FILE:bfsi>")
add_dependencies(test_doe_cli bfsi)
bfsi_add_test(test_doe_sensitivity_cli
  SOURCES test_sensitivity_cli.cpp
  DEPS bfsi_io
  LABELS unit)
target_compile_definitions(test_doe_sensitivity_cli PRIVATE BFSI_EXECUTABLE="$<TARGET_FILE:bfsi>")
add_dependencies(test_doe_sensitivity_cli bfsi)
