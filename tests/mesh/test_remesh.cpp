// Unit tests of re-meshing: the boundary is kept bitwise with its patches, the region's area is the
// same, the sizes follow the old mesh's, the transfer between the two conserves to round-off and makes
// no new extrema, and the piecewise-linear point map reproduces affine maps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/plate_meshes.hpp"
#include "mesh/rbf_deformation.hpp"
#include "mesh/remap.hpp"
#include "mesh/remesh.hpp"

using namespace bfsi;
using namespace bfsi::mesh;

namespace {

/// The coarse flap mesh with its flap bent (tip up by 6 mm, a parabola), the mesh deformed by RBF.
Mesh bent_flap_mesh() {
  SquareFlapSpec spec;
  spec.mesh.size = 0.008;
  spec.mesh.plate_size = 0.0006;
  spec.mesh.body_size = 0.001;
  Mesh m(generate_square_flap(spec));
  const RbfMeshMotion motion(m, {"flap"}, RbfOptions{.support_radius = 0.12, .greedy_tolerance = 1e-3});
  std::vector<Vector3> d;
  for (const Index v : motion.moving_nodes()) {
    const double s = std::max(0.0, m.nodes()[std::size_t(v)].x() - 0.055) / 0.04;
    d.emplace_back(0.0, 0.006 * s * s, 0.0);
  }
  m.set_nodes(motion.deform(d));
  return m;
}

/// The smooth field the transfer tests sample, as a function of position.
double smooth(const Vector3& x) {
  return 1.2 + 0.3 * std::sin(60 * x.x()) * std::cos(40 * x.y());
}

std::vector<double> smooth_field(const Mesh& m) {
  std::vector<double> u(std::size_t(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vector3& x = m.cell_centre(c);
    u[std::size_t(c)] = smooth(x);
  }
  return u;
}

}  // namespace

TEST(Remesh, KeepsTheBoundaryAndItsPatchesAndTheArea) {
  const Mesh old = bent_flap_mesh();
  const Mesh fresh(remesh(old));
  // Every boundary node of the old mesh is a node of the new one, at the same coordinates bitwise.
  const std::vector<Index> at = match_nodes(old, fresh);
  for (Index f = old.n_interior_faces(); f < old.n_faces(); ++f) {
    for (const Index v : old.face_nodes(f)) ASSERT_GE(at[std::size_t(v)], 0) << "boundary node " << v;
  }
  ASSERT_EQ(fresh.patches().size(), old.patches().size());
  for (std::size_t p = 0; p < old.patches().size(); ++p) {
    EXPECT_EQ(fresh.patches()[p].name, old.patches()[p].name);
    EXPECT_EQ(fresh.patches()[p].n_faces, old.patches()[p].n_faces);
  }
  EXPECT_NEAR(fresh.total_volume(), old.total_volume(), 1e-14 * old.total_volume());
  // Sizes follow the old mesh: about as many cells, and the same smallest and largest edges.
  EXPECT_NEAR(double(fresh.n_cells()) / old.n_cells(), 1.0, 0.03);
  const auto range = [](const std::vector<double>& h) {
    return std::pair{*std::min_element(h.begin(), h.end()), *std::max_element(h.begin(), h.end())};
  };
  const auto [h0, h1] = range(node_sizes(old));
  const auto [g0, g1] = range(node_sizes(fresh));
  EXPECT_NEAR(g0 / h0, 1.0, 0.3);
  EXPECT_NEAR(g1 / h1, 1.0, 0.3);
  // Coarser on request.
  const Mesh coarse(remesh(old, {.size_factor = 2.0}));
  EXPECT_NEAR(4.0 * coarse.n_cells() / fresh.n_cells(), 1.0, 0.15);
}

TEST(Remesh, TransferOntoTheNewMeshConservesAndMakesNoNewExtrema) {
  const Mesh old = bent_flap_mesh();
  const Mesh fresh(remesh(old));
  const CellOverlap overlap = intersect_meshes(old, fresh);
  const std::vector<double> u = smooth_field(old);
  double total_old = 0.0;
  for (Index c = 0; c < old.n_cells(); ++c) total_old += old.cell_volume(c) * u[std::size_t(c)];
  const double lo = *std::min_element(u.begin(), u.end()), hi = *std::max_element(u.begin(), u.end());
  double error[3] = {0, 0, 0};
  for (int order = 1; order <= 2; ++order) {
    const std::vector<Vector3> g = order == 2 ? limited_gradients(old, u, 1) : std::vector<Vector3>{};
    const std::vector<double> v = remap_conservative(old, fresh, overlap, u, 1, g);
    double total = 0.0, err = 0.0, area = 0.0;
    for (Index c = 0; c < fresh.n_cells(); ++c) {
      const double vc = v[std::size_t(c)];
      total += fresh.cell_volume(c) * vc;
      EXPECT_GE(vc, lo - 1e-12);
      EXPECT_LE(vc, hi + 1e-12);
      const Vector3& x = fresh.cell_centre(c);
      err += fresh.cell_volume(c) * std::abs(vc - smooth(x));
      area += fresh.cell_volume(c);
    }
    EXPECT_NEAR(total, total_old, 1e-13 * total_old) << "order " << order;
    error[order] = err / area;
  }
  // The linear reconstruction is closer to the field than the cell averages.
  EXPECT_LT(error[2], 0.7 * error[1]);
}

TEST(Remesh, PointMapReproducesAnAffineMotion) {
  const Mesh old = bent_flap_mesh();
  const Mesh fresh(remesh(old));
  Matrix3 a = Matrix3::Identity();
  a(0, 0) = 1.01;
  a(0, 1) = 0.02;
  a(1, 0) = -0.015;
  a(1, 1) = 0.99;
  const Vector3 b(0.001, -0.002, 0.0);
  std::vector<Vector3> image;
  for (const Vector3& x : old.nodes()) image.push_back(a * x + b);
  const std::vector<Vector3> mapped = map_points(old, image, fresh.nodes());
  double worst = 0.0;
  for (std::size_t v = 0; v < mapped.size(); ++v)
    worst = std::max(worst, (mapped[v] - (a * fresh.nodes()[v] + b)).norm());
  EXPECT_LT(worst, 1e-15);
  EXPECT_THROW(map_points(old, image, std::vector<Vector3>{Vector3(-1.0, 0.0, 0.0)}), core::RuntimeError);
}

TEST(Remesh, RefusesA3DMesh) {
  BoxSpec box;
  box.dim = 3;
  box.type = CellType::hexahedron;
  box.cells = {2, 2, 2};
  const Mesh m(generate_box(box));
  EXPECT_THROW(remesh(m), core::InputError);
}
