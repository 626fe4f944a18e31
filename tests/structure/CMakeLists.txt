# Strip structure: unit tests (modes, integrators, the models behind the interface) and
# verification against closed forms and published elastica values.
bfsi_add_test(test_structure
  SOURCES test_modes.cpp test_modal_step.cpp test_modal_strip.cpp test_nonlinear_strip.cpp test_strip_cases.cpp
  DEPS bfsi_structure
  LABELS unit)
bfsi_add_test(test_structure_verification
  SOURCES test_strip_verification.cpp
  DEPS bfsi_structure
  LABELS verification)
