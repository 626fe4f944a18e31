// The conversion of the arrays Gmsh's API returns into MeshData: no Gmsh call, so it lives in the mesh
// library (the fuzz harness fuzz_msh and the broken-mesh tests call it without the Gmsh module).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "core/error.hpp"
#include "core/log.hpp"
#include "mesh/gmsh_internal.hpp"

namespace bfsi::mesh::detail {

namespace {

bool cell_type_of(int gmsh_type, CellType& type) {
  switch (gmsh_type) {
    case 2:
      type = CellType::triangle;
      return true;
    case 3:
      type = CellType::quadrilateral;
      return true;
    case 4:
      type = CellType::tetrahedron;
      return true;
    case 5:
      type = CellType::hexahedron;
      return true;
    case 6:
      type = CellType::prism;
      return true;
    case 7:
      type = CellType::pyramid;
      return true;
    default:
      return false;
  }
}

int nodes_of_gmsh_type(int gmsh_type) {
  switch (gmsh_type) {
    case 1:
      return 2;
    case 2:
      return 3;
    case 3:
      return 4;
    case 4:
      return 4;
    case 5:
      return 8;
    case 6:
      return 6;
    case 7:
      return 5;
    default:
      return -1;
  }
}

}  // namespace

namespace {

/// Index of each node tag in GmshArrays::node_tags: a dense table for Gmsh's usual (nearly)
/// contiguous numbering, a hash map for sparse tags, so that one huge tag cannot exhaust memory.
class NodeTagIndex {
 public:
  NodeTagIndex(const std::vector<std::size_t>& tags, const std::string& source) {
    std::size_t max_tag = 0;
    for (std::size_t t : tags) max_tag = std::max(max_tag, t);
    dense_ = max_tag <= 4 * tags.size() + 1024;
    if (dense_) position_.assign(max_tag + 1, k_none);
    for (std::size_t k = 0; k < tags.size(); ++k) {
      const std::size_t tag = tags[k];
      BFSI_REQUIRE(tag > 0, core::InputError(fmt::format("{}: node tag 0 (tags start at 1)", source)));
      std::size_t& slot = dense_ ? position_[tag] : sparse_.try_emplace(tag, k_none).first->second;
      BFSI_REQUIRE(slot == k_none, core::InputError(fmt::format("{}: node {} is defined twice", source, tag)));
      slot = k;
    }
  }
  /// Position of `tag` in node_tags, or k_none.
  std::size_t find(std::size_t tag) const {
    if (dense_) return tag < position_.size() ? position_[tag] : k_none;
    const auto it = sparse_.find(tag);
    return it == sparse_.end() ? k_none : it->second;
  }
  static constexpr std::size_t k_none = std::numeric_limits<std::size_t>::max();

