# The finite-volume solver's part of the fluid library.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nanoflann REQUIRED)  # header-only k-d tree of the wall distance (Debian libnanoflann-dev)
list(APPEND BFSI_FLUID_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/flux.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flow_state.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary_conditions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gradients.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spatial_residual.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pseudo_time.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pseudo_time_solver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/discretisation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/time_integrators.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loads.cpp
  ${CMAKE_CURRENT_LIST_DIR}/probes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/block_system.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exact_riemann.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ale.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fv_fluid_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transfer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plate_interface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wall_distance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/turbulence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/turbulence_transport.cpp)
list(APPEND BFSI_FLUID_DEPS OpenMP::OpenMP_CXX nanoflann::nanoflann)
