# The mesh library links no Gmsh: the functions that need it are in the module libbfsi_gmsh.so,
# opened on first use (mesh/gmsh_module.hpp), so that a run without a mesh starts fast.
bfsi_add_library(mesh
  SOURCES mesh.cpp quality.cpp gmsh_io_common.cpp gmsh_convert.cpp gmsh_module.cpp mesh_case.cpp rbf_deformation.cpp
          motion_quality.cpp remap.cpp remesh_common.cpp flat_plate.cpp plot3d.cpp mesh_checkpoint.cpp
  DEPS bfsi_io ${CMAKE_DL_LIBS})
# The module is built beside the bfsi executable, where the loader looks first; the build tree's
# path is the fallback for the tests and benchmarks.
set(BFSI_GMSH_MODULE_DIR ${PROJECT_BINARY_DIR}/src/cli)
set_source_files_properties(gmsh_module.cpp PROPERTIES
  COMPILE_DEFINITIONS BFSI_GMSH_MODULE_BUILD_PATH="${BFSI_GMSH_MODULE_DIR}/libbfsi_gmsh.so")

# The module carries its own copy of what it uses of the mesh, io and core libraries, which must
# therefore be position-independent; it exports only its table (bfsi_gmsh_module).
set_target_properties(bfsi_core bfsi_io bfsi_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(bfsi_gmsh_module MODULE gmsh_io.cpp plate_meshes.cpp remesh.cpp gmsh_module_entry.cpp)
set_target_properties(bfsi_gmsh_module PROPERTIES OUTPUT_NAME bfsi_gmsh LIBRARY_OUTPUT_DIRECTORY ${BFSI_GMSH_MODULE_DIR}
                                                  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# OpenMP only for GmshSession, which puts back the thread count that gmsh::initialize resets.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(bfsi_gmsh_module PRIVATE bfsi_mesh bfsi_gmsh OpenMP::OpenMP_CXX)
target_link_options(bfsi_gmsh_module PRIVATE -Wl,--exclude-libs,ALL)
if(NOT BFSI_SANITIZE)
  target_link_options(bfsi_gmsh_module PRIVATE -Wl,--no-undefined)
endif()
