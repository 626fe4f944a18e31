// Structured 2D grids in the formatted Plot3D format (the NASA Turbulence Modeling Resource's .p2dfmt
// files), read into an unstructured quadrilateral mesh.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// A single-block 2D formatted Plot3D grid: the block count (1), imax jmax, then the imax * jmax x values
/// and the y values, i fastest. Coincident points on the block's boundary are merged (the wake cut of a
/// C-grid, the seam of an O-grid), so that the faces along a cut become interior faces. The remaining
/// boundary faces form the patches imin, imax, jmin and jmax by the block side they lie on (a C-grid
/// around an aerofoil: jmin is the aerofoil, jmax the outer boundary, imin and imax the outflow ends);
/// a side with no face left has no patch. Cells are ordered as the grid's (i fastest) and turned
/// counter-clockwise. Throws core::InputError, naming `source` and the reason (a count that does not
/// fit, a number that cannot be read, more than one block, a grid of fewer than 2 x 2 points, a folded
/// cell), for a bad file.
MeshData read_plot3d_2d(std::istream& in, const std::string& source);
MeshData read_plot3d_2d(const std::filesystem::path& file);

/// True for the file names read_plot3d_2d() takes: .p2dfmt, .x, .xyz, .p3d (formatted, 2D).
bool is_plot3d_file(const std::filesystem::path& file);

}  // namespace bfsi::mesh
