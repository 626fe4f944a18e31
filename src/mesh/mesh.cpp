// Unstructured mixed-element mesh: face matching, patch ordering and finite-volume metrics.
#include "mesh/mesh.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"

namespace bfsi::mesh {

namespace {

using FaceKey = std::array<Index, 4>;

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::size_t h = 1469598103934665603ull;
    for (Index v : key) h = (h ^ static_cast<std::size_t>(static_cast<std::uint32_t>(v))) * 1099511628211ull;
    return h;
  }
};

FaceKey make_key(std::span<const Index> nodes) {
  BFSI_REQUIRE(nodes.size() >= 2 && nodes.size() <= 4,
               core::LogicError(fmt::format("a face has {} nodes; 2 to 4 are supported", nodes.size())));
  FaceKey key{-1, -1, -1, -1};
  std::copy(nodes.begin(), nodes.end(), key.begin());
  std::sort(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(nodes.size()));
  return key;
}

/// "(0.5, 0.25)" in 2D, "(0.5, 0.25, 1)" in 3D: where a cell or face sits, for errors.
std::string position(const std::vector<Vector3>& nodes, std::span<const Index> of, int dim) {
  Vector3 mean = Vector3::Zero();
  for (Index v : of) mean += nodes[static_cast<std::size_t>(v)];
  mean /= static_cast<double>(std::max<std::size_t>(1, of.size()));
  return dim == 2 ? fmt::format("({:.6g}, {:.6g})", mean.x(), mean.y())
                  : fmt::format("({:.6g}, {:.6g}, {:.6g})", mean.x(), mean.y(), mean.z());
}

std::string prefix(const std::string& source) {
  return source.empty() ? std::string() : source + ": ";
}

/// The name of a cell or boundary face: its element tag in the mesh file if known, else its index.
std::string element_name(const std::vector<std::size_t>& tags, std::size_t n, Index i, const char* fallback) {
  return tags.size() == n ? fmt::format("element {}", tags[static_cast<std::size_t>(i)])
                          : fmt::format("{} {}", fallback, i);
}

/// True if a node appears twice in `nodes` (a handful: no allocation).
bool has_repeated_node(std::span<const Index> nodes) {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (nodes[i] == nodes[j]) return true;
    }
  }
  return false;
}

/// True if two lists of distinct nodes hold the same nodes.
bool same_node_set(std::span<const Index> a, std::span<const Index> b) {
  return a.size() == b.size() &&
         std::all_of(a.begin(), a.end(), [&](Index v) { return std::find(b.begin(), b.end(), v) != b.end(); });
}

}  // namespace

std::string to_string(CellType type) {
  switch (type) {
    case CellType::triangle:
      return "triangle";
    case CellType::quadrilateral:
      return "quadrilateral";
    case CellType::tetrahedron:
      return "tetrahedron";
    case CellType::prism:
      return "prism";
    case CellType::pyramid:
      return "pyramid";
    case CellType::hexahedron:
      return "hexahedron";
  }
  return "unknown";
}

int n_nodes(CellType type) {
  switch (type) {
    case CellType::triangle:
      return 3;
    case CellType::quadrilateral:
      return 4;
    case CellType::tetrahedron:
      return 4;
    case CellType::prism:
      return 6;
    case CellType::pyramid:
      return 5;
    case CellType::hexahedron:
      return 8;
  }
  return 0;
}

int dimension(CellType type) {
  return type == CellType::triangle || type == CellType::quadrilateral ? 2 : 3;
}

