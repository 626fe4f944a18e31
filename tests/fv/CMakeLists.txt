bfsi_add_test(test_fv_kernels
  SOURCES test_flux.cpp test_boundary.cpp test_solver.cpp
  DEPS bfsi_fluid
  LABELS unit)
bfsi_add_test(test_fv_verification
  SOURCES test_vortex.cpp
  DEPS bfsi_fluid
  LABELS verification)