 private:
  bool dense_ = true;
  std::vector<std::size_t> position_;
  std::unordered_map<std::size_t, std::size_t> sparse_;
};

/// Checks getElements' contract: one node list of the right length per element type.
void check_block(const GmshElements& block, std::size_t t, int nodes_per_element) {
  BFSI_REQUIRE(block.tags.size() == block.types.size() && block.nodes.size() == block.types.size(),
               core::LogicError("mesh_from_gmsh: types, tags and nodes of different lengths"));
  BFSI_REQUIRE(nodes_per_element < 0 ||
                   block.nodes[t].size() == block.tags[t].size() * static_cast<std::size_t>(nodes_per_element),
               core::LogicError(fmt::format("mesh_from_gmsh: {} nodes for {} elements of type {}",
                                            block.nodes[t].size(), block.tags[t].size(), block.types[t])));
}

}  // namespace

MeshData mesh_from_gmsh(const GmshArrays& arrays, const std::string& source) {
  BFSI_REQUIRE(arrays.dim == 2 || arrays.dim == 3, core::InputError(fmt::format("{}: no 2D or 3D elements", source)));
  BFSI_REQUIRE(!arrays.node_tags.empty(), core::InputError(fmt::format("{}: the mesh has no nodes", source)));
  BFSI_REQUIRE(arrays.coords.size() == 3 * arrays.node_tags.size(),
               core::LogicError(fmt::format("mesh_from_gmsh: {} coordinates for {} nodes", arrays.coords.size(),
                                            arrays.node_tags.size())));
  const NodeTagIndex positions(arrays.node_tags, source);

  MeshData data;
  data.dim = arrays.dim;
  data.source = source;
  // MeshData numbers the nodes the cells use in the order the cells use them.
  std::unordered_map<std::size_t, Index> index_of;
  std::vector<std::size_t> position_of_index;
  auto node_index = [&](std::size_t tag, std::size_t element) {
    const auto [it, inserted] = index_of.try_emplace(tag, static_cast<Index>(position_of_index.size()));
    if (inserted) {
      const std::size_t k = positions.find(tag);
      BFSI_REQUIRE(k != NodeTagIndex::k_none,
                   core::InputError(fmt::format("{}: element {} is on node {}, which the file does not define", source,
                                                element, tag)));
      position_of_index.push_back(k);
    }
    return it->second;
  };

  std::vector<Index> local;
  for (std::size_t t = 0; t < arrays.cells.types.size(); ++t) {
    CellType type{};
    if (!cell_type_of(arrays.cells.types[t], type)) {
      check_block(arrays.cells, t, -1);
      BFSI_REQUIRE(arrays.cells.tags[t].empty(),
                   core::InputError(fmt::format("{}: element {} has type {}, which is not supported (linear "
                                                "elements only)",
                                                source, arrays.cells.tags[t].front(), arrays.cells.types[t])));
      continue;
    }
    const auto nn = static_cast<std::size_t>(n_nodes(type));
    check_block(arrays.cells, t, static_cast<int>(nn));
    for (std::size_t e = 0; e < arrays.cells.tags[t].size(); ++e) {
      const std::size_t element = arrays.cells.tags[t][e];
      local.clear();
      for (std::size_t k = 0; k < nn; ++k) local.push_back(node_index(arrays.cells.nodes[t][e * nn + k], element));
      data.add_cell(type, local);
      data.cell_tags.push_back(element);
    }
  }

  for (const GmshGroup& group : arrays.groups) {
    const Index patch = data.patch_id(group.name.empty() ? fmt::format("patch_{}", group.tag) : group.name);
    for (const GmshElements& block : group.entities) {
      for (std::size_t t = 0; t < block.types.size(); ++t) {
        // Only faces of the cells: lines in 2D, triangles and quadrilaterals in 3D.
        const int type = block.types[t];
        const bool face = arrays.dim == 2 ? type == 1 : (type == 2 || type == 3);
        check_block(block, t, face ? nodes_of_gmsh_type(type) : -1);
        if (!face) continue;
        const auto nn = static_cast<std::size_t>(nodes_of_gmsh_type(type));
        for (std::size_t e = 0; e < block.tags[t].size(); ++e) {
          local.clear();
          for (std::size_t k = 0; k < nn; ++k) {
            const std::size_t tag = block.nodes[t][e * nn + k];
            const auto it = index_of.find(tag);
            BFSI_REQUIRE(it != index_of.end(),
                         core::InputError(fmt::format("{}: element {} of patch '{}' is on node {}, which no cell "
                                                      "uses: it is no face of the mesh",
                                                      source, block.tags[t][e], data.patch_names[patch], tag)));
            local.push_back(it->second);
          }
          data.add_boundary_face(patch, local);
          data.bface_tags.push_back(block.tags[t][e]);
        }
      }
    }
  }

  data.nodes.resize(position_of_index.size());
  for (std::size_t i = 0; i < position_of_index.size(); ++i) {
    const std::size_t k = position_of_index[i];
    data.nodes[i] = Vector3(arrays.coords[3 * k], arrays.coords[3 * k + 1], arrays.coords[3 * k + 2]);
  }
  if (data.dim == 2) {
    for (Vector3& x : data.nodes) {
      BFSI_REQUIRE(std::abs(x.z() - data.nodes.front().z()) < 1e-12 * (1.0 + std::abs(x.x()) + std::abs(x.y())),
                   core::InputError(fmt::format("{}: a 2D mesh must lie in a plane z = const", source)));
      x.z() = 0.0;
    }
  }
  return data;
}

}  // namespace bfsi::mesh::detail
