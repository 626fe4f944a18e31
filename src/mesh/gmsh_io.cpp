// Mesh generation and import through Gmsh's C++ API.
#include "mesh/gmsh_io.hpp"

#include <fmt/format.h>
#include <gmsh.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <set>
#include <unordered_map>

#include "core/error.hpp"
#include "core/log.hpp"
#include "mesh/gmsh_internal.hpp"

namespace bfsi::mesh {

namespace detail {

GmshSession::GmshSession() : lock_(mutex()) {
#ifdef _OPENMP
  threads_ = omp_get_max_threads();
#endif
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 2);
  gmsh::model::add("bfsi");
}

GmshSession::~GmshSession() {
  gmsh::finalize();
#ifdef _OPENMP
  omp_set_num_threads(threads_);
#endif
}

std::mutex& GmshSession::mutex() {
  static std::mutex m;
  return m;
}

std::string last_gmsh_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? std::string("unknown Gmsh error") : error;
}

/// Sets an option that changed name between Gmsh versions: the first name that Gmsh accepts wins.
void set_option(std::initializer_list<const char*> names, double value) {
  for (const char* name : names) {
    try {
      gmsh::option::setNumber(name, value);
      return;
    } catch (...) {
    }
  }
}

void set_field_numbers(int field, std::initializer_list<const char*> names, const std::vector<double>& values) {
  for (const char* name : names) {
    try {
      gmsh::model::mesh::field::setNumbers(field, name, values);
      return;
    } catch (...) {
    }
  }
  throw core::RuntimeError(fmt::format("Gmsh field option {} is not known to this Gmsh", *names.begin()));
}

void set_field_number(int field, std::initializer_list<const char*> names, double value) {
  for (const char* name : names) {
    try {
      gmsh::model::mesh::field::setNumber(field, name, value);
      return;
    } catch (...) {
    }
  }
  throw core::RuntimeError(fmt::format("Gmsh field option {} is not known to this Gmsh", *names.begin()));
}

/// Copies the current Gmsh model's mesh into MeshData; `source` names it in errors.
MeshData extract_model(const std::string& source) {
  GmshArrays arrays;
  std::vector<double> parametric;
  gmsh::model::mesh::getNodes(arrays.node_tags, arrays.coords, parametric, -1, -1, false, false);
  BFSI_REQUIRE(!arrays.node_tags.empty(), core::InputError(fmt::format("{}: the mesh has no nodes", source)));
  for (int d = 3; d >= 2 && arrays.dim == 0; --d) {
    GmshElements& cells = arrays.cells;
    gmsh::model::mesh::getElements(cells.types, cells.tags, cells.nodes, d, -1);
    for (const auto& tags : cells.tags) {
      if (!tags.empty()) arrays.dim = d;
    }
  }
  BFSI_REQUIRE(arrays.dim > 0, core::InputError(fmt::format("{}: no 2D or 3D elements", source)));

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, arrays.dim - 1);
  for (const auto& [gdim, gtag] : groups) {
    GmshGroup& group = arrays.groups.emplace_back();
    group.tag = gtag;
    gmsh::model::getPhysicalName(gdim, gtag, group.name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(gdim, gtag, entities);
    for (int entity : entities) {
      GmshElements& block = group.entities.emplace_back();
      gmsh::model::mesh::getElements(block.types, block.tags, block.nodes, gdim, entity);
    }
  }
  return mesh_from_gmsh(arrays, source);
}

void write_model(const std::filesystem::path& write_to) {
  if (write_to.empty()) return;
  std::error_code ec;
  if (write_to.has_parent_path()) std::filesystem::create_directories(write_to.parent_path(), ec);
  if (write_to.extension() == ".msh") gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
  gmsh_call("write " + write_to.string(), [&] { gmsh::write(write_to.string()); });
}

int physical(int dim, const std::vector<int>& tags, const std::string& name) {
  const int tag = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, tag, name);
  return tag;
}

}  // namespace detail

using namespace detail;

