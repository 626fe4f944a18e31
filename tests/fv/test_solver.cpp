// Unit tests of the solver: free-stream preservation on distorted meshes, conservation, loads.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;

namespace {

mesh::Mesh distorted_box(int dim, mesh::CellType type, int n) {
  mesh::BoxSpec spec;
  spec.dim = dim;
  spec.type = type;
  spec.cells = {n, n, dim == 3 ? n : 1};
  mesh::MeshData data = mesh::generate_box(spec);
  mesh::jitter_interior_nodes(data, 0.3 / n, 42u);
  return mesh::Mesh(data);
}

Settings farfield_settings(int dim) {
  Settings s;
  s.freestream.mach = 0.6;
  s.freestream.alpha_deg = 17.0;
  s.freestream.beta_deg = dim == 3 ? 8.0 : 0.0;
  for (const char* p : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
    BoundarySpec b;
    b.patch = p;
    b.type = BoundaryType::farfield;
    if (dim == 3 || p[0] != 'z') s.boundaries.push_back(b);
  }
  return s;
}

}  // namespace

TEST(FvSolver, FreeStreamIsPreservedOnDistortedMeshes) {
  struct Case {
    int dim;
    mesh::CellType type;
  };
  for (const Case c :
       {Case{2, mesh::CellType::triangle}, Case{2, mesh::CellType::quadrilateral}, Case{3, mesh::CellType::tetrahedron},
        Case{3, mesh::CellType::prism}, Case{3, mesh::CellType::hexahedron}}) {
    const mesh::Mesh m = distorted_box(c.dim, c.type, c.dim == 2 ? 12 : 5);
    for (FluxScheme flux : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up}) {
      Settings s = farfield_settings(c.dim);
      s.flux = flux;
      s.viscous = true;
      Solver solver(m, s);
      solver.set_freestream();
      solver.compute_residual(0.0);
      // Scale: the momentum flux rho V^2 + p through a unit area.
      const Primitive w = solver.freestream();
      const double scale = w[4] + w[0] * velocity(w).squaredNorm();
      double worst = 0.0;
      for (mesh::Index cell = 0; cell < m.n_cells(); ++cell) {
        const double h = std::pow(m.cell_volume(cell), 1.0 / c.dim);
        worst = std::max(worst, solver.residual(cell).cwiseAbs().maxCoeff() / (scale * std::pow(h, c.dim - 1)));
      }
      EXPECT_LT(worst, 1e-11) << c.dim << "D " << mesh::to_string(c.type) << " " << to_string(flux);
    }
  }
}

TEST(FvSolver, InteriorFluxesCancelInTheSum) {
  // In a closed box of slip walls the residuals sum to the wall pressure forces only: no mass and
  // no energy may appear, whatever the (non-uniform) state.
  const mesh::Mesh m = distorted_box(2, mesh::CellType::triangle, 10);
  Settings s = farfield_settings(2);
  for (auto& b : s.boundaries) b.type = BoundaryType::slip_wall;
  Solver solver(m, s);
  solver.set_state([](const Vector3& x) {
    Primitive w;
    w << 1.0 + 0.2 * std::sin(6 * x.x()), 50 * x.y(), -30 * x.x(), 0.0, 1e5 * (1 + 0.1 * x.x() * x.y());
    return w;
  });
  solver.compute_residual(0.0);
  State total = State::Zero();
  for (mesh::Index c = 0; c < m.n_cells(); ++c) total += solver.residual(c);
  EXPECT_NEAR(total[0], 0.0, 1e-9);
  EXPECT_NEAR(total[4], 0.0, 1e-3);  // energy flux scale 1e7 over a unit box
  Vector3 force = Vector3::Zero();
  for (const PatchLoads& l : solver.loads()) force += l.force();
  EXPECT_NEAR(total[1], force.x(), 1e-6 * 1e5);
  EXPECT_NEAR(total[2], force.y(), 1e-6 * 1e5);
}

TEST(FvSolver, RejectsAPatchWithoutCondition) {
  const mesh::Mesh m = distorted_box(2, mesh::CellType::quadrilateral, 4);
  Settings s = farfield_settings(2);
  s.boundaries.pop_back();
  EXPECT_THROW(Solver(m, s), core::InputError);
  s = farfield_settings(2);
  s.boundaries.front().patch = "xmn";
  EXPECT_THROW(Solver(m, s), core::InputError);
}

TEST(FvSolver, RejectsAnInvalidElement) {
  // Moving one interior node of a 4x4 quadrilateral box past its neighbours inverts the cells
  // around it; the solver names the first such cell instead of diverging later.
  mesh::BoxSpec spec;
  spec.type = mesh::CellType::quadrilateral;
  spec.cells = {4, 4, 1};
  mesh::MeshData data = mesh::generate_box(spec);
  std::size_t centre = 0;
  for (std::size_t v = 0; v < data.nodes.size(); ++v) {
    if ((data.nodes[v] - Vector3(0.5, 0.5, 0.0)).norm() < 1e-12) centre = v;
  }
  data.nodes[centre] += Vector3(0.6, 0.0, 0.0);
  try {
    // The mesh names the folded element itself now; the solver's check stays for meshes that move.
    const mesh::Mesh m(data);
    Solver solver(m, farfield_settings(2));
    FAIL() << "an inverted mesh was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inverted (folded) or overlapping element"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Solver(distorted_box(2, mesh::CellType::quadrilateral, 4), farfield_settings(2)));
}

TEST(FvSolver, UniformFlowConvergesAtOnce) {
  const mesh::Mesh m = distorted_box(2, mesh::CellType::triangle, 6);
  Settings s = farfield_settings(2);
  s.max_iterations = 5;
  Solver solver(m, s);
  const SteadyResult r = solver.solve_steady();
  EXPECT_LE(r.iterations, 1);
}
