// The [mesh] section of a case file: where the mesh comes from (a generator or a .msh file).
#pragma once

#include "io/schema.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// Declares the [mesh] keys.
void declare_schema(io::Schema& schema);

/// Builds the mesh data a validated case asks for (relative file paths are taken from the case
/// file's folder). Writes the Gmsh model to mesh.write_msh when that key is set.
MeshData mesh_data_from_case(const io::Case& config);

}  // namespace bfsi::mesh