namespace gmsh_backend {

MeshData read_msh(const std::filesystem::path& file) {
  BFSI_REQUIRE(std::filesystem::exists(file), core::InputError(fmt::format("{}: mesh file not found", file.string())));
  GmshSession session;
  MeshData data;
  try {
    gmsh::open(file.string());
  } catch (...) {
    throw core::InputError(fmt::format("{}: Gmsh cannot read it: {}", file.string(), last_gmsh_error()));
  }
  gmsh_call("read " + file.string(), [&] { data = extract_model(file.string()); });
  return data;
}

MeshData generate_box(const BoxSpec& spec, const std::filesystem::path& write_to) {
  BFSI_REQUIRE(spec.dim == 2 || spec.dim == 3, core::InputError(fmt::format("box: dim {} is not 2 or 3", spec.dim)));
  BFSI_REQUIRE(dimension(spec.type) == spec.dim,
               core::InputError(fmt::format("box: a {} is not a {}D cell", to_string(spec.type), spec.dim)));
  BFSI_REQUIRE(spec.type != CellType::pyramid, core::InputError("box: pyramids are not generated; use a .msh file"));
  for (int k = 0; k < spec.dim; ++k) {
    BFSI_REQUIRE(spec.cells[static_cast<std::size_t>(k)] >= 1 && spec.length[k] > 0.0,
                 core::InputError("box: every direction needs at least one cell and a positive length"));
  }
  GmshSession session;
  MeshData data;
  gmsh_call("generate the box", [&] {
    namespace geo = gmsh::model::geo;
    const Vector3 o = spec.origin;
    const Vector3 l = spec.length;
    const int p1 = geo::addPoint(o.x(), o.y(), o.z());
    const int p2 = geo::addPoint(o.x() + l.x(), o.y(), o.z());
    const int p3 = geo::addPoint(o.x() + l.x(), o.y() + l.y(), o.z());
    const int p4 = geo::addPoint(o.x(), o.y() + l.y(), o.z());
    const int l1 = geo::addLine(p1, p2), l2 = geo::addLine(p2, p3), l3 = geo::addLine(p3, p4),
              l4 = geo::addLine(p4, p1);
    const int loop = geo::addCurveLoop({l1, l2, l3, l4});
    const int surface = geo::addPlaneSurface({loop});
    geo::mesh::setTransfiniteCurve(l1, spec.cells[0] + 1);
    geo::mesh::setTransfiniteCurve(l3, spec.cells[0] + 1);
    geo::mesh::setTransfiniteCurve(l2, spec.cells[1] + 1);
    geo::mesh::setTransfiniteCurve(l4, spec.cells[1] + 1);
    geo::mesh::setTransfiniteSurface(surface, "Left", {p1, p2, p3, p4});
    const bool quads = spec.type == CellType::quadrilateral || spec.type == CellType::hexahedron;
    if (quads) geo::mesh::setRecombine(2, surface);
    if (spec.dim == 2) {
      geo::synchronize();
      physical(1, {l4}, "xmin");
      physical(1, {l2}, "xmax");
      physical(1, {l1}, "ymin");
      physical(1, {l3}, "ymax");
      physical(2, {surface}, "fluid");
      gmsh::model::mesh::generate(2);
    } else {
      gmsh::vectorpair out;
      const bool recombine = spec.type != CellType::tetrahedron;
      geo::extrude({{2, surface}}, 0, 0, l.z(), out, {spec.cells[2]}, {}, recombine);
      geo::synchronize();
      physical(2, {surface}, "zmin");
      physical(2, {out[0].second}, "zmax");
      physical(2, {out[2].second}, "ymin");
      physical(2, {out[3].second}, "xmax");
      physical(2, {out[4].second}, "ymax");
      physical(2, {out[5].second}, "xmin");
      physical(3, {out[1].second}, "fluid");
      gmsh::model::mesh::generate(3);
    }
    data = extract_model("box");
    write_model(write_to);
  });
  return data;
}

MeshData generate_channel_cylinder(const ChannelCylinderSpec& spec, const std::filesystem::path& write_to) {
  BFSI_REQUIRE(spec.radius > 0 && spec.centre_x - spec.radius > 0 && spec.centre_x + spec.radius < spec.length &&
                   spec.centre_y - spec.radius > 0 && spec.centre_y + spec.radius < spec.height,
               core::InputError("channel_cylinder: the cylinder must lie inside the channel"));
  GmshSession session;
  MeshData data;
  gmsh_call("generate the channel with a cylinder", [&] {
    namespace geo = gmsh::model::geo;
    const double h = spec.size, hc = spec.cylinder_size;
    const int p1 = geo::addPoint(0, 0, 0, h), p2 = geo::addPoint(spec.length, 0, 0, h);
    const int p3 = geo::addPoint(spec.length, spec.height, 0, h), p4 = geo::addPoint(0, spec.height, 0, h);
    const int bottom = geo::addLine(p1, p2), outlet = geo::addLine(p2, p3), top = geo::addLine(p3, p4),
              inlet = geo::addLine(p4, p1);
    const double cx = spec.centre_x, cy = spec.centre_y, r = spec.radius;
    const int c = geo::addPoint(cx, cy, 0, hc);
    const int q1 = geo::addPoint(cx + r, cy, 0, hc), q2 = geo::addPoint(cx, cy + r, 0, hc);
    const int q3 = geo::addPoint(cx - r, cy, 0, hc), q4 = geo::addPoint(cx, cy - r, 0, hc);
    const int a1 = geo::addCircleArc(q1, c, q2), a2 = geo::addCircleArc(q2, c, q3), a3 = geo::addCircleArc(q3, c, q4),
              a4 = geo::addCircleArc(q4, c, q1);
    const int outer = geo::addCurveLoop({bottom, outlet, top, inlet});
    const int inner = geo::addCurveLoop({a1, a2, a3, a4});
    const int surface = geo::addPlaneSurface({outer, inner});
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    if (spec.dim == 2) {
      geo::synchronize();
      physical(1, {inlet}, "inlet");
      physical(1, {outlet}, "outlet");
      physical(1, {bottom, top}, "walls");
      physical(1, {a1, a2, a3, a4}, "cylinder");
      physical(2, {surface}, "fluid");
      gmsh::model::mesh::generate(2);
    } else {
      gmsh::vectorpair out;
      geo::extrude({{2, surface}}, 0, 0, spec.depth, out, {spec.layers}, {}, true);
      geo::synchronize();
      physical(2, {surface}, "front");
      physical(2, {out[0].second}, "back");
      physical(2, {out[2].second, out[4].second}, "walls");
      physical(2, {out[3].second}, "outlet");
      physical(2, {out[5].second}, "inlet");
      physical(2, {out[6].second, out[7].second, out[8].second, out[9].second}, "cylinder");
      physical(3, {out[1].second}, "fluid");
      gmsh::model::mesh::generate(3);
    }
    data = extract_model("channel_cylinder");
    write_model(write_to);
  });
  return data;
}

void write_msh_extruded(const MeshData& data, double thickness, const std::filesystem::path& file) {
  BFSI_REQUIRE(data.dim == 2, core::InputError(fmt::format("{}: only a 2D mesh can be extruded", file.string())));
  BFSI_REQUIRE(thickness > 0.0,
               core::InputError(fmt::format("{}: extrusion thickness {} is not positive", file.string(), thickness)));
  const auto n = static_cast<std::size_t>(data.nodes.size());
  // Node k of the 2D mesh has tags k + 1 (z = 0) and k + 1 + n (z = thickness).
  auto bottom = [](Index v) { return static_cast<std::size_t>(v) + 1; };
  auto top = [n](Index v) { return static_cast<std::size_t>(v) + 1 + n; };
  std::vector<std::size_t> node_tags(2 * n);
  std::vector<double> coords(6 * n);
  for (std::size_t k = 0; k < n; ++k) {
    node_tags[k] = k + 1;
    node_tags[k + n] = k + 1 + n;
    for (int layer = 0; layer < 2; ++layer) {
      double* x = &coords[3 * (k + static_cast<std::size_t>(layer) * n)];
      x[0] = data.nodes[k].x();
      x[1] = data.nodes[k].y();
      x[2] = layer * thickness;
    }
  }
  // Cells (Gmsh types 6 = prism, 5 = hexahedron) with their 2D face counter-clockwise seen from +z,
  // so that the bottom face points down and the volume is positive; front (z = 0) and back
  // (z = thickness) faces (2 = triangle, 3 = quadrilateral) pointing out of the layer.
  std::vector<std::size_t> prisms, hexahedra, front_tri, front_quad, back_tri, back_quad;
  std::vector<Index> ring;
  for (Index c = 0; c < data.n_cells(); ++c) {
    const auto first = static_cast<std::size_t>(data.cell_offsets[static_cast<std::size_t>(c)]);
    const auto last = static_cast<std::size_t>(data.cell_offsets[static_cast<std::size_t>(c) + 1]);
    ring.assign(data.cell_nodes.begin() + static_cast<std::ptrdiff_t>(first),
                data.cell_nodes.begin() + static_cast<std::ptrdiff_t>(last));
    double twice_area = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vector3& a = data.nodes[static_cast<std::size_t>(ring[k])];
      const Vector3& b = data.nodes[static_cast<std::size_t>(ring[(k + 1) % ring.size()])];
      twice_area += a.x() * b.y() - b.x() * a.y();
    }
    if (twice_area < 0.0) std::reverse(ring.begin() + 1, ring.end());
    const CellType type = data.cell_types[static_cast<std::size_t>(c)];
    BFSI_REQUIRE(type == CellType::triangle || type == CellType::quadrilateral,
                 core::InputError(fmt::format("{}: a {} cannot be extruded", file.string(), to_string(type))));
    auto& cells = type == CellType::triangle ? prisms : hexahedra;
    auto& front = type == CellType::triangle ? front_tri : front_quad;
    auto& back = type == CellType::triangle ? back_tri : back_quad;
    for (Index v : ring) cells.push_back(bottom(v));
    for (Index v : ring) cells.push_back(top(v));
    front.push_back(bottom(ring[0]));
    for (std::size_t k = ring.size() - 1; k >= 1; --k) front.push_back(bottom(ring[k]));
    for (Index v : ring) back.push_back(top(v));
  }
  std::vector<std::vector<std::size_t>> patch_quads(data.patch_names.size());
  for (std::size_t f = 0; f + 1 < data.bface_offsets.size(); ++f) {
    const auto first = static_cast<std::size_t>(data.bface_offsets[f]);
    BFSI_REQUIRE(data.bface_offsets[f + 1] - data.bface_offsets[f] == 2,
                 core::InputError(fmt::format("{}: a 2D boundary face must be an edge", file.string())));
    const Index p = data.bface_nodes[first], q = data.bface_nodes[first + 1];
    auto& quads = patch_quads[static_cast<std::size_t>(data.bface_patch[f])];
    for (std::size_t tag : {bottom(p), bottom(q), top(q), top(p)}) quads.push_back(tag);
  }

