bfsi_add_test(test_mesh
  SOURCES test_mesh.cpp test_flat_plate_mesh.cpp test_mesh_errors.cpp test_plot3d.cpp
  DEPS bfsi_mesh
  LABELS unit)

bfsi_add_test(test_plate_meshes
  SOURCES test_plate_meshes.cpp
  DEPS bfsi_mesh
  LABELS unit)

bfsi_add_test(test_rbf_deformation
  SOURCES test_rbf_deformation.cpp
  DEPS bfsi_mesh
  LABELS unit)

bfsi_add_test(test_mesh_motion
  SOURCES test_mesh_motion.cpp
  DEPS bfsi_mesh
  LABELS verification)

bfsi_add_test(test_remap
  SOURCES test_remap.cpp
  DEPS bfsi_mesh
  LABELS unit)

bfsi_add_test(test_remesh
  SOURCES test_remesh.cpp
  DEPS bfsi_mesh
  LABELS unit)

bfsi_add_test(test_mesh_checkpoint
  SOURCES test_mesh_checkpoint.cpp
  DEPS bfsi_mesh
  LABELS unit)