const std::vector<std::vector<int>>& local_faces(CellType type) {
  // Gmsh node ordering; each face is a cyclic node list (orientation is fixed later from the metrics).
  static const std::vector<std::vector<int>> tri{{0, 1}, {1, 2}, {2, 0}};
  static const std::vector<std::vector<int>> quad{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  static const std::vector<std::vector<int>> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  static const std::vector<std::vector<int>> prism{{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}};
  static const std::vector<std::vector<int>> pyramid{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  switch (type) {
    case CellType::triangle:
      return tri;
    case CellType::quadrilateral:
      return quad;
    case CellType::tetrahedron:
      return tet;
    case CellType::prism:
      return prism;
    case CellType::pyramid:
      return pyramid;
    case CellType::hexahedron:
      return hex;
  }
  return tri;
}

void MeshData::add_cell(CellType type, std::span<const Index> nodes_of_cell) {
  BFSI_REQUIRE(static_cast<int>(nodes_of_cell.size()) == n_nodes(type),
               core::LogicError(
                   fmt::format("a {} needs {} nodes, got {}", to_string(type), n_nodes(type), nodes_of_cell.size())));
  cell_types.push_back(type);
  cell_nodes.insert(cell_nodes.end(), nodes_of_cell.begin(), nodes_of_cell.end());
  cell_offsets.push_back(static_cast<Index>(cell_nodes.size()));
}

void MeshData::add_boundary_face(Index patch, std::span<const Index> nodes_of_face) {
  bface_nodes.insert(bface_nodes.end(), nodes_of_face.begin(), nodes_of_face.end());
  bface_offsets.push_back(static_cast<Index>(bface_nodes.size()));
  bface_patch.push_back(patch);
}

Index MeshData::patch_id(const std::string& name) {
  const auto it = std::find(patch_names.begin(), patch_names.end(), name);
  if (it != patch_names.end()) return static_cast<Index>(it - patch_names.begin());
  patch_names.push_back(name);
  return static_cast<Index>(patch_names.size() - 1);
}

Mesh::Mesh(const MeshData& data)
    : dim_(data.dim), source_(data.source), nodes_(data.nodes), cell_types_(data.cell_types) {
  const std::string where = prefix(source_);
  BFSI_REQUIRE(dim_ == 2 || dim_ == 3, core::InputError(fmt::format("{}mesh dimension {} is not 2 or 3", where, dim_)));
  BFSI_REQUIRE(!cell_types_.empty(), core::InputError(fmt::format("{}the mesh has no cells", where)));
  BFSI_REQUIRE(data.cell_offsets.size() == cell_types_.size() + 1 &&
                   static_cast<std::size_t>(data.cell_offsets.back()) == data.cell_nodes.size(),
               core::LogicError("Mesh: cell_offsets do not match cell_types and cell_nodes"));
  cell_offsets_ = data.cell_offsets;
  cell_nodes_ = data.cell_nodes;
  if (data.cell_tags.size() == cell_types_.size()) cell_tags_ = data.cell_tags;
  for (Index c = 0; c < n_cells(); ++c) {
    const CellType type = cell_type(c);
    const auto first = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c)]);
    const auto last = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c) + 1]);
    BFSI_REQUIRE(last - first == static_cast<std::size_t>(mesh::n_nodes(type)),
                 core::LogicError(fmt::format("Mesh: a {} with {} nodes", to_string(type), last - first)));
    const auto name = [&] { return element_name(cell_tags_, cell_types_.size(), c, "cell"); };
    BFSI_REQUIRE(dimension(type) == dim_, core::InputError(fmt::format("{}{} is a {} in a {}D mesh: mixed dimensions",
                                                                       where, name(), to_string(type), dim_)));
    for (std::size_t k = first; k < last; ++k) {
      const Index v = cell_nodes_[k];
      BFSI_REQUIRE(v >= 0 && v < n_nodes(), core::InputError(fmt::format("{}{} ({}) is on node {} of {}", where, name(),
                                                                         to_string(type), v, n_nodes())));
    }
    BFSI_REQUIRE(!has_repeated_node(cell_nodes(c)),
                 core::InputError(
                     fmt::format("{}: a node appears twice among its nodes: degenerate element", describe_cell(c))));
  }

  // Match the faces of the cells: the first cell that lists a face owns it.
  struct RawFace {
    Index owner;
    Index neighbour;
    std::vector<Index> nodes;
  };
  std::vector<RawFace> raw;
  std::unordered_map<FaceKey, Index, FaceKeyHash> seen;
  seen.reserve(static_cast<std::size_t>(n_cells()) * 4);
  std::vector<Index> face_vertices;
  const auto same_nodes = [&](Index a, Index b) {
    return cell_type(a) == cell_type(b) && same_node_set(cell_nodes(a), cell_nodes(b));
  };
  for (Index c = 0; c < n_cells(); ++c) {
    const auto cn = cell_nodes(c);
    for (const auto& lf : local_faces(cell_type(c))) {
      face_vertices.clear();
      for (int l : lf) face_vertices.push_back(cn[static_cast<std::size_t>(l)]);
      const FaceKey key = make_key(face_vertices);
      auto [it, inserted] = seen.try_emplace(key, static_cast<Index>(raw.size()));
      if (inserted) {
        raw.push_back({c, -1, face_vertices});
        continue;
      }
      RawFace& face = raw[static_cast<std::size_t>(it->second)];
      for (Index other : {face.owner, face.neighbour}) {
        BFSI_REQUIRE(other < 0 || !same_nodes(other, c),
                     core::InputError(fmt::format("{}: the same nodes as {}: duplicate element", describe_cell(c),
                                                  element_name(cell_tags_, cell_types_.size(), other, "cell"))));
      }
      BFSI_REQUIRE(face.neighbour < 0,
                   core::InputError(
                       fmt::format("{}: its face at {} is also a face of {} and {}: more than two cells on one face "
                                   "(overlapping elements)",
                                   describe_cell(c), position(nodes_, face_vertices, dim_),
                                   element_name(cell_tags_, cell_types_.size(), face.owner, "cell"),
                                   element_name(cell_tags_, cell_types_.size(), face.neighbour, "cell"))));
      face.neighbour = c;
    }
  }

  // Boundary faces take the patch of the boundary element with the same nodes; a boundary element
  // must be a boundary face of the cells, and of one patch only.
  std::unordered_map<FaceKey, Index, FaceKeyHash> labelled;
  BFSI_REQUIRE(data.bface_offsets.size() == data.bface_patch.size() + 1,
               core::LogicError("Mesh: bface_offsets do not match bface_patch"));
  for (std::size_t b = 0; b + 1 < data.bface_offsets.size(); ++b) {
    const auto first = static_cast<std::size_t>(data.bface_offsets[b]);
    const auto last = static_cast<std::size_t>(data.bface_offsets[b + 1]);
    const auto face = std::span<const Index>(data.bface_nodes).subspan(first, last - first);
    const Index patch = data.bface_patch[b];
    BFSI_REQUIRE(
        patch >= 0 && static_cast<std::size_t>(patch) < data.patch_names.size(),
        core::LogicError(fmt::format("Mesh: boundary face {} of patch {} of {}", b, patch, data.patch_names.size())));
    const auto name = [&] {
      return fmt::format("{}{} of patch '{}'", where,
                         element_name(data.bface_tags, data.bface_patch.size(), static_cast<Index>(b), "boundary face"),
                         data.patch_names[static_cast<std::size_t>(patch)]);
    };
    const auto at = [&] { return position(nodes_, face, dim_); };
    for (Index v : face) {
      BFSI_REQUIRE(v >= 0 && v < n_nodes(),
                   core::InputError(fmt::format("{} is on node {} of {}", name(), v, n_nodes())));
    }
    const bool face_sized = dim_ == 2 ? face.size() == 2 : (face.size() == 3 || face.size() == 4);
    BFSI_REQUIRE(face_sized,
                 core::InputError(fmt::format("{} has {} nodes: not a face of a {}D mesh", name(), face.size(), dim_)));
    const FaceKey key = make_key(face);
    const auto match = seen.find(key);
    BFSI_REQUIRE(match != seen.end(),
                 core::InputError(fmt::format("{}, at {}, is no face of any cell: unmatched face", name(), at())));
    const RawFace& cell_face = raw[static_cast<std::size_t>(match->second)];
    BFSI_REQUIRE(
        cell_face.neighbour < 0,
        core::InputError(fmt::format("{}, at {}, lies between {} and {}: an interior face, not on the boundary", name(),
                                     at(), element_name(cell_tags_, cell_types_.size(), cell_face.owner, "cell"),
                                     element_name(cell_tags_, cell_types_.size(), cell_face.neighbour, "cell"))));
    const auto [it, inserted] = labelled.try_emplace(key, patch);
    BFSI_REQUIRE(inserted || it->second == patch,
                 core::InputError(fmt::format("{}, at {}, is also in patch '{}': a face belongs to one patch", name(),
                                              at(), data.patch_names[static_cast<std::size_t>(it->second)])));
  }
  std::vector<std::string> patch_names = data.patch_names;
  Index unassigned = -1;
  std::vector<std::pair<Index, Index>> boundary;  // (patch, raw face)
  std::vector<Index> interior;
  for (Index f = 0; f < static_cast<Index>(raw.size()); ++f) {
    const RawFace& face = raw[static_cast<std::size_t>(f)];
    if (face.neighbour >= 0) {
      interior.push_back(f);
      continue;
    }
    const auto it = labelled.find(make_key(face.nodes));
    Index patch = -1;
    if (it != labelled.end()) {
      patch = it->second;
    } else {
      if (unassigned < 0) {
        patch_names.push_back("unassigned");
        unassigned = static_cast<Index>(patch_names.size() - 1);
      }
      patch = unassigned;
    }
    boundary.emplace_back(patch, f);
  }
  std::stable_sort(boundary.begin(), boundary.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (unassigned >= 0) {
    const auto n =
        std::count_if(boundary.begin(), boundary.end(), [&](const auto& p) { return p.first == unassigned; });
    const auto first =
        std::find_if(boundary.begin(), boundary.end(), [&](const auto& p) { return p.first == unassigned; });
    const RawFace& face = raw[static_cast<std::size_t>(first->second)];
    // With named patches, a boundary face in none is a forgotten physical group or a face that does not
    // match its neighbour's (a gap, a hanging node): either way a wall where none was meant.
    BFSI_REQUIRE(data.patch_names.empty(),
                 core::InputError(fmt::format("{}: its face at {} is on the boundary but in no patch ({} such "
                                              "faces): a missing patch (physical group), or unmatched faces",
                                              describe_cell(face.owner), position(nodes_, face.nodes, dim_), n)));
    core::logger("mesh")->warn(
        "{}the mesh has no patches: its {} boundary faces, the first at {}, form patch "
        "'unassigned'",
        where, n, position(nodes_, face.nodes, dim_));
  }

  n_interior_ = static_cast<Index>(interior.size());
  std::vector<Index> order = interior;
  for (const auto& [patch, f] : boundary) order.push_back(f);
  face_offsets_.assign(1, 0);
  for (Index f : order) {
    const RawFace& face = raw[static_cast<std::size_t>(f)];
    owner_.push_back(face.owner);
    neighbour_.push_back(face.neighbour);
    face_nodes_.insert(face_nodes_.end(), face.nodes.begin(), face.nodes.end());
    face_offsets_.push_back(static_cast<Index>(face_nodes_.size()));
  }
  for (Index p = 0; p < static_cast<Index>(patch_names.size()); ++p) {
    Patch patch{patch_names[static_cast<std::size_t>(p)], n_interior_, 0};
    Index position = n_interior_;
    for (const auto& entry : boundary) {
      if (entry.first == p) {
        if (patch.n_faces == 0) patch.first_face = position;
        ++patch.n_faces;
      }
      ++position;
    }
    patches_.push_back(patch);
  }

  // Cell -> faces (CSR) with the orientation sign.
  std::vector<Index> count(static_cast<std::size_t>(n_cells()) + 1, 0);
  for (Index f = 0; f < n_faces(); ++f) {
    ++count[static_cast<std::size_t>(owner(f)) + 1];
    if (neighbour(f) >= 0) ++count[static_cast<std::size_t>(neighbour(f)) + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  cf_offsets_ = count;
  cf_faces_.assign(static_cast<std::size_t>(cf_offsets_.back()), 0);
  cf_signs_.assign(cf_faces_.size(), 0);
  std::vector<Index> fill(cf_offsets_.begin(), cf_offsets_.end() - 1);
  for (Index f = 0; f < n_faces(); ++f) {
    auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(owner(f))]++);
    cf_faces_[slot] = f;
    cf_signs_[slot] = 1;
    if (neighbour(f) >= 0) {
      slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(neighbour(f))]++);
      cf_faces_[slot] = f;
      cf_signs_[slot] = -1;
    }
  }
  compute_metrics();

  // A cell folded over its neighbour (an inverted element) lies on the same side of their shared
  // face as the neighbour: the face, pointing out of the owner, then points into both cells.
  for (Index f = 0; f < n_interior_; ++f) {
    const auto fn = face_nodes(f);
    Vector3 face_mean = Vector3::Zero();
    for (Index v : fn) face_mean += nodes_[static_cast<std::size_t>(v)];
    face_mean /= static_cast<double>(fn.size());
    Vector3 cell_mean = Vector3::Zero();
    const auto cn = cell_nodes(neighbour(f));
    for (Index v : cn) cell_mean += nodes_[static_cast<std::size_t>(v)];
    cell_mean /= static_cast<double>(cn.size());
    BFSI_REQUIRE(face_area(f).dot(cell_mean - face_mean) > 0.0,
                 core::InputError(fmt::format(
                     "{}: it lies on the same side of its face at {} as {}, which shares the face: inverted (folded) "
                     "or overlapping element",
                     describe_cell(neighbour(f)), position(nodes_, fn, dim_),
                     element_name(cell_tags_, cell_types_.size(), owner(f), "cell"))));
  }
}