  GmshSession session;
  gmsh_call("write the extruded mesh " + file.string(), [&] {
    namespace gm = gmsh::model::mesh;
    const int volume = gmsh::model::addDiscreteEntity(3);
    gm::addNodes(3, volume, node_tags, coords);
    if (!prisms.empty()) gm::addElementsByType(volume, 6, {}, prisms);
    if (!hexahedra.empty()) gm::addElementsByType(volume, 5, {}, hexahedra);
    const int front = gmsh::model::addDiscreteEntity(2);
    const int back = gmsh::model::addDiscreteEntity(2);
    if (!front_tri.empty()) gm::addElementsByType(front, 2, {}, front_tri);
    if (!front_quad.empty()) gm::addElementsByType(front, 3, {}, front_quad);
    if (!back_tri.empty()) gm::addElementsByType(back, 2, {}, back_tri);
    if (!back_quad.empty()) gm::addElementsByType(back, 3, {}, back_quad);
    physical(2, {front, back}, "frontAndBack");
    for (std::size_t p = 0; p < patch_quads.size(); ++p) {
      if (patch_quads[p].empty()) continue;
      const int side = gmsh::model::addDiscreteEntity(2);
      gm::addElementsByType(side, 3, {}, patch_quads[p]);
      physical(2, {side}, data.patch_names[p]);
    }
    physical(3, {volume}, "fluid");
    write_model(file);
  });
}

