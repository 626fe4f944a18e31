// Shared plumbing of the Gmsh generators (not part of the public mesh API): the session that
// serialises Gmsh's process-wide state, error translation, options that changed names, extraction.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/mesh.hpp"
#include "mesh/plate_meshes.hpp"
#include "mesh/remesh.hpp"

namespace bfsi::mesh::detail {

/// Gmsh keeps one model per process: a session serialises its use and finalizes on exit. Gmsh sets
/// OpenMP's thread count to its General.NumThreads (1); the session puts the caller's back.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& mutex();
  std::lock_guard<std::mutex> lock_;
  int threads_ = 1;
};

/// Gmsh's last error message, or "unknown Gmsh error".
std::string last_gmsh_error();

/// Runs a Gmsh call sequence and turns its failures into bfsi errors.
template <class F>
void gmsh_call(const std::string& what, F&& f) {
  try {
    f();
  } catch (const core::InputError&) {
    throw;
  } catch (const core::RuntimeError&) {
    throw;
  } catch (...) {
    throw core::RuntimeError(fmt::format("Gmsh failed to {}: {}", what, last_gmsh_error()));
  }
}

/// Sets an option that changed name between Gmsh versions: the first name that Gmsh accepts wins.
void set_option(std::initializer_list<const char*> names, double value);
/// The same for the options of a mesh-size field; throws when no name is known.
void set_field_numbers(int field, std::initializer_list<const char*> names, const std::vector<double>& values);
void set_field_number(int field, std::initializer_list<const char*> names, double value);

/// One answer of gmsh::model::mesh::getElements: element types, and per type the element tags and
/// their nodes (tags[t].size() * nodes-per-element of types[t] node tags in nodes[t]).
struct GmshElements {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
};

/// A physical group one dimension below the cells, with the elements of each of its entities.
struct GmshGroup {
  std::string name;  ///< empty: the patch is called patch_<tag>
  int tag = 0;
  std::vector<GmshElements> entities;
};

/// What Gmsh's API returns for a mesh, as plain arrays: the input of mesh_from_gmsh.
struct GmshArrays {
  int dim = 0;                         ///< dimension of the cells (2 or 3)
  std::vector<std::size_t> node_tags;  ///< every node of the model
  std::vector<double> coords;          ///< x, y, z of each node of node_tags
  GmshElements cells;                  ///< the elements of dimension `dim`
  std::vector<GmshGroup> groups;       ///< the physical groups of dimension dim - 1
};

/// Converts what Gmsh returned into MeshData (only the nodes the cells use, numbered in order of use;
/// cell_tags and bface_tags keep the element tags). Throws core::InputError, naming `source` and the
/// element, for an unsupported element type, an element on a node the model does not define, a
/// node defined twice, and a 2D mesh off the plane z = const; core::LogicError if the arrays break
/// getElements' contract.
MeshData mesh_from_gmsh(const GmshArrays& arrays, const std::string& source);

/// Copies the current Gmsh model's mesh into MeshData; `source` names it in errors.
MeshData extract_model(const std::string& source);
/// Writes the current model to `write_to` (.msh 2.2 when the extension is .msh); nothing if empty.
void write_model(const std::filesystem::path& write_to);
/// A named physical group of entities of dimension `dim`.
int physical(int dim, const std::vector<int>& tags, const std::string& name);

}  // namespace bfsi::mesh::detail

/// The module's implementations of the Gmsh functions of the mesh API (mesh/gmsh_module.hpp), which
/// forward to them through the module's table.
namespace bfsi::mesh::gmsh_backend {

MeshData read_msh(const std::filesystem::path& file);
MeshData generate_box(const BoxSpec& spec, const std::filesystem::path& write_to);
MeshData generate_channel_cylinder(const ChannelCylinderSpec& spec, const std::filesystem::path& write_to);
MeshData generate_naca0012(const AirfoilSpec& spec, const std::filesystem::path& write_to);
void write_msh_extruded(const MeshData& data, double thickness, const std::filesystem::path& file);
MeshData generate_square_flap(const SquareFlapSpec& spec, const std::filesystem::path& write_to);
MeshData generate_turek_hron(const TurekHronSpec& spec, const std::filesystem::path& write_to);
MeshData generate_capsule_strip(const CapsuleStripSpec& spec, const std::filesystem::path& write_to);
MeshData remesh(const Mesh& current, const RemeshOptions& options);

}  // namespace bfsi::mesh::gmsh_backend
