// Unstructured mixed-element mesh with face-based connectivity (owner / neighbour) and metrics.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace bfsi::mesh {

/// Index of a node, face or cell.
using Index = std::int32_t;

/// Linear element types, 2D (triangle, quadrilateral) and 3D (tetrahedron ... hexahedron),
/// with Gmsh's node ordering.
enum class CellType { triangle, quadrilateral, tetrahedron, prism, pyramid, hexahedron };

std::string to_string(CellType type);
/// Number of nodes of a cell type.
int n_nodes(CellType type);
/// Topological dimension of a cell type (2 or 3).
int dimension(CellType type);
/// The faces of a cell type as cyclic lists of local node numbers (edges in 2D).
const std::vector<std::vector<int>>& local_faces(CellType type);

/// Raw element soup as a generator or a mesh file gives it: nodes, cells and labelled boundary faces.
struct MeshData {
  int dim = 2;  ///< 2: cells in the x-y plane; 3: volume cells
  std::vector<Vector3> nodes;
  std::vector<CellType> cell_types;
  std::vector<Index> cell_offsets{0};  ///< CSR into cell_nodes, size n_cells + 1
  std::vector<Index> cell_nodes;
  std::vector<std::string> patch_names;
  std::vector<Index> bface_offsets{0};  ///< CSR into bface_nodes
  std::vector<Index> bface_nodes;
  std::vector<Index> bface_patch;
  /// Element tags of the cells and boundary faces in the mesh file (empty for generated meshes): the
  /// errors about a cell or face name its tag when they are given for every one.
  std::vector<std::size_t> cell_tags, bface_tags;
  std::string source;  ///< the mesh file, for errors ("" for a generated mesh)

  Index n_cells() const { return static_cast<Index>(cell_types.size()); }
  void add_cell(CellType type, std::span<const Index> nodes_of_cell);
  void add_boundary_face(Index patch, std::span<const Index> nodes_of_face);
  /// The index of patch `name`, created if new.
  Index patch_id(const std::string& name);
};

/// One named boundary patch: a contiguous range of boundary faces.
struct Patch {
  std::string name;
  Index first_face = 0;  ///< global face index of its first face
  Index n_faces = 0;
};

/// Face-based mesh. Interior faces come first (owner < neighbour), then boundary faces grouped by
/// patch. Face area vectors point out of the owner; in 2D faces are edges, "areas" are lengths and
/// "volumes" areas (per unit depth), so that one code path serves both dimensions.
class Mesh {
 public:
  /// Builds connectivity and metrics. Throws core::InputError, in one line naming the element (its
  /// tag in the mesh file, type and position), for a broken mesh: a cell on a node that does not
  /// exist, a degenerate cell (a node twice, or no volume), duplicate cells, a face of more than two
  /// cells, an inverted cell (folded over its neighbour), and a boundary element of a patch that is no
  /// boundary face of the cells (unmatched) or is in two patches, and a boundary face in no patch
  /// (unmatched faces, a missing patch). Only a mesh without any patch has its boundary faces form
  /// the patch "unassigned", with a warning.
  explicit Mesh(const MeshData& data);

  int dim() const { return dim_; }
  Index n_nodes() const { return static_cast<Index>(nodes_.size()); }
  Index n_cells() const { return static_cast<Index>(cell_types_.size()); }
  Index n_faces() const { return static_cast<Index>(owner_.size()); }
  Index n_interior_faces() const { return n_interior_; }
  Index n_boundary_faces() const { return n_faces() - n_interior_; }

  const std::vector<Vector3>& nodes() const { return nodes_; }
  CellType cell_type(Index c) const { return cell_types_[static_cast<std::size_t>(c)]; }
  std::span<const Index> cell_nodes(Index c) const;
  std::span<const Index> face_nodes(Index f) const;
  /// Faces of cell c; the matching sign is +1 where c owns the face, -1 where it is its neighbour.
  std::span<const Index> cell_faces(Index c) const;
  std::span<const std::int8_t> cell_face_signs(Index c) const;

  Index owner(Index f) const { return owner_[static_cast<std::size_t>(f)]; }
  /// Neighbour cell, or -1 for a boundary face.
  Index neighbour(Index f) const { return neighbour_[static_cast<std::size_t>(f)]; }
  /// Patch of a boundary face, -1 for an interior face.
  Index face_patch(Index f) const;

  const Vector3& face_area(Index f) const { return face_area_[static_cast<std::size_t>(f)]; }
  double face_area_magnitude(Index f) const { return face_area_mag_[static_cast<std::size_t>(f)]; }
  const Vector3& face_centre(Index f) const { return face_centre_[static_cast<std::size_t>(f)]; }
  double cell_volume(Index c) const { return cell_volume_[static_cast<std::size_t>(c)]; }
  const Vector3& cell_centre(Index c) const { return cell_centre_[static_cast<std::size_t>(c)]; }

  const std::vector<Patch>& patches() const { return patches_; }
  /// The patch called `name`; throws core::InputError with a "did you mean" when there is none.
  const Patch& patch(const std::string& name) const;
  bool has_patch(const std::string& name) const;

  /// Moves the nodes (ALE, morphing) and recomputes every metric; connectivity is kept.
  void set_nodes(std::vector<Vector3> nodes);

  /// Sum of the cell volumes.
  double total_volume() const;

  /// The mesh file it was read from ("" for a generated mesh) and its cells' element tags there (empty
  /// unless given for every cell): what its errors name.
  const std::string& source() const { return source_; }
  const std::vector<std::size_t>& cell_tags() const { return cell_tags_; }

 private:
  void compute_metrics();
  /// "fuzz.msh: element 12 (triangle at (0.5, 0.25))", or "cell 3 (...)" without element tags.
  std::string describe_cell(Index c) const;

  int dim_ = 2;
  std::string source_;
  std::vector<std::size_t> cell_tags_;
  std::vector<Vector3> nodes_;
  std::vector<CellType> cell_types_;
  std::vector<Index> cell_offsets_, cell_nodes_;
  std::vector<Index> face_offsets_, face_nodes_;
  std::vector<Index> owner_, neighbour_;
  Index n_interior_ = 0;
  std::vector<Index> cf_offsets_, cf_faces_;
  std::vector<std::int8_t> cf_signs_;
  std::vector<Patch> patches_;
  std::vector<Vector3> face_area_, face_centre_, cell_centre_;
  std::vector<double> face_area_mag_, cell_volume_;
};

}  // namespace bfsi::mesh