MeshData generate_naca0012(const AirfoilSpec& spec, const std::filesystem::path& write_to) {
  BFSI_REQUIRE(spec.farfield_radius > 2.0, core::InputError("naca0012: the far field must be more than 2 chords away"));
  BFSI_REQUIRE(spec.profile_points >= 20, core::InputError("naca0012: profile_points must be at least 20"));
  GmshSession session;
  MeshData data;
  gmsh_call("generate the NACA 0012 mesh", [&] {
    namespace geo = gmsh::model::geo;
    const double angle = spec.angle_deg * std::numbers::pi / 180.0;
    auto point = [&](double x, double y) {
      // Nose up by `angle` about mid-chord.
      const double dx = x - 0.5;
      return geo::addPoint(0.5 + dx * std::cos(angle) + y * std::sin(angle),
                           -dx * std::sin(angle) + y * std::cos(angle), 0.0);
    };
    // Three splines, so that the leading edge lies inside one of them and has no kink: the upper
    // surface from the trailing edge to x_j, the nose from x_j over the leading edge back to x_j,
    // and the lower surface from x_j to the trailing edge.
    const int n = spec.profile_points;
    auto station = [&](int i) { return 0.5 * (1.0 + std::cos(std::numbers::pi * i / n)); };  // i = 0: TE
    const int joint = n / 2;                                                                 // x_j = 0.5
    const int te = point(1.0, 0.0);
    const int le = point(0.0, 0.0);
    std::vector<int> upper{te}, nose, lower;
    for (int i = 1; i <= joint; ++i) upper.push_back(point(station(i), naca0012_half_thickness(station(i))));
    nose.push_back(upper.back());
    for (int i = joint + 1; i < n; ++i) nose.push_back(point(station(i), naca0012_half_thickness(station(i))));
    nose.push_back(le);
    for (int i = n - 1; i >= joint; --i) nose.push_back(point(station(i), -naca0012_half_thickness(station(i))));
    lower.push_back(nose.back());
    for (int i = joint - 1; i >= 1; --i) lower.push_back(point(station(i), -naca0012_half_thickness(station(i))));
    lower.push_back(te);
    const int su = geo::addSpline(upper);
    const int sn = geo::addSpline(nose);
    const int sl = geo::addSpline(lower);
    const double r = spec.farfield_radius;
    const int c = geo::addPoint(0.5, 0, 0);
    const int f1 = geo::addPoint(0.5 + r, 0, 0), f2 = geo::addPoint(0.5, r, 0), f3 = geo::addPoint(0.5 - r, 0, 0),
              f4 = geo::addPoint(0.5, -r, 0);
    const int a1 = geo::addCircleArc(f1, c, f2), a2 = geo::addCircleArc(f2, c, f3), a3 = geo::addCircleArc(f3, c, f4),
              a4 = geo::addCircleArc(f4, c, f1);
    const int outer = geo::addCurveLoop({a1, a2, a3, a4});
    const int inner = geo::addCurveLoop({su, sn, sl});
    const int surface = geo::addPlaneSurface({outer, inner});
    geo::synchronize();
    physical(1, {su, sn, sl}, "wall");
    physical(1, {a1, a2, a3, a4}, "farfield");
    physical(2, {surface}, "fluid");

    namespace field = gmsh::model::mesh::field;
    const double scale = std::pow(2.0, spec.refinement);
    const int d_wall = field::add("Distance");
    set_field_numbers(d_wall, {"CurvesList", "EdgesList"},
                      {static_cast<double>(su), static_cast<double>(sn), static_cast<double>(sl)});
    set_field_number(d_wall, {"NumPointsPerCurve", "NNodesByEdge", "Sampling"}, 4.0 * n);
    const int d_edge = field::add("Distance");
    set_field_numbers(d_edge, {"PointsList", "NodesList"}, {static_cast<double>(le), static_cast<double>(te)});
    const int h_wall = field::add("MathEval");
    field::setString(h_wall, "F", fmt::format("({} + {} * F{}) / {}", spec.surface_size, spec.growth, d_wall, scale));
    const int h_edge = field::add("MathEval");
    field::setString(h_edge, "F", fmt::format("({} + {} * F{}) / {}", spec.edge_size, spec.growth, d_edge, scale));
    const int h_min = field::add("Min");
    set_field_numbers(h_min, {"FieldsList"}, {static_cast<double>(h_wall), static_cast<double>(h_edge)});
    field::setAsBackgroundMesh(h_min);
    set_option({"Mesh.MeshSizeExtendFromBoundary", "Mesh.CharacteristicLengthExtendFromBoundary"}, 0);
    set_option({"Mesh.MeshSizeFromPoints", "Mesh.CharacteristicLengthFromPoints"}, 0);
    set_option({"Mesh.MeshSizeFromCurvature", "Mesh.CharacteristicLengthFromCurvature"}, 0);
    // MeshAdapt: Frontal-Delaunay (6) and Delaunay (5) leave sliver triangles of three consecutive
    // surface nodes inside the thin trailing-edge region once the edge size is about 0.001 chord.
    gmsh::option::setNumber("Mesh.Algorithm", 1);
    gmsh::model::mesh::generate(2);
    data = extract_model("naca0012");
    write_model(write_to);
  });
  return data;
}

}  // namespace gmsh_backend

}  // namespace bfsi::mesh
