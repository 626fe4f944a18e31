# Tests of the DOE library: designs, analysis against textbook examples, the paper's strip case.
bfsi_add_test(test_doe_unit
  SOURCES test_designs.cpp test_analysis.cpp
  DEPS bfsi_doe
  LABELS unit)
