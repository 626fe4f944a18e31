// Meshes as checkpoint records.
#include "mesh/mesh_checkpoint.hpp"

#include <fmt/format.h>

#include <exception>
#include <limits>

#include "core/error.hpp"

namespace bfsi::mesh {
namespace {

/// A count of at most `limit` items (a corrupt file is an error, not an allocation to try).
std::size_t read_count(io::CheckpointReader& in, std::int64_t limit, const char* what) {
  const std::int64_t n = in.integer();
  if (n < 0 || n > limit) in.fail(fmt::format("the checkpoint's mesh is corrupt ({} {})", n, what));
  return static_cast<std::size_t>(n);
}

Index read_index(io::CheckpointReader& in) {
  const std::int64_t v = in.integer();
  if (v < -1 || v > std::numeric_limits<Index>::max()) in.fail("the checkpoint's mesh is corrupt (an index)");
  return static_cast<Index>(v);
}

constexpr std::int64_t kLimit = std::int64_t{1} << 31;

}  // namespace

MeshData mesh_data(const Mesh& mesh) {
  MeshData data;
  data.dim = mesh.dim();
  data.source = mesh.source();
  data.nodes = mesh.nodes();
  for (Index c = 0; c < mesh.n_cells(); ++c) data.add_cell(mesh.cell_type(c), mesh.cell_nodes(c));
  for (const Patch& p : mesh.patches()) data.patch_names.push_back(p.name);
  for (Index f = mesh.n_interior_faces(); f < mesh.n_faces(); ++f) {
    data.add_boundary_face(mesh.face_patch(f), mesh.face_nodes(f));
  }
  data.cell_tags = mesh.cell_tags();
  return data;
}

void save_mesh(io::CheckpointWriter& out, const Mesh& mesh) {
  const MeshData data = mesh_data(mesh);
  out.tag("mesh");
  out.integer(data.dim);
  out.text(data.source);
  out.integer(static_cast<std::int64_t>(data.nodes.size()));
  out.vectors(data.nodes);
  out.integer(data.n_cells());
  for (const CellType type : data.cell_types) out.integer(static_cast<std::int64_t>(type));
  out.integer(static_cast<std::int64_t>(data.cell_nodes.size()));
  for (const Index v : data.cell_nodes) out.integer(v);
  out.integer(static_cast<std::int64_t>(data.patch_names.size()));
  for (const std::string& name : data.patch_names) out.text(name);
  out.integer(static_cast<std::int64_t>(data.bface_patch.size()));
  for (std::size_t b = 0; b < data.bface_patch.size(); ++b) {
    out.integer(data.bface_patch[b]);
    out.integer(data.bface_offsets[b + 1] - data.bface_offsets[b]);
    for (Index k = data.bface_offsets[b]; k < data.bface_offsets[b + 1]; ++k) {
      out.integer(data.bface_nodes[static_cast<std::size_t>(k)]);
    }
  }
  out.integer(static_cast<std::int64_t>(data.cell_tags.size()));
  for (const std::size_t tag : data.cell_tags) out.integer(static_cast<std::int64_t>(tag));
}

Mesh load_mesh(io::CheckpointReader& in) {
  in.read_tag("mesh");
  MeshData data;
  data.dim = static_cast<int>(in.integer());
  if (data.dim != 2 && data.dim != 3) in.fail(fmt::format("the checkpoint's mesh is corrupt (dimension {})", data.dim));
  data.source = in.text();
  const std::size_t node_count = read_count(in, kLimit, "nodes");
  data.nodes = in.vectors(node_count, "the mesh's nodes");
  const std::size_t n_cells = read_count(in, kLimit, "cells");
  for (std::size_t c = 0; c < n_cells; ++c) {
    const std::int64_t type = in.integer();
    if (type < 0 || type > static_cast<std::int64_t>(CellType::hexahedron)) {
      in.fail("the checkpoint's mesh is corrupt (a cell type)");
    }
    data.cell_types.push_back(static_cast<CellType>(type));
    data.cell_offsets.push_back(data.cell_offsets.back() + n_nodes(static_cast<CellType>(type)));
  }
  const std::size_t n_cell_nodes = read_count(in, kLimit, "cell nodes");
  if (n_cell_nodes != static_cast<std::size_t>(data.cell_offsets.back())) {
    in.fail("the checkpoint's mesh is corrupt (its cells' nodes)");
  }
  data.cell_nodes.resize(n_cell_nodes);
  for (Index& v : data.cell_nodes) v = read_index(in);
  const std::size_t n_patches = read_count(in, kLimit, "patches");
  for (std::size_t p = 0; p < n_patches; ++p) data.patch_names.push_back(in.text());
  const std::size_t n_bfaces = read_count(in, kLimit, "boundary faces");
  std::vector<Index> face;
  for (std::size_t b = 0; b < n_bfaces; ++b) {
    const Index patch = read_index(in);
    const std::size_t n = read_count(in, 4, "nodes of a boundary face");
    if (patch < 0 || static_cast<std::size_t>(patch) >= n_patches) {
      in.fail("the checkpoint's mesh is corrupt (a boundary face's patch)");
    }
    face.resize(n);
    for (Index& v : face) v = read_index(in);
    data.add_boundary_face(patch, face);
  }
  const std::size_t n_tags = read_count(in, kLimit, "cell tags");
  for (std::size_t c = 0; c < n_tags; ++c) data.cell_tags.push_back(static_cast<std::size_t>(in.integer()));
  try {
    return Mesh(data);
  } catch (const std::exception& e) {
    in.fail(fmt::format("the checkpoint's mesh cannot be rebuilt: {}", e.what()));
  }
}

}  // namespace bfsi::mesh
