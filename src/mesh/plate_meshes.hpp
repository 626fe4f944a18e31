// Gmsh generators of the 2D fluid-structure geometries: a rigid body with a thin elastic plate behind it
// (flap behind a square, Turek-Hron cylinder with its flag, the capsule section with its strip). The
// generators run in the Gmsh module (libbfsi_gmsh.so, mesh/gmsh_module.hpp), opened on their first call.
#pragma once

#include <filesystem>

#include "mesh/mesh.hpp"

namespace bfsi::mesh {

/// Cell sizes, boundary layers and cell type shared by the body-with-plate generators. The size at a
/// distance d_b from the body and d_p from the plate is
/// h = min(h_far, h_b + g d_b, h_p + g d_p) / 2^refinement.
struct PlateMeshOptions {
  double size = 0.004;          ///< h_far: largest cell size
  double body_size = 0.0005;    ///< h_b on the body
  double plate_size = 0.0003;   ///< h_p on the plate (faces, tip)
  double growth = 0.1;          ///< g: size increase per unit distance
  int refinement = 0;           ///< halves every size (and the first boundary-layer height) per level
  int boundary_layers = 0;      ///< quadrilateral layers on the body and the plate (0: none)
  double first_layer = 5e-5;    ///< height of the first layer
  double layer_ratio = 1.2;     ///< growth of the layer heights
  bool quadrilaterals = false;  ///< recombine the triangles into quadrilaterals (not with boundary layers)
};

/// The flexible flap behind a square (Wall & Ramm 1998; Huebner, Walhorn & Dinkler 2004), defaults from
/// ../shared/reference/benchmarks.md section 1 (SI): channel 0.195 x 0.12 with the origin at its lower
/// left corner, square of side 0.01 from x = 0.045 centred on y = 0.06, flap 0.04 x 6e-4 clamped at the
/// centre of the square's rear face. Patches inlet (x = 0), outlet, walls (top and bottom), square, flap.
struct SquareFlapSpec {
  double length = 0.195, height = 0.12;
  double square_x = 0.045;  ///< front face of the square
  double centre_y = 0.06;   ///< centre line of square and flap
  double side = 0.01;
  double flap_length = 0.04, flap_thickness = 6e-4;
  PlateMeshOptions mesh{};
};

/// The Turek-Hron (2006) FSI benchmark: channel 2.5 x 0.41, cylinder of radius 0.05 at (0.2, 0.2), flag of
/// length 0.35 from the cylinder's rear point (tip at x = 0.6) and thickness 0.02 centred on y = 0.2; the
/// flag's faces start where they meet the circle. Patches inlet, outlet, walls, cylinder, flag.
struct TurekHronSpec {
  double length = 2.5, height = 0.41;
  double centre_x = 0.2, centre_y = 0.2, radius = 0.05;
  double flag_length = 0.35, flag_thickness = 0.02;
  PlateMeshOptions mesh{.size = 0.03, .body_size = 0.004, .plate_size = 0.003, .growth = 0.15, .first_layer = 4e-4};
};

/// A 2D section of the capsule with its trailing strip: the blunt cylinder of docs/quasi-steady.md
/// (length 0.5, diameter 0.1; nose at x = 0, axis on y = 0, flow along +x) with a strip of length 0.45 and
/// thickness 3e-3 clamped at the centre of its base, in a circular far field centred at mid-length of body
/// and strip. Patches farfield, body, strip.
struct CapsuleStripSpec {
  double body_length = 0.5, body_diameter = 0.1;
  double strip_length = 0.45, strip_thickness = 3e-3;
  double farfield_radius = 5.0;
  PlateMeshOptions mesh{.size = 0.5, .body_size = 0.004, .plate_size = 0.002, .growth = 0.15, .first_layer = 3e-4};
};

/// The generators. `write_to`, if not empty, also saves the Gmsh model there. Throw core::InputError for
/// a geometry that does not fit (plate thicker than the body, body outside the channel, ...), and
/// core::RuntimeError when the Gmsh module (libbfsi_gmsh.so) cannot be loaded.
MeshData generate_square_flap(const SquareFlapSpec& spec, const std::filesystem::path& write_to = {});
MeshData generate_turek_hron(const TurekHronSpec& spec, const std::filesystem::path& write_to = {});
MeshData generate_capsule_strip(const CapsuleStripSpec& spec, const std::filesystem::path& write_to = {});

}  // namespace bfsi::mesh