std::string Mesh::describe_cell(Index c) const {
  return fmt::format("{}{} ({} at {})", prefix(source_), element_name(cell_tags_, cell_types_.size(), c, "cell"),
                     to_string(cell_type(c)), position(nodes_, cell_nodes(c), dim_));
}

std::span<const Index> Mesh::cell_nodes(Index c) const {
  const auto first = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c)]);
  const auto last = static_cast<std::size_t>(cell_offsets_[static_cast<std::size_t>(c) + 1]);
  return std::span<const Index>(cell_nodes_).subspan(first, last - first);
}

std::span<const Index> Mesh::face_nodes(Index f) const {
  const auto first = static_cast<std::size_t>(face_offsets_[static_cast<std::size_t>(f)]);
  const auto last = static_cast<std::size_t>(face_offsets_[static_cast<std::size_t>(f) + 1]);
  return std::span<const Index>(face_nodes_).subspan(first, last - first);
}

std::span<const Index> Mesh::cell_faces(Index c) const {
  const auto first = static_cast<std::size_t>(cf_offsets_[static_cast<std::size_t>(c)]);
  const auto last = static_cast<std::size_t>(cf_offsets_[static_cast<std::size_t>(c) + 1]);
  return std::span<const Index>(cf_faces_).subspan(first, last - first);
}

