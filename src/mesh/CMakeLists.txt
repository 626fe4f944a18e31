bfsi_add_library(mesh
  SOURCES mesh.cpp quality.cpp gmsh_io.cpp plate_meshes.cpp mesh_case.cpp rbf_deformation.cpp motion_quality.cpp remap.cpp
          remesh.cpp
          flat_plate.cpp
  DEPS bfsi_io bfsi_gmsh)
# OpenMP only for GmshSession, which puts back the thread count that gmsh::initialize resets.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(bfsi_mesh PRIVATE OpenMP::OpenMP_CXX)
