// Mesh generation and import through Gmsh's C++ API: .msh files and parametric verification geometries.
// Every function here that needs Gmsh (read_msh, the generators, write_msh_extruded) runs in the Gmsh module
// (libbfsi_gmsh.so, mesh/gmsh_module.hpp), opened on its first call: each throws core::RuntimeError, naming
// the files tried, when the module cannot be loaded.
#pragma once

#include <array>
#include <filesystem>

#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// Reads a Gmsh mesh file (.msh, any version Gmsh reads). Cells are the elements of the highest
/// dimension; boundary patches are the physical groups one dimension lower, by name.
/// Throws core::InputError when the file cannot be read or holds no cells, core::RuntimeError when the
/// Gmsh module cannot be loaded.
MeshData read_msh(const std::filesystem::path& file);

/// A rectangle (2D) or a box (3D) of structured cells, patches xmin, xmax, ymin, ymax (, zmin, zmax).
struct BoxSpec {
  int dim = 2;
  Vector3 origin = Vector3::Zero();
  Vector3 length = Vector3::Ones();
  std::array<int, 3> cells{8, 8, 1};  ///< cells per direction (the third only in 3D)
  /// triangle / quadrilateral in 2D; tetrahedron, prism, hexahedron in 3D
  CellType type = CellType::triangle;
};

/// A channel with a circular cylinder (Schaefer-Turek layout by default), unstructured triangles,
/// patches inlet, outlet, walls, cylinder; extruded to prisms in 3D (patches front, back added).
struct ChannelCylinderSpec {
  int dim = 2;
  double length = 2.2, height = 0.41;
  double centre_x = 0.2, centre_y = 0.2, radius = 0.05;
  double size = 0.02;            ///< cell size in the channel
  double cylinder_size = 0.005;  ///< cell size on the cylinder
  double depth = 0.05;           ///< 3D: span
  int layers = 4;                ///< 3D: cells across the span
};

/// A NACA 0012 aerofoil of unit chord (sharp trailing edge) in a circular far field centred at
/// mid-chord, unstructured triangles, patches wall and farfield. Cell size grows linearly with the
/// distance from the aerofoil: h(d) = min(h_s + g d, h_e + g d_e) / 2^refinement.
struct AirfoilSpec {
  double farfield_radius = 100.0;  ///< in chords
  double surface_size = 0.02;      ///< h_s on the aerofoil
  double edge_size = 0.004;        ///< h_e at the leading and trailing edges
  double growth = 0.15;            ///< g: size increase per unit distance
  int refinement = 0;              ///< halves every size per level
  int profile_points = 200;        ///< points per side for the spline of the profile
  double angle_deg = 0.0;          ///< rotates the aerofoil nose up about mid-chord (0: use alpha in the flow)
};

/// Mesh generators. `write_to`, if not empty, also saves the Gmsh model there (.msh 2.2 for
/// gmshToFoam when the extension is .msh). Throw core::RuntimeError when the Gmsh module cannot be loaded.
MeshData generate_box(const BoxSpec& spec, const std::filesystem::path& write_to = {});
MeshData generate_channel_cylinder(const ChannelCylinderSpec& spec, const std::filesystem::path& write_to = {});
MeshData generate_naca0012(const AirfoilSpec& spec, const std::filesystem::path& write_to = {});

/// Writes a 2D mesh (triangles, quadrilaterals in the x-y plane) as one layer of cells `thickness`
/// deep in z, as .msh 2.2 for gmshToFoam: each triangle becomes a prism and each quadrilateral a
/// hexahedron (nodes at z = 0 and z = thickness, positive volumes), each boundary edge a quadrilateral
/// of its patch, both planes the patch frontAndBack and the cells the group fluid. The mesh itself is
/// unchanged. Throws core::InputError for a 3D mesh or a thickness that is not positive, core::RuntimeError
/// when the Gmsh module cannot be loaded.
void write_msh_extruded(const MeshData& data, double thickness, const std::filesystem::path& file);

/// Sharp-trailing-edge NACA 0012 half thickness at x in [0, 1] (NASA TMR definition).
double naca0012_half_thickness(double x);

/// Moves every node that is on no boundary face by a random offset of up to `amplitude` in each
/// direction of the mesh's dimension (verification on distorted meshes). Deterministic for a seed.
void jitter_interior_nodes(MeshData& data, double amplitude, unsigned seed);

}  // namespace bfsi::mesh
