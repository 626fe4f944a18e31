// Opens the Gmsh module on first use; the Gmsh functions of the mesh API forward to its table.
#include "mesh/gmsh_module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"

namespace bfsi::mesh {

namespace {

constexpr const char* k_module_file = "libbfsi_gmsh.so";

/// The candidate files, in order: the environment's alone if set; else beside the executable, then
/// the build tree's (tests and benchmarks run from other folders than the CLI).
std::vector<std::filesystem::path> candidates() {
  if (const char* named = std::getenv(k_gmsh_module_variable); named != nullptr && *named != '\0') return {named};
  std::vector<std::filesystem::path> out;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) out.push_back(exe.parent_path() / k_module_file);
#ifdef BFSI_GMSH_MODULE_BUILD_PATH
  if (out.empty() || out.front() != BFSI_GMSH_MODULE_BUILD_PATH) out.emplace_back(BFSI_GMSH_MODULE_BUILD_PATH);
#endif
  return out;
}

const GmshModule& open_module() {
  std::string tried;
  for (const std::filesystem::path& file : candidates()) {
    if (!tried.empty()) tried += "; ";
    if (!std::filesystem::exists(file)) {
      tried += file.string() + ": not found";
      continue;
    }
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += dlerror();
      continue;
    }
    using Entry = const GmshModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, k_gmsh_module_symbol));
    const GmshModule* table = entry != nullptr ? entry() : nullptr;
    if (table == nullptr || table->abi_version != k_gmsh_module_abi || table->table_size != sizeof(GmshModule) ||
        table->mesh_data_size != sizeof(MeshData)) {
      dlclose(handle);
      tried += file.string() + ": not a Gmsh module of this build of bfsi";
      continue;
    }
    return *table;  // kept open until the process ends: Gmsh finalizes at exit
  }
  throw core::RuntimeError(
      fmt::format("cannot load the Gmsh module, needed to generate or read meshes ({}); set {} "
                  "to the path of {}",
                  tried, k_gmsh_module_variable, k_module_file));
}

}  // namespace

const GmshModule& gmsh_module() {
  static const GmshModule& module = open_module();  // a failed open throws and is tried again next time
  return module;
}

MeshData read_msh(const std::filesystem::path& file) {
  return gmsh_module().read_msh(file);
}

MeshData generate_box(const BoxSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_box(spec, write_to);
}

MeshData generate_channel_cylinder(const ChannelCylinderSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_channel_cylinder(spec, write_to);
}

MeshData generate_naca0012(const AirfoilSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_naca0012(spec, write_to);
}

void write_msh_extruded(const MeshData& data, double thickness, const std::filesystem::path& file) {
  gmsh_module().write_msh_extruded(data, thickness, file);
}

MeshData generate_square_flap(const SquareFlapSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_square_flap(spec, write_to);
}

MeshData generate_turek_hron(const TurekHronSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_turek_hron(spec, write_to);
}

MeshData generate_capsule_strip(const CapsuleStripSpec& spec, const std::filesystem::path& write_to) {
  return gmsh_module().generate_capsule_strip(spec, write_to);
}

MeshData remesh(const Mesh& current, const RemeshOptions& options) {
  return gmsh_module().remesh(current, options);
}

}  // namespace bfsi::mesh
