// Re-meshing a deformed 2D mesh (the paper's re-meshing step): Gmsh meshes the region again inside the
// same boundary, with the cell sizes the current mesh has, so that the solution can be transferred
// conservatively (mesh/remap.hpp) onto a mesh of exactly the same region.
#pragma once

#include <span>
#include <vector>

#include "mesh/mesh.hpp"

namespace bfsi::mesh {

struct RemeshOptions {
  double size_factor = 1.0;  ///< scales the local cell size taken from the current mesh
  /// The cell count to come within 0.5 % of (0: the current mesh's over size_factor^2); repeated
  /// re-meshings of one run aim at one count, so that small excesses do not compound.
  double target_cells = 0.0;
};

/// The local cell size at each node of a 2D mesh: the mean length of the cell edges that meet there.
std::vector<double> node_sizes(const Mesh& mesh);

/// A new mesh of the region a 2D mesh covers. The boundary is kept as it is: every boundary node (its
/// coordinates bitwise) and every boundary face with its patch, patches in the same order. The interior
/// is meshed again by Gmsh (Frontal-Delaunay triangles) with the sizes of node_sizes() interpolated in
/// the current mesh as the background size field, scaled once more by the square root of the cell-count
/// ratio if the first attempt misses the target count by more than 0.5 %. The region may have holes (bodies); it must
/// be one piece. Throws core::InputError for a 3D mesh or a boundary that is not a set of closed loops, and
/// core::RuntimeError when Gmsh fails or makes an invalid cell, or when the Gmsh module (libbfsi_gmsh.so,
/// mesh/gmsh_module.hpp) cannot be loaded: remesh() runs in the module, opened on its first call.
MeshData remesh(const Mesh& current, const RemeshOptions& options = {});

/// For each node of `from`, the node of `to` at the same coordinates (bitwise), or -1 if none.
std::vector<Index> match_nodes(const Mesh& from, const Mesh& to);

}  // namespace bfsi::mesh
