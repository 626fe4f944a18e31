// The Gmsh module: every function that needs Gmsh lives in libbfsi_gmsh.so, opened on first use, so
// that a process that generates and reads no mesh never loads Gmsh (and OpenCASCADE behind it).
#pragma once

#include <filesystem>

#include "mesh/gmsh_io.hpp"
#include "mesh/plate_meshes.hpp"
#include "mesh/remesh.hpp"

namespace bfsi::mesh {

/// The entry points of the module: the Gmsh functions of gmsh_io.hpp, plate_meshes.hpp and
/// remesh.hpp, which forward to this table. The first fields let the loader refuse a module of
/// another build.
struct GmshModule {
  int abi_version;
  std::size_t table_size;
  std::size_t mesh_data_size;
  MeshData (*read_msh)(const std::filesystem::path& file);
  MeshData (*generate_box)(const BoxSpec& spec, const std::filesystem::path& write_to);
  MeshData (*generate_channel_cylinder)(const ChannelCylinderSpec& spec, const std::filesystem::path& write_to);
  MeshData (*generate_naca0012)(const AirfoilSpec& spec, const std::filesystem::path& write_to);
  void (*write_msh_extruded)(const MeshData& data, double thickness, const std::filesystem::path& file);
  MeshData (*generate_square_flap)(const SquareFlapSpec& spec, const std::filesystem::path& write_to);
  MeshData (*generate_turek_hron)(const TurekHronSpec& spec, const std::filesystem::path& write_to);
  MeshData (*generate_capsule_strip)(const CapsuleStripSpec& spec, const std::filesystem::path& write_to);
  MeshData (*remesh)(const Mesh& current, const RemeshOptions& options);
};

/// Raised with every change of GmshModule or of the types it passes.
inline constexpr int k_gmsh_module_abi = 1;
/// The C symbol of the module that returns its table.
inline constexpr const char* k_gmsh_module_symbol = "bfsi_gmsh_module";
/// The environment variable that names the module file, instead of the search beside the executable.
inline constexpr const char* k_gmsh_module_variable = "BFSI_GMSH_MODULE";

/// The module, opened on the first call (thread-safe): the file named by $BFSI_GMSH_MODULE if set,
/// else libbfsi_gmsh.so beside the executable, else the one of the build tree. Throws
/// core::RuntimeError naming the files tried when none can be opened.
const GmshModule& gmsh_module();

}  // namespace bfsi::mesh
