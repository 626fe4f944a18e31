// The [mesh] section of a case file.
#include "mesh/mesh_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "mesh/flat_plate.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/plate_meshes.hpp"
#include "mesh/plot3d.hpp"

namespace bfsi::mesh {

namespace {

/// The cells of the plate meshes (Gmsh recombines triangles into quadrilaterals where it can).
const io::EnumRegistry<CellType>& plate_cell_types() {
  static const io::EnumRegistry<CellType> registry(
      "cell type", {{CellType::triangle, "triangle", ""},
                    {CellType::quadrilateral, "quadrilateral",
                     "recombined where Gmsh can (a few triangles may stay); not with boundary layers"}});
  return registry;
}

/// The cells the box generator makes.
const io::EnumRegistry<CellType>& box_cell_types() {
  static const io::EnumRegistry<CellType> registry("cell type", {{CellType::triangle, "triangle", "2D"},
                                                                 {CellType::quadrilateral, "quadrilateral", "2D"},
                                                                 {CellType::tetrahedron, "tetrahedron", "3D"},
                                                                 {CellType::prism, "prism", "3D"},
                                                                 {CellType::hexahedron, "hexahedron", "3D"}});
  return registry;
}

enum class MeshSource { box, channel_cylinder, naca0012, square_flap, turek_hron, capsule_strip, flat_plate, file };

const io::EnumRegistry<MeshSource>& mesh_sources() {
  static const io::EnumRegistry<MeshSource> registry(
      "mesh.source", {{MeshSource::box, "box", "[mesh.box]"},
                      {MeshSource::channel_cylinder, "channel_cylinder", "[mesh.channel_cylinder]"},
                      {MeshSource::naca0012, "naca0012", "[mesh.naca0012]"},
                      {MeshSource::square_flap, "square_flap", "[mesh.square_flap]"},
                      {MeshSource::turek_hron, "turek_hron", "[mesh.turek_hron]"},
                      {MeshSource::capsule_strip, "capsule_strip", "[mesh.capsule_strip]"},
                      {MeshSource::flat_plate, "flat_plate", "[mesh.flat_plate]"},
                      {MeshSource::file, "file", "mesh.file"}});
  return registry;
}

std::filesystem::path relative_to_case(const io::Case& config, const std::string& file) {
  std::filesystem::path path(file);
  if (path.is_absolute() || config.source().empty()) return path;
  const std::filesystem::path case_file(config.source());
  return case_file.has_parent_path() ? case_file.parent_path() / path : path;
}

/// The cell sizes, boundary layers and cell type of a body-with-plate generator under `prefix`.
void declare_plate_mesh_keys(io::Schema& schema, const std::string& prefix, const PlateMeshOptions& d,
                             const std::string& body, const std::string& plate) {
  schema.add_real(prefix + ".size", d.size)
      .positive()
      .unit("m")
      .doc("Largest cell size (far from body and " + plate + ")");
  schema.add_real(prefix + ".body_size", d.body_size).positive().unit("m").doc("Cell size on the " + body);
  schema.add_real(prefix + ".plate_size", d.plate_size).positive().unit("m").doc("Cell size on the " + plate);
  schema.add_real(prefix + ".growth", d.growth)
      .positive()
      .unit("-")
      .doc("Cell size increase per unit distance from " + body + " and " + plate);
  schema.add_integer(prefix + ".refinement", d.refinement)
      .range(0, 8)
      .doc("Refinement level: every size (and the first layer) halves per level");
  schema.add_integer(prefix + ".boundary_layers", d.boundary_layers)
      .range(0, 100)
      .doc("Quadrilateral layers on " + body + " and " + plate + " (0: none)");
  schema.add_real(prefix + ".first_layer", d.first_layer).positive().unit("m").doc("Height of the first layer");
  schema.add_real(prefix + ".layer_ratio", d.layer_ratio).min(1.0).unit("-").doc("Growth ratio of the layer heights");
  schema.add_string(prefix + ".cell", to_string(CellType::triangle)).choices(plate_cell_types()).doc("Cell type");
}

PlateMeshOptions plate_mesh_options(const io::Case& config, const std::string& prefix) {
  PlateMeshOptions o;
  o.size = config.real(prefix + ".size");
  o.body_size = config.real(prefix + ".body_size");
  o.plate_size = config.real(prefix + ".plate_size");
  o.growth = config.real(prefix + ".growth");
  o.refinement = static_cast<int>(config.integer(prefix + ".refinement"));
  o.boundary_layers = static_cast<int>(config.integer(prefix + ".boundary_layers"));
  o.first_layer = config.real(prefix + ".first_layer");
  o.layer_ratio = config.real(prefix + ".layer_ratio");
  o.quadrilaterals = plate_cell_types().parse(config, prefix + ".cell") == CellType::quadrilateral;
  return o;
}

}  // namespace

void declare_schema(io::Schema& schema) {
  schema.section("mesh", "The computational mesh: a parametric Gmsh geometry or a .msh file.");
  schema.add_string("mesh.source", mesh_sources().name(MeshSource::box))
      .choices(mesh_sources())
      .doc("Where the mesh comes from: a generator or mesh.file");
  schema.add_string("mesh.file", "")
      .doc(
          "Mesh file, relative to the case file; for source = file: Gmsh (.msh), or a single-block 2D formatted "
          "Plot3D grid (.p2dfmt, .x, .xyz, .p3d; e.g. the NASA TMR grids), whose cut points are merged and whose "
          "block sides are the patches imin, imax, jmin, jmax");
  schema.add_string("mesh.write_msh", "")
      .doc("Also write the generated mesh here (.msh 2.2, e.g. for gmshToFoam); relative to the case file");
  schema.add_real("mesh.write_msh_extrude", 0.0)
      .min(0.0)
      .unit("m")
      .doc(
          "If > 0: mesh.write_msh gets the 2D mesh extruded to one layer of this thickness in z (prisms; "
          "patches frontAndBack, the 2D ones, group fluid) for gmshToFoam; also for source = file. The run "
          "itself keeps the 2D mesh");
  schema.add_real("mesh.jitter", 0.0)
      .range(0.0, 0.45)
      .unit("-")
      .doc("Box only: random offset of interior nodes, as a fraction of the smallest spacing");

  schema.section("mesh.box", "A structured rectangle or box, patches xmin, xmax, ymin, ymax, zmin, zmax.");
  schema.add_integer("mesh.box.dim", 2).range(2, 3).doc("Dimension");
  schema.add_string("mesh.box.cell", to_string(CellType::triangle)).choices(box_cell_types()).doc("Cell type");
  schema.add_reals("mesh.box.origin", {0.0, 0.0, 0.0}).min_size(3).unit("m").doc("Lower corner x, y, z");
  schema.add_reals("mesh.box.length", {1.0, 1.0, 1.0}).min_size(3).min(0.0).unit("m").doc("Edge lengths x, y, z");
  schema.add_reals("mesh.box.cells", {16, 16, 1}).min_size(3).range(1, 1e5).doc("Cells along x, y, z");

  schema.section("mesh.channel_cylinder",
                 "A channel with a circular cylinder (patches inlet, outlet, walls, cylinder).");
  schema.add_integer("mesh.channel_cylinder.dim", 2).range(2, 3).doc("Dimension (3: extruded prisms)");
  schema.add_real("mesh.channel_cylinder.length", 2.2).positive().unit("m").doc("Channel length");
  schema.add_real("mesh.channel_cylinder.height", 0.41).positive().unit("m").doc("Channel height");
  schema.add_real("mesh.channel_cylinder.centre_x", 0.2).unit("m").doc("Cylinder centre x");
  schema.add_real("mesh.channel_cylinder.centre_y", 0.2).unit("m").doc("Cylinder centre y");
  schema.add_real("mesh.channel_cylinder.radius", 0.05).positive().unit("m").doc("Cylinder radius");
  schema.add_real("mesh.channel_cylinder.size", 0.02).positive().unit("m").doc("Cell size in the channel");
  schema.add_real("mesh.channel_cylinder.cylinder_size", 0.005).positive().unit("m").doc("Cell size on the cylinder");
  schema.add_real("mesh.channel_cylinder.depth", 0.05).positive().unit("m").doc("3D: span");
  schema.add_integer("mesh.channel_cylinder.layers", 4).range(1, 10000).doc("3D: cells across the span");

  schema.section("mesh.flat_plate",
                 "The NASA TMR zero-pressure-gradient flat plate: structured quadrilaterals, patches inflow, outflow, "
                 "top, symmetry (the run-up) and plate.");
  schema.add_real("mesh.flat_plate.runup", 0.33333).positive().unit("m").doc("Symmetry run-up ahead of the plate");
  schema.add_real("mesh.flat_plate.length", 2.0).positive().unit("m").doc("Plate length");
  schema.add_real("mesh.flat_plate.height", 1.0).positive().unit("m").doc("Domain height");
  schema.add_integer("mesh.flat_plate.cells_runup", 12).range(1, 100000).doc("Cells along the run-up");
  schema.add_integer("mesh.flat_plate.cells_plate", 56).range(1, 100000).doc("Cells along the plate");
  schema.add_integer("mesh.flat_plate.cells_normal", 48).range(1, 100000).doc("Cells normal to the plate");
  schema.add_real("mesh.flat_plate.leading_edge_size", 0.004)
      .positive()
      .unit("m")
      .doc("Streamwise cell size at the leading edge (both sides); cells grow geometrically from it");
  schema.add_real("mesh.flat_plate.first_height", 0.0)
      .non_negative()
      .unit("m")
      .doc("Wall-normal size of the first cell; 0: from y_plus");
  schema.add_real("mesh.flat_plate.y_plus", 1.0)
      .positive()
      .unit("-")
      .doc("Target y+ of the first cell's height at x = 1 (Schlichting's C_f), when first_height = 0");
  schema.add_real("mesh.flat_plate.reynolds", 5e6)
      .positive()
      .unit("1/m")
      .doc("Reynolds number per unit length of the flow, for the y+ estimate");

  schema.section("mesh.naca0012", "NACA 0012 (unit chord, sharp trailing edge) in a circular far field.");
  schema.add_real("mesh.naca0012.farfield_radius", 100.0).min(2.0).unit("m").doc("Far-field radius (chords)");
  schema.add_real("mesh.naca0012.surface_size", 0.02).positive().unit("m").doc("Cell size on the aerofoil");
  schema.add_real("mesh.naca0012.edge_size", 0.004).positive().unit("m").doc("Cell size at leading and trailing edges");
  schema.add_real("mesh.naca0012.growth", 0.15).positive().unit("-").doc("Cell size growth per unit distance");
  schema.add_integer("mesh.naca0012.refinement", 0).range(0, 8).doc("Refinement level: every size halves per level");
  schema.add_integer("mesh.naca0012.profile_points", 200).range(20, 100000).doc("Spline points per side");
  schema.add_real("mesh.naca0012.angle", 0.0).range(-30, 30).unit("deg").doc("Rotate the aerofoil nose up");

  schema.section("mesh.square_flap",
                 "The flexible flap behind a square (Wall & Ramm; Huebner et al. 2004; "
                 "../shared/reference/benchmarks.md section 1), patches inlet, outlet, walls, square, flap.");
  const SquareFlapSpec sq;
  schema.add_real("mesh.square_flap.length", sq.length).positive().unit("m").doc("Channel length (x)");
  schema.add_real("mesh.square_flap.height", sq.height).positive().unit("m").doc("Channel height (y)");
  schema.add_real("mesh.square_flap.square_x", sq.square_x).positive().unit("m").doc("x of the square's front face");
  schema.add_real("mesh.square_flap.centre_y", sq.centre_y)
      .positive()
      .unit("m")
      .doc("y of the square's and flap's centre line");
  schema.add_real("mesh.square_flap.side", sq.side).positive().unit("m").doc("Side D of the square");
  schema.add_real("mesh.square_flap.flap_length", sq.flap_length)
      .positive()
      .unit("m")
      .doc("Flap length from the square's rear face");
  schema.add_real("mesh.square_flap.flap_thickness", sq.flap_thickness).positive().unit("m").doc("Flap thickness");
  declare_plate_mesh_keys(schema, "mesh.square_flap", sq.mesh, "square", "flap");

  schema.section("mesh.turek_hron",
                 "The Turek-Hron FSI benchmark: cylinder with an elastic flag in a channel "
                 "(../shared/reference/benchmarks.md section 2), patches inlet, outlet, walls, cylinder, flag.");
  const TurekHronSpec th;
  schema.add_real("mesh.turek_hron.length", th.length).positive().unit("m").doc("Channel length (x)");
  schema.add_real("mesh.turek_hron.height", th.height).positive().unit("m").doc("Channel height (y)");
  schema.add_real("mesh.turek_hron.centre_x", th.centre_x).positive().unit("m").doc("Cylinder centre x");
  schema.add_real("mesh.turek_hron.centre_y", th.centre_y)
      .positive()
      .unit("m")
      .doc("Cylinder centre y (the flag's centre line)");
  schema.add_real("mesh.turek_hron.radius", th.radius).positive().unit("m").doc("Cylinder radius");
  schema.add_real("mesh.turek_hron.flag_length", th.flag_length)
      .positive()
      .unit("m")
      .doc("Flag length from the cylinder's rear point (tip at centre_x + radius + flag_length)");
  schema.add_real("mesh.turek_hron.flag_thickness", th.flag_thickness).positive().unit("m").doc("Flag thickness");
  declare_plate_mesh_keys(schema, "mesh.turek_hron", th.mesh, "cylinder", "flag");

  schema.section(
      "mesh.capsule_strip",
      "2D section of the capsule (blunt cylinder of docs/quasi-steady.md, nose at x = 0, flow along +x) "
      "with its trailing strip in a circular far field, patches farfield, body, strip (docs/mesh-motion.md).");
  const CapsuleStripSpec cs;
  schema.add_real("mesh.capsule_strip.body_length", cs.body_length)
      .positive()
      .unit("m")
      .doc("Body length, nose to base");
  schema.add_real("mesh.capsule_strip.body_diameter", cs.body_diameter).positive().unit("m").doc("Body diameter");
  schema.add_real("mesh.capsule_strip.strip_length", cs.strip_length)
      .non_negative()
      .unit("m")
      .doc("Strip length from the base; 0: the body alone (no strip patch)");
  schema.add_real("mesh.capsule_strip.strip_thickness", cs.strip_thickness).positive().unit("m").doc("Strip thickness");
  schema.add_real("mesh.capsule_strip.farfield_radius", cs.farfield_radius)
      .positive()
      .unit("m")
      .doc("Far-field radius about the middle of body and strip");
  declare_plate_mesh_keys(schema, "mesh.capsule_strip", cs.mesh, "body", "strip");
}

namespace {

/// The mesh of the case; a generator also writes it to `write_to` when that is not empty.
MeshData build_mesh_data(const io::Case& config, const std::filesystem::path& write_to) {
  const MeshSource source = mesh_sources().parse(config, "mesh.source");
  if (source == MeshSource::file) {
    const std::string& file = config.string("mesh.file");
    BFSI_REQUIRE(!file.empty(),
                 core::InputError(config.describe("mesh.file", "mesh.source = \"file\" needs mesh.file")));
    const std::filesystem::path path = relative_to_case(config, file);
    return is_plot3d_file(path) ? read_plot3d_2d(path) : read_msh(path);
  }
  if (source == MeshSource::box) {
    BoxSpec spec;
    spec.dim = static_cast<int>(config.integer("mesh.box.dim"));
    spec.type = box_cell_types().parse(config, "mesh.box.cell");
    const auto& origin = config.reals("mesh.box.origin");
    const auto& length = config.reals("mesh.box.length");
    const auto& cells = config.reals("mesh.box.cells");
    for (int k = 0; k < 3; ++k) {
      spec.origin[k] = origin[static_cast<std::size_t>(k)];
      spec.length[k] = length[static_cast<std::size_t>(k)];
      spec.cells[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(cells[static_cast<std::size_t>(k)]));
    }
    if (dimension(spec.type) != spec.dim) {
      throw core::InputError(config.describe(
          "mesh.box.cell", fmt::format("a {} is not a {}D cell (mesh.box.dim)", to_string(spec.type), spec.dim)));
    }
    MeshData data = generate_box(spec, write_to);
    const double jitter = config.real("mesh.jitter");
    if (jitter > 0.0) {
      double spacing = 1e300;
      for (int k = 0; k < spec.dim; ++k)
        spacing = std::min(spacing, spec.length[k] / spec.cells[static_cast<std::size_t>(k)]);
      jitter_interior_nodes(data, jitter * spacing, 12345u);
    }
    return data;
  }
  if (source == MeshSource::channel_cylinder) {
    ChannelCylinderSpec spec;
    spec.dim = static_cast<int>(config.integer("mesh.channel_cylinder.dim"));
    spec.length = config.real("mesh.channel_cylinder.length");
    spec.height = config.real("mesh.channel_cylinder.height");
    spec.centre_x = config.real("mesh.channel_cylinder.centre_x");
    spec.centre_y = config.real("mesh.channel_cylinder.centre_y");
    spec.radius = config.real("mesh.channel_cylinder.radius");
    spec.size = config.real("mesh.channel_cylinder.size");
    spec.cylinder_size = config.real("mesh.channel_cylinder.cylinder_size");
    spec.depth = config.real("mesh.channel_cylinder.depth");
    spec.layers = static_cast<int>(config.integer("mesh.channel_cylinder.layers"));
    return generate_channel_cylinder(spec, write_to);
  }
  if (source == MeshSource::square_flap) {
    SquareFlapSpec spec;
    spec.length = config.real("mesh.square_flap.length");
    spec.height = config.real("mesh.square_flap.height");
    spec.square_x = config.real("mesh.square_flap.square_x");
    spec.centre_y = config.real("mesh.square_flap.centre_y");
    spec.side = config.real("mesh.square_flap.side");
    spec.flap_length = config.real("mesh.square_flap.flap_length");
    spec.flap_thickness = config.real("mesh.square_flap.flap_thickness");
    spec.mesh = plate_mesh_options(config, "mesh.square_flap");
    return generate_square_flap(spec, write_to);
  }
  if (source == MeshSource::turek_hron) {
    TurekHronSpec spec;
    spec.length = config.real("mesh.turek_hron.length");
    spec.height = config.real("mesh.turek_hron.height");
    spec.centre_x = config.real("mesh.turek_hron.centre_x");
    spec.centre_y = config.real("mesh.turek_hron.centre_y");
    spec.radius = config.real("mesh.turek_hron.radius");
    spec.flag_length = config.real("mesh.turek_hron.flag_length");
    spec.flag_thickness = config.real("mesh.turek_hron.flag_thickness");
    spec.mesh = plate_mesh_options(config, "mesh.turek_hron");
    return generate_turek_hron(spec, write_to);
  }
  if (source == MeshSource::capsule_strip) {
    CapsuleStripSpec spec;
    spec.body_length = config.real("mesh.capsule_strip.body_length");
    spec.body_diameter = config.real("mesh.capsule_strip.body_diameter");
    spec.strip_length = config.real("mesh.capsule_strip.strip_length");
    spec.strip_thickness = config.real("mesh.capsule_strip.strip_thickness");
    spec.farfield_radius = config.real("mesh.capsule_strip.farfield_radius");
    spec.mesh = plate_mesh_options(config, "mesh.capsule_strip");
    return generate_capsule_strip(spec, write_to);
  }
  if (source == MeshSource::flat_plate) {
    FlatPlateSpec spec;
    spec.runup = config.real("mesh.flat_plate.runup");
    spec.length = config.real("mesh.flat_plate.length");
    spec.height = config.real("mesh.flat_plate.height");
    spec.cells_runup = static_cast<int>(config.integer("mesh.flat_plate.cells_runup"));
    spec.cells_plate = static_cast<int>(config.integer("mesh.flat_plate.cells_plate"));
    spec.cells_normal = static_cast<int>(config.integer("mesh.flat_plate.cells_normal"));
    spec.leading_edge_size = config.real("mesh.flat_plate.leading_edge_size");
    spec.first_height = config.real("mesh.flat_plate.first_height");
    spec.y_plus = config.real("mesh.flat_plate.y_plus");
    spec.reynolds = config.real("mesh.flat_plate.reynolds");
    BFSI_REQUIRE(write_to.empty(), core::InputError(config.describe(
                                       "mesh.write_msh", "the flat-plate generator does not write .msh files")));
    return generate_flat_plate(spec);
  }
  AirfoilSpec spec;
  spec.farfield_radius = config.real("mesh.naca0012.farfield_radius");
  spec.surface_size = config.real("mesh.naca0012.surface_size");
  spec.edge_size = config.real("mesh.naca0012.edge_size");
  spec.growth = config.real("mesh.naca0012.growth");
  spec.refinement = static_cast<int>(config.integer("mesh.naca0012.refinement"));
  spec.profile_points = static_cast<int>(config.integer("mesh.naca0012.profile_points"));
  spec.angle_deg = config.real("mesh.naca0012.angle");
  return generate_naca0012(spec, write_to);
}

}  // namespace

MeshData mesh_data_from_case(const io::Case& config) {
  const std::string write = config.string("mesh.write_msh");
  const std::filesystem::path write_to = write.empty() ? std::filesystem::path() : relative_to_case(config, write);
  const double extrude = config.real("mesh.write_msh_extrude");
  if (extrude <= 0.0) return build_mesh_data(config, write_to);
  BFSI_REQUIRE(!write_to.empty(), core::InputError(config.describe(
                                      "mesh.write_msh_extrude", "an extruded copy needs mesh.write_msh (the file)")));
  MeshData data = build_mesh_data(config, {});
  BFSI_REQUIRE(data.dim == 2, core::InputError(config.describe("mesh.write_msh_extrude", "the mesh is not 2D")));
  write_msh_extruded(data, extrude, write_to);
  return data;
}

}  // namespace bfsi::mesh
