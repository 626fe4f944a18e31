bfsi_add_test(test_fv_kernels
  SOURCES test_flux.cpp test_boundary.cpp test_solver.cpp test_structure.cpp
  DEPS bfsi_fluid
  LABELS unit)
bfsi_add_test(test_fv_verification
  SOURCES test_vortex.cpp test_shock_tube.cpp test_ns_mms.cpp
  DEPS bfsi_fluid
  LABELS verification)
bfsi_add_test(test_fv_naca_short
  SOURCES test_naca_short.cpp
  DEPS bfsi_fluid
  LABELS verification)
bfsi_add_test(test_fv_naca
  SOURCES test_naca.cpp
  DEPS bfsi_fluid
  LABELS validation
  TIMEOUT 3600)
bfsi_add_test(test_fv_low_mach
  SOURCES test_low_mach.cpp
  DEPS bfsi_fluid
  LABELS verification)
bfsi_add_test(test_fv_low_mach_open
  SOURCES test_low_mach_open.cpp
  DEPS bfsi_fluid
  LABELS open)
