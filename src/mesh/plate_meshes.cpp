// Gmsh generators of the body-with-plate geometries.
#include "mesh/plate_meshes.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/gmsh_internal.hpp"
#include "mesh/quality.hpp"

namespace bfsi::mesh {

using namespace detail;

namespace {

/// The inner boundary of a body-with-plate domain: its curves by part and the convex corners that get
/// boundary-layer fans.
struct Obstacle {
  std::vector<int> body_curves, plate_curves, fan_points;
  std::string body_name, plate_name;
};

void check_options(const PlateMeshOptions& o, const std::string& what) {
  BFSI_REQUIRE(o.size > 0 && o.body_size > 0 && o.plate_size > 0 && o.growth > 0,
               core::InputError(fmt::format("{}: cell sizes and growth must be positive", what)));
  BFSI_REQUIRE(o.refinement >= 0 && o.refinement <= 8,
               core::InputError(fmt::format("{}: refinement {} is not in 0..8", what, o.refinement)));
  BFSI_REQUIRE(o.boundary_layers >= 0 && (o.boundary_layers == 0 || (o.first_layer > 0 && o.layer_ratio >= 1.0)),
               core::InputError(fmt::format("{}: boundary layers need a positive first layer and a ratio >= 1", what)));
  // Gmsh 4.8 recombining a mesh with boundary layers crashed (turek_hron) or gave overlapping cells
  // (capsule_strip, closure error 0.99); the layers are quadrilaterals already.
  BFSI_REQUIRE(o.boundary_layers == 0 || !o.quadrilaterals,
               core::InputError(fmt::format("{}: boundary layers with cell = quadrilateral are not supported (Gmsh 4.8 "
                                            "fails to recombine them); the layers are quadrilaterals anyway",
                                            what)));
}

/// Size field, boundary layers, cell type; meshes the surface, names the obstacle's patches and
/// returns the mesh.
MeshData mesh_domain(const Obstacle& obstacle, const PlateMeshOptions& o, const std::string& source,
                     const std::filesystem::path& write_to) {
  namespace field = gmsh::model::mesh::field;
  auto as_doubles = [](const std::vector<int>& tags) { return std::vector<double>(tags.begin(), tags.end()); };
  physical(1, obstacle.body_curves, obstacle.body_name);
  const bool plate = !obstacle.plate_curves.empty();  // the capsule may have no strip
  if (plate) physical(1, obstacle.plate_curves, obstacle.plate_name);

  const double scale = std::pow(2.0, o.refinement);
  const int d_body = field::add("Distance");
  set_field_numbers(d_body, {"CurvesList", "EdgesList"}, as_doubles(obstacle.body_curves));
  set_field_number(d_body, {"NumPointsPerCurve", "NNodesByEdge", "Sampling"}, 400);
  const int d_plate = field::add("Distance");
  set_field_numbers(d_plate, {"CurvesList", "EdgesList"}, as_doubles(obstacle.plate_curves));
  set_field_number(d_plate, {"NumPointsPerCurve", "NNodesByEdge", "Sampling"}, 400);
  const int h_body = field::add("MathEval");
  field::setString(h_body, "F", fmt::format("({} + {} * F{}) / {}", o.body_size, o.growth, d_body, scale));
  const int h_plate = field::add("MathEval");
  field::setString(h_plate, "F", fmt::format("({} + {} * F{}) / {}", o.plate_size, o.growth, d_plate, scale));
  const int h_far = field::add("MathEval");
  field::setString(h_far, "F", fmt::format("{} / {}", o.size, scale));
  const int h_min = field::add("Min");
  set_field_numbers(h_min, {"FieldsList"}, {double(h_body), double(h_plate), double(h_far)});
  field::setAsBackgroundMesh(h_min);
  set_option({"Mesh.MeshSizeExtendFromBoundary", "Mesh.CharacteristicLengthExtendFromBoundary"}, 0);
  set_option({"Mesh.MeshSizeFromPoints", "Mesh.CharacteristicLengthFromPoints"}, 0);
  set_option({"Mesh.MeshSizeFromCurvature", "Mesh.CharacteristicLengthFromCurvature"}, 0);

  if (o.boundary_layers > 0) {
    // Layer heights h1 q^k, k = 0 .. n-1: total h1 (q^n - 1) / (q - 1).
    const double h1 = o.first_layer / scale, q = o.layer_ratio;
    const int n = o.boundary_layers;
    const double total = q > 1.0 ? h1 * (std::pow(q, n) - 1.0) / (q - 1.0) : h1 * n;
    std::vector<int> walls = obstacle.body_curves;
    walls.insert(walls.end(), obstacle.plate_curves.begin(), obstacle.plate_curves.end());
    const int layer = field::add("BoundaryLayer");
    set_field_numbers(layer, {"CurvesList", "EdgesList"}, as_doubles(walls));
    if (!obstacle.fan_points.empty())
      set_field_numbers(layer, {"FanPointsList", "FanNodesList"}, as_doubles(obstacle.fan_points));
    set_field_number(layer, {"Size", "hwall_n"}, h1);
    set_field_number(layer, {"Ratio", "ratio"}, q);
    set_field_number(layer, {"Thickness", "thickness"}, total * (1.0 + 1e-9));
    set_field_number(layer, {"SizeFar", "hfar"}, std::min(o.body_size, o.plate_size) / scale);
    set_field_number(layer, {"Quads"}, 1);
    field::setAsBoundaryLayer(layer);
  }
  // Frontal-Delaunay, recombined by Blossom for quadrilaterals. (Gmsh 4.8's "Frontal-Delaunay for
  // quads", algorithm 8, crashes with a background size field on these geometries.)
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  if (o.quadrilaterals) {
    gmsh::option::setNumber("Mesh.RecombineAll", 1);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
  }
  gmsh::model::mesh::generate(2);
  MeshData data = extract_model(source);
  // Refuse to hand on a mesh with an inverted or overlapping cell (Gmsh does not always say).
  const Index bad = first_invalid_cell(Mesh(data));
  BFSI_REQUIRE(bad < 0, core::RuntimeError(fmt::format("{}: Gmsh made an invalid cell ({}); change the cell sizes or "
                                                       "the boundary layers",
                                                       source, bad)));
  write_model(write_to);
  return data;
}

/// Adds a rectangle loop of four lines from (x0, y0) to (x1, y1); returns {bottom, right, top, left}.
std::array<int, 4> rectangle(double x0, double y0, double x1, double y1) {
  namespace geo = gmsh::model::geo;
  const int p1 = geo::addPoint(x0, y0, 0), p2 = geo::addPoint(x1, y0, 0);
  const int p3 = geo::addPoint(x1, y1, 0), p4 = geo::addPoint(x0, y1, 0);
  return {geo::addLine(p1, p2), geo::addLine(p2, p3), geo::addLine(p3, p4), geo::addLine(p4, p1)};
}

/// A closed polyline through `points` (x, y); returns its points and its lines (line k from point k).
std::pair<std::vector<int>, std::vector<int>> polyline(const std::vector<std::array<double, 2>>& points) {
  namespace geo = gmsh::model::geo;
  std::vector<int> tags, lines;
  for (const auto& p : points) tags.push_back(geo::addPoint(p[0], p[1], 0));
  for (std::size_t k = 0; k < tags.size(); ++k) lines.push_back(geo::addLine(tags[k], tags[(k + 1) % tags.size()]));
  return {tags, lines};
}

}  // namespace

namespace gmsh_backend {

MeshData generate_square_flap(const SquareFlapSpec& s, const std::filesystem::path& write_to) {
  check_options(s.mesh, "square_flap");
  BFSI_REQUIRE(s.side > 0 && s.flap_length > 0 && s.flap_thickness > 0 && s.flap_thickness < s.side,
               core::InputError("square_flap: the flap must be thinner than the square, all sizes positive"));
  BFSI_REQUIRE(s.square_x > 0 && s.square_x + s.side + s.flap_length < s.length && s.centre_y - s.side / 2 > 0 &&
                   s.centre_y + s.side / 2 < s.height,
               core::InputError("square_flap: the square and its flap must lie inside the channel"));
  GmshSession session;
  MeshData data;
  gmsh_call("generate the square with its flap", [&] {
    namespace geo = gmsh::model::geo;
    const auto outer = rectangle(0, 0, s.length, s.height);
    const double x0 = s.square_x, x1 = s.square_x + s.side, x2 = x1 + s.flap_length;
    const double c = s.centre_y, a = s.side / 2, t = s.flap_thickness / 2;
    // Counter-clockwise: square bottom, rear below the flap, flap bottom, tip, top, rear above, top, front.
    const auto [points, lines] = polyline(
        {{x0, c - a}, {x1, c - a}, {x1, c - t}, {x2, c - t}, {x2, c + t}, {x1, c + t}, {x1, c + a}, {x0, c + a}});
    const int outer_loop = geo::addCurveLoop({outer[0], outer[1], outer[2], outer[3]});
    const int inner_loop = geo::addCurveLoop(lines);
    const int surface = geo::addPlaneSurface({outer_loop, inner_loop});
    geo::synchronize();
    physical(1, {outer[3]}, "inlet");
    physical(1, {outer[1]}, "outlet");
    physical(1, {outer[0], outer[2]}, "walls");
    physical(2, {surface}, "fluid");
    Obstacle obstacle{{lines[0], lines[1], lines[5], lines[6], lines[7]},
                      {lines[2], lines[3], lines[4]},
                      {points[0], points[1], points[3], points[4], points[6], points[7]},
                      "square",
                      "flap"};
    data = mesh_domain(obstacle, s.mesh, "square_flap", write_to);
  });
  return data;
}

MeshData generate_turek_hron(const TurekHronSpec& s, const std::filesystem::path& write_to) {
  check_options(s.mesh, "turek_hron");
  const double r = s.radius, t = s.flag_thickness / 2;
  BFSI_REQUIRE(r > 0 && s.flag_length > 0 && t > 0 && t < 0.5 * r,
               core::InputError("turek_hron: the flag must be thinner than the cylinder's radius, sizes positive"));
  BFSI_REQUIRE(s.centre_x - r > 0 && s.centre_x + r + s.flag_length < s.length && s.centre_y - r > 0 &&
                   s.centre_y + r < s.height,
               core::InputError("turek_hron: the cylinder and its flag must lie inside the channel"));
  GmshSession session;
  MeshData data;
  gmsh_call("generate the Turek-Hron cylinder with its flag", [&] {
    namespace geo = gmsh::model::geo;
    const auto outer = rectangle(0, 0, s.length, s.height);
    const double cx = s.centre_x, cy = s.centre_y;
    const double xj = cx + std::sqrt(r * r - t * t);  // where the flag's faces meet the circle
    const double xt = cx + r + s.flag_length;
    const int centre = geo::addPoint(cx, cy, 0);
    const int j1 = geo::addPoint(xj, cy - t, 0), t1 = geo::addPoint(xt, cy - t, 0);
    const int t2 = geo::addPoint(xt, cy + t, 0), j2 = geo::addPoint(xj, cy + t, 0);
    const int top = geo::addPoint(cx, cy + r, 0), left = geo::addPoint(cx - r, cy, 0);
    const int bottom = geo::addPoint(cx, cy - r, 0);
    const int flag_bottom = geo::addLine(j1, t1), flag_tip = geo::addLine(t1, t2), flag_top = geo::addLine(t2, j2);
    // Arcs of less than pi each, counter-clockwise from the flag's top face round the front.
    const int a1 = geo::addCircleArc(j2, centre, top), a2 = geo::addCircleArc(top, centre, left);
    const int a3 = geo::addCircleArc(left, centre, bottom), a4 = geo::addCircleArc(bottom, centre, j1);
    const int outer_loop = geo::addCurveLoop({outer[0], outer[1], outer[2], outer[3]});
    const int inner_loop = geo::addCurveLoop({flag_bottom, flag_tip, flag_top, a1, a2, a3, a4});
    const int surface = geo::addPlaneSurface({outer_loop, inner_loop});
    geo::synchronize();
    physical(1, {outer[3]}, "inlet");
    physical(1, {outer[1]}, "outlet");
    physical(1, {outer[0], outer[2]}, "walls");
    physical(2, {surface}, "fluid");
    Obstacle obstacle{{a1, a2, a3, a4}, {flag_bottom, flag_tip, flag_top}, {t1, t2}, "cylinder", "flag"};
    data = mesh_domain(obstacle, s.mesh, "turek_hron", write_to);
  });
  return data;
}

MeshData generate_capsule_strip(const CapsuleStripSpec& s, const std::filesystem::path& write_to) {
  check_options(s.mesh, "capsule_strip");
  const double a = s.body_diameter / 2, t = s.strip_thickness / 2;
  BFSI_REQUIRE(s.body_length > 0 && a > 0 && s.strip_length >= 0 && t > 0 && t < a,
               core::InputError("capsule_strip: the strip must be thinner than the body, all sizes positive "
                                "(strip_length 0: the body alone)"));
  const bool strip = s.strip_length > 0;
  const double xc = 0.5 * (s.body_length + s.strip_length);
  BFSI_REQUIRE(s.farfield_radius > 2.0 * std::hypot(xc, a),
               core::InputError("capsule_strip: the far field must be at least twice the body's size away"));
  GmshSession session;
  MeshData data;
  gmsh_call("generate the capsule with its strip", [&] {
    namespace geo = gmsh::model::geo;
    const double xb = s.body_length, xt = xb + s.strip_length, rf = s.farfield_radius;
    // Counter-clockwise from the nose's lower corner: body bottom, base below the strip, strip, base
    // above, body top, nose (without a strip: bottom, base, top, nose).
    const auto [points, lines] =
        strip ? polyline({{0, -a}, {xb, -a}, {xb, -t}, {xt, -t}, {xt, t}, {xb, t}, {xb, a}, {0, a}})
              : polyline({{0, -a}, {xb, -a}, {xb, a}, {0, a}});
    const int c = geo::addPoint(xc, 0, 0);
    const int f1 = geo::addPoint(xc + rf, 0, 0), f2 = geo::addPoint(xc, rf, 0), f3 = geo::addPoint(xc - rf, 0, 0),
              f4 = geo::addPoint(xc, -rf, 0);
    const int r1 = geo::addCircleArc(f1, c, f2), r2 = geo::addCircleArc(f2, c, f3), r3 = geo::addCircleArc(f3, c, f4),
              r4 = geo::addCircleArc(f4, c, f1);
    const int outer_loop = geo::addCurveLoop({r1, r2, r3, r4});
    const int inner_loop = geo::addCurveLoop(lines);
    const int surface = geo::addPlaneSurface({outer_loop, inner_loop});
    geo::synchronize();
    physical(1, {r1, r2, r3, r4}, "farfield");
    physical(2, {surface}, "fluid");
    Obstacle obstacle = strip ? Obstacle{{lines[0], lines[1], lines[5], lines[6], lines[7]},
                                         {lines[2], lines[3], lines[4]},
                                         {points[0], points[1], points[3], points[4], points[6], points[7]},
                                         "body",
                                         "strip"}
                              : Obstacle{lines, {}, points, "body", "strip"};
    data = mesh_domain(obstacle, s.mesh, "capsule_strip", write_to);
  });
  return data;
}

}  // namespace gmsh_backend

}  // namespace bfsi::mesh