std::span<const std::int8_t> Mesh::cell_face_signs(Index c) const {
  const auto first = static_cast<std::size_t>(cf_offsets_[static_cast<std::size_t>(c)]);
  const auto last = static_cast<std::size_t>(cf_offsets_[static_cast<std::size_t>(c) + 1]);
  return std::span<const std::int8_t>(cf_signs_).subspan(first, last - first);
}

Index Mesh::face_patch(Index f) const {
  if (f < n_interior_) return -1;
  for (Index p = 0; p < static_cast<Index>(patches_.size()); ++p) {
    const Patch& patch = patches_[static_cast<std::size_t>(p)];
    if (f >= patch.first_face && f < patch.first_face + patch.n_faces) return p;
  }
  return -1;
}

bool Mesh::has_patch(const std::string& name) const {
  return std::any_of(patches_.begin(), patches_.end(), [&](const Patch& p) { return p.name == name; });
}

const Patch& Mesh::patch(const std::string& name) const {
  std::vector<std::string> names;
  for (const Patch& p : patches_) {
    if (p.name == name) return p;
    names.push_back(p.name);
  }
  const auto guess = core::closest_match(name, names);
  throw core::InputError(fmt::format("the mesh has no patch '{}' (patches: {}){}", name, fmt::join(names, ", "),
                                     core::did_you_mean(guess)));
}

