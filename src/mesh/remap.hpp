// Conservative solution transfer between two 2D meshes of the same region (re-meshing): cell averages
// mapped through the exact areas of the cell overlaps (polygon intersection).
#pragma once

#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// The overlaps of the cells of a target mesh with those of a source mesh, by target cell (CSR).
struct CellOverlap {
  std::vector<Index> offsets{0};  ///< size n_target_cells + 1
  std::vector<Index> source;      ///< source cell of each overlap
  std::vector<double> area;       ///< its area
  std::vector<Vector3> centroid;  ///< its centroid

  /// Sum of the overlap areas of target cell t (its area where the source mesh covers it).
  double covered_area(Index t) const;
};

/// Intersects every cell of `target` with the cells of `source` (2D meshes in the x-y plane; triangles
/// and quadrilaterals, a quadrilateral split into two triangles along a diagonal inside it). Each pair of
/// triangles is clipped by Sutherland-Hodgman (both convex); candidates come from a bin grid of the source
/// triangles. Throws core::InputError for a 3D mesh.
CellOverlap intersect_meshes(const Mesh& source, const Mesh& target);

/// Transfers cell averages: U_t = sum_s |t cap s| (U_s + g_s . (x_ts - x_s)) / |t|, with x_ts the
/// overlap's centroid and x_s the source cell's centroid. `values` holds n_vars blocks of
/// source.n_cells() (variable k of cell c at k n + c, the FV state's order), `gradients` (optional, same
/// layout) a linear reconstruction in each source cell. Where the source covers the target exactly the
/// integrals sum_t |t| U_t equal sum_s |s| U_s to round-off (the overlaps of a source cell tile it, and the
/// gradient term integrates to zero over it). A target cell with no overlap keeps 0.
std::vector<double> remap_conservative(const Mesh& source, const Mesh& target, const CellOverlap& overlap,
                                       std::span<const double> values, int n_vars,
                                       std::span<const Vector3> gradients = {});

/// Least-squares gradients of cell values (n_vars blocks of n_cells, as remap_conservative takes them)
/// from the face neighbours (weights 1/|d|^2), limited by Barth-Jespersen at the cell's corners: the
/// linear reconstruction stays inside the range of the cell and its face neighbours everywhere in the
/// cell, so that a remap with them makes no new extrema (density and energy stay positive). A cell
/// with fewer than two independent neighbours gets a zero gradient. 2D meshes.
std::vector<Vector3> limited_gradients(const Mesh& mesh, std::span<const double> values, int n_vars);

/// The piecewise-linear map that takes `mesh` (its nodes now) to the node positions `image`, at
/// `points`: each point's barycentric coordinates in the triangle of the mesh that holds it (a
/// quadrilateral split as intersect_meshes splits it) applied to that triangle's image. Throws
/// core::RuntimeError for a point outside the mesh. 2D meshes.
std::vector<Vector3> map_points(const Mesh& mesh, std::span<const Vector3> image, std::span<const Vector3> points);

}  // namespace bfsi::mesh
