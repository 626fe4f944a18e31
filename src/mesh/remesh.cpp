// Re-meshing inside a kept boundary with Gmsh, sizes from the current mesh.
#include "mesh/remesh.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <cmath>
#include <map>
#include <unordered_map>

#include "mesh/gmsh_internal.hpp"
#include "mesh/quality.hpp"

namespace bfsi::mesh {

using namespace detail;

namespace {

/// A boundary face as an edge with the region on its left.
struct Edge {
  Index a = 0, b = 0, face = 0;
};

/// The boundary as closed loops of edges, each with the region on its left: the outer loop runs
/// counter-clockwise (positive area), the holes clockwise.
std::vector<std::vector<Edge>> boundary_loops(const Mesh& m) {
  std::unordered_map<Index, Edge> leaving;  // the edge that leaves each boundary node
  for (Index f = m.n_interior_faces(); f < m.n_faces(); ++f) {
    const auto nodes = m.face_nodes(f);
    Edge e{nodes[0], nodes[1], f};
    const Vector3 t = m.nodes()[std::size_t(e.b)] - m.nodes()[std::size_t(e.a)];
    const Vector3& out = m.face_area(f);  // out of the region
    if (out.x() * t.y() - out.y() * t.x() < 0.0) std::swap(e.a, e.b);
    BFSI_REQUIRE(leaving.emplace(e.a, e).second,
                 core::InputError(fmt::format("re-meshing: boundary node {} has more than two boundary faces", e.a)));
  }
  std::vector<std::vector<Edge>> loops;
  std::vector<char> done(std::size_t(m.n_faces()), 0);
  for (Index f = m.n_interior_faces(); f < m.n_faces(); ++f) {
    if (done[std::size_t(f)] != 0) continue;
    const auto nodes = m.face_nodes(f);
    auto first = leaving.find(nodes[0]);
    if (first == leaving.end() || first->second.face != f) first = leaving.find(nodes[1]);
    BFSI_REQUIRE(first != leaving.end() && first->second.face == f,
                 core::LogicError(fmt::format("re-meshing: boundary face {} is not in its loop", f)));
    Edge e = first->second;
    std::vector<Edge> loop;
    const Index start = e.a;
    while (true) {
      BFSI_REQUIRE(done[std::size_t(e.face)] == 0,
                   core::InputError(fmt::format("re-meshing: the boundary through face {} does not close", e.face)));
      done[std::size_t(e.face)] = 1;
      loop.push_back(e);
      if (e.b == start) break;
      const auto next = leaving.find(e.b);
      BFSI_REQUIRE(next != leaving.end(),
                   core::InputError(fmt::format("re-meshing: the boundary ends at node {} (an open loop)", e.b)));
      e = next->second;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

double signed_area(const Mesh& m, const std::vector<Edge>& loop) {
  double twice = 0.0;
  for (const Edge& e : loop) {
    const Vector3& p = m.nodes()[std::size_t(e.a)];
    const Vector3& q = m.nodes()[std::size_t(e.b)];
    twice += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * twice;
}

/// A list-based Gmsh view of the cell sizes at the nodes (triangles and quadrilaterals), for the
/// PostView size field.
int size_view(const Mesh& m, const std::vector<double>& size) {
  std::vector<double> triangles, quadrilaterals;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto cn = m.cell_nodes(c);
    std::vector<double>& out = cn.size() == 3 ? triangles : quadrilaterals;
    for (int k = 0; k < 3; ++k) {
      for (const Index v : cn) out.push_back(m.nodes()[std::size_t(v)][k]);
    }
    for (const Index v : cn) out.push_back(size[std::size_t(v)]);
  }
  const int view = gmsh::view::add("cell size");
  if (!triangles.empty()) gmsh::view::addListData(view, "ST", int(triangles.size() / 12), triangles);
  if (!quadrilaterals.empty()) gmsh::view::addListData(view, "SQ", int(quadrilaterals.size() / 16), quadrilaterals);
  return view;
}

}  // namespace

namespace {

/// One Gmsh meshing of the region inside `loops` with the node sizes `size` as the background field.
MeshData mesh_inside(const Mesh& m, const std::vector<std::vector<Edge>>& loops, const std::vector<double>& size) {
  GmshSession session;
  MeshData data;
  gmsh_call("re-mesh", [&] {
    namespace geo = gmsh::model::geo;
    namespace field = gmsh::model::mesh::field;
    std::unordered_map<Index, int> point;  // boundary node -> Gmsh point
    std::map<Index, std::vector<int>> patch_lines;
    int outer = -1;
    std::vector<int> holes;
    for (const std::vector<Edge>& loop : loops) {
      std::vector<int> lines;
      for (const Edge& e : loop) {
        for (const Index v : {e.a, e.b}) {
          if (point.count(v) == 0) {
            const Vector3& x = m.nodes()[std::size_t(v)];
            point[v] = geo::addPoint(x.x(), x.y(), 0.0, size[std::size_t(v)]);
          }
        }
        const int line = geo::addLine(point.at(e.a), point.at(e.b));
        geo::mesh::setTransfiniteCurve(line, 2);  // the boundary face itself: no new node on it
        lines.push_back(line);
        patch_lines[m.face_patch(e.face)].push_back(line);
      }
      const int curve_loop = geo::addCurveLoop(lines);
      if (signed_area(m, loop) > 0.0) {
        BFSI_REQUIRE(outer < 0, core::InputError("re-meshing: the mesh covers more than one region"));
        outer = curve_loop;
      } else {
        holes.push_back(curve_loop);
      }
    }
    BFSI_REQUIRE(outer >= 0, core::InputError("re-meshing: the boundary has no outer loop"));
    std::vector<int> surface_loops{outer};
    surface_loops.insert(surface_loops.end(), holes.begin(), holes.end());
    const int surface = geo::addPlaneSurface(surface_loops);
    geo::synchronize();
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
      const auto lines = patch_lines.find(Index(p));
      if (lines != patch_lines.end()) physical(1, lines->second, m.patches()[p].name);
    }
    physical(2, {surface}, "fluid");

    const int view = size_view(m, size);
    const int background = field::add("PostView");
    try {
      field::setNumber(background, "ViewTag", view);
    } catch (...) {
      set_field_number(background, {"ViewIndex", "IView"}, gmsh::view::getIndex(view));
    }
    field::setAsBackgroundMesh(background);
    set_option({"Mesh.MeshSizeExtendFromBoundary", "Mesh.CharacteristicLengthExtendFromBoundary"}, 0);
    set_option({"Mesh.MeshSizeFromPoints", "Mesh.CharacteristicLengthFromPoints"}, 0);
    set_option({"Mesh.MeshSizeFromCurvature", "Mesh.CharacteristicLengthFromCurvature"}, 0);
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::model::mesh::generate(2);
    data = extract_model("re-mesh");
  });
  return data;
}

}  // namespace

namespace gmsh_backend {

MeshData remesh(const Mesh& m, const RemeshOptions& options) {
  BFSI_REQUIRE(m.dim() == 2, core::InputError("re-meshing: only 2D meshes are supported"));
  BFSI_REQUIRE(options.size_factor > 0.0, core::InputError("re-meshing: the size factor must be positive"));
  const std::vector<std::vector<Edge>> loops = boundary_loops(m);
  std::vector<double> size = node_sizes(m);
  for (double& h : size) h *= options.size_factor;
  // Gmsh's cells come out somewhat smaller than the mean edge lengths it is given (about 6 % more cells
  // on the flap mesh), which repeated re-meshing would compound: the sizes are corrected once by the
  // square root of the cell-count ratio.
  const double target =
      options.target_cells > 0.0 ? options.target_cells : m.n_cells() / (options.size_factor * options.size_factor);
  MeshData data = mesh_inside(m, loops, size);
  const double ratio = data.n_cells() / target;
  if (std::abs(ratio - 1.0) > 0.005) {
    for (double& h : size) h *= std::sqrt(ratio);
    data = mesh_inside(m, loops, size);
  }
  const Mesh fresh(data);
  BFSI_REQUIRE(fresh.n_boundary_faces() == m.n_boundary_faces(),
               core::RuntimeError(fmt::format("re-meshing: Gmsh changed the boundary ({} faces, not {})",
                                              fresh.n_boundary_faces(), m.n_boundary_faces())));
  const Index bad = first_invalid_cell(fresh);
  BFSI_REQUIRE(bad < 0, core::RuntimeError(fmt::format("re-meshing: Gmsh made an invalid cell ({})", bad)));
  return data;
}

}  // namespace gmsh_backend

}  // namespace bfsi::mesh
