bfsi_add_library(mesh
  SOURCES mesh.cpp quality.cpp gmsh_io.cpp mesh_case.cpp
  DEPS bfsi_io bfsi_gmsh)