void Mesh::set_nodes(std::vector<Vector3> nodes) {
  BFSI_REQUIRE(nodes.size() == nodes_.size(),
               core::LogicError(fmt::format("set_nodes: {} nodes for a mesh of {}", nodes.size(), nodes_.size())));
  nodes_ = std::move(nodes);
  compute_metrics();
}

double Mesh::total_volume() const {
  return std::accumulate(cell_volume_.begin(), cell_volume_.end(), 0.0);
}

void Mesh::compute_metrics() {
  const auto nf = static_cast<std::size_t>(n_faces());
  const auto nc = static_cast<std::size_t>(n_cells());
  face_area_.assign(nf, Vector3::Zero());
  face_centre_.assign(nf, Vector3::Zero());
  face_area_mag_.assign(nf, 0.0);
  cell_volume_.assign(nc, 0.0);
  cell_centre_.assign(nc, Vector3::Zero());

  std::vector<Vector3> node_mean(nc, Vector3::Zero());
  std::vector<Vector3> face_mean(nf, Vector3::Zero());
  for (Index c = 0; c < n_cells(); ++c) {
    for (Index v : cell_nodes(c)) node_mean[static_cast<std::size_t>(c)] += nodes_[static_cast<std::size_t>(v)];
    node_mean[static_cast<std::size_t>(c)] /= static_cast<double>(cell_nodes(c).size());
  }

  for (Index f = 0; f < n_faces(); ++f) {
    const auto fn = face_nodes(f);
    Vector3 area = Vector3::Zero();
    Vector3 centre = Vector3::Zero();
    Vector3& mean = face_mean[static_cast<std::size_t>(f)];
    for (Index v : fn) mean += nodes_[static_cast<std::size_t>(v)];
    mean /= static_cast<double>(fn.size());
    if (dim_ == 2) {
      const Vector3& a = nodes_[static_cast<std::size_t>(fn[0])];
      const Vector3& b = nodes_[static_cast<std::size_t>(fn[1])];
      area = Vector3(b.y() - a.y(), a.x() - b.x(), 0.0);
      centre = mean;
    } else {
      // Triangle fan about the node mean; the centroid weights each triangle by its area.
      std::vector<Vector3> tri_area;
      std::vector<Vector3> tri_centre;
      for (std::size_t i = 0; i < fn.size(); ++i) {
        const Vector3& p = nodes_[static_cast<std::size_t>(fn[i])];
        const Vector3& q = nodes_[static_cast<std::size_t>(fn[(i + 1) % fn.size()])];
        tri_area.push_back(0.5 * (p - mean).cross(q - mean));
        tri_centre.push_back((mean + p + q) / 3.0);
        area += tri_area.back();
      }
      const Vector3 unit = area.normalized();
      double weight = 0.0;
      for (std::size_t i = 0; i < tri_area.size(); ++i) {
        const double w = std::abs(tri_area[i].dot(unit));
        centre += w * tri_centre[i];
        weight += w;
      }
      centre /= weight;
    }
    // Point the area vector out of the owner.
    if (area.dot(centre - node_mean[static_cast<std::size_t>(owner(f))]) < 0.0) {
      area = -area;
      auto first = face_nodes_.begin() + face_offsets_[static_cast<std::size_t>(f)];
      auto last = face_nodes_.begin() + face_offsets_[static_cast<std::size_t>(f) + 1];
      std::reverse(first, last);
    }
    face_area_[static_cast<std::size_t>(f)] = area;
    face_centre_[static_cast<std::size_t>(f)] = centre;
    face_area_mag_[static_cast<std::size_t>(f)] = area.norm();
  }

  // Sub-cells from the node mean x0 to each face: V = S.(m_f - x0) / dim with the face's node mean m_f,
  // the exact volume of the cell bounded by the faces' triangle fans (also for a warped face, where the
  // fan's centroid would not do: moving meshes need the exact volume for their swept volumes to add up
  // to its change); the sub-cell centroid sits at dim/(dim+1) of the way to the face centroid.
  const double d = static_cast<double>(dim_);
  for (Index c = 0; c < n_cells(); ++c) {
    const Vector3& x0 = node_mean[static_cast<std::size_t>(c)];
    const auto faces = cell_faces(c);
    const auto signs = cell_face_signs(c);
    double volume = 0.0;
    Vector3 moment = Vector3::Zero();
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const auto f = static_cast<std::size_t>(faces[k]);
      const double sub = signs[k] * face_area_[f].dot(face_mean[f] - x0) / d;
      volume += sub;
      moment += sub * (x0 + d / (d + 1.0) * (face_centre_[f] - x0));
    }
    BFSI_REQUIRE(volume > 0.0, core::InputError(fmt::format("{}: volume {} <= 0: inverted or degenerate element",
                                                            describe_cell(c), volume)));
    cell_volume_[static_cast<std::size_t>(c)] = volume;
    cell_centre_[static_cast<std::size_t>(c)] = moment / volume;
  }
}

}  // namespace bfsi::mesh
