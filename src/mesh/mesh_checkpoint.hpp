// A mesh as checkpoint records (io/checkpoint.hpp): the element soup that rebuilds it exactly (nodes,
// cells, boundary faces with their patches, in the mesh's own order), so that a run whose mesh was made
// during the run (re-meshing) can be continued on that mesh rather than on a regenerated one.
#pragma once

#include "io/checkpoint.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// The element soup from which Mesh rebuilds `mesh` exactly: the same nodes (bitwise, as they are now),
/// cells in order, the same faces in the same order and orientation, the same patches in the same order
/// (an "unassigned" patch becomes a named one) and the cells' element tags and source file for errors.
MeshData mesh_data(const Mesh& mesh);

/// Writes `mesh` (mesh_data()) as records, after the tag "mesh".
void save_mesh(io::CheckpointWriter& out, const Mesh& mesh);
/// Reads a mesh written by save_mesh(); a corrupt one is a core::InputError naming the file.
Mesh load_mesh(io::CheckpointReader& in);

}  // namespace bfsi::mesh
