// The convection of the turbulence variables, verified on the decay of free-stream turbulence carried by
// a uniform stream along a channel of slip walls: with no shear nothing is produced and, with diffusion
// and cross-diffusion negligible at these scales, the steady equations are U dk/dx = -beta* omega k and
// U d omega/dx = -beta2 omega^2 (SST outside the wall region, F1 = 0), or U dk/dx = -epsilon and
// U d epsilon/dx = -C_e2 epsilon^2 / k (k-epsilon): closed forms in x. Upwind convection (order 1) must
// be first order, the limited reconstruction (order 2) second order, with k, omega and epsilon positive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;
using mesh::Index;

namespace {

constexpr double kLength = 1.0;  // channel length (m)

/// Mach 0.2 at 300 K; intensity 1 % and viscosity ratio 27 give omega_inf ~ 1,700 1/s, so that omega falls
/// to about a third and k to a half over the channel. The laminar and turbulent diffusion lengths
/// (nu + nu_t) / U ~ 6e-6 m and the cross-diffusion (relative size 2 sigma_w2 beta* k / U^2 ~ 2e-5) are
/// far below the discretisation errors measured here.
Settings channel_settings(TurbulenceModel model, int order) {
  Settings s;
  s.viscous = true;
  s.order = 2;
  s.freestream.mach = 0.2;
  s.freestream.temperature = 300.0;
  s.freestream.pressure = 1e5;
  s.turbulence.model = model;
  s.turbulence.intensity = 0.01;
  s.turbulence.viscosity_ratio = 27.0;
  s.turbulence.order = order;
  s.cfl = 100.0;
  s.cfl_max = 1e5;
  s.tolerance = 1e-11;
  s.max_iterations = 2000;
  s.threads = 1;
  for (const char* p : {"xmin", "xmax"}) s.boundaries.push_back({p, BoundaryType::farfield});
  for (const char* p : {"ymin", "ymax"}) s.boundaries.push_back({p, BoundaryType::symmetry});
  return s;
}

/// k and the second variable at distance x downstream of the inflow.
std::pair<double, double> exact(TurbulenceModel model, double k0, double s0, double u, double x) {
  if (model == TurbulenceModel::sst) {
    const double g = 1.0 + kSst.beta2 * s0 * x / u;
    return {k0 * std::pow(g, -kSst.beta_star / kSst.beta2), s0 / g};
  }
  // k-epsilon: the temporal decay of homogeneous turbulence with t = x / U.
  const double n = 1.0 / (kKEpsilon.c_e2 - 1.0), g = 1.0 + x / u / (n * k0 / s0);
  return {k0 * std::pow(g, -n), s0 * std::pow(g, -n - 1.0)};
}

struct ChannelError {
  double k = 0.0, second = 0.0;  ///< largest relative error over the cells
  double min_k = 0.0, min_second = 0.0;
  bool converged = false;
};

ChannelError channel_error(TurbulenceModel model, int order, int n, mesh::CellType type) {
  mesh::BoxSpec spec;
  spec.type = type;
  spec.length = Vector3(kLength, 4.0 * kLength / n, 1.0);  // square cells, four rows
  spec.cells = {n, 4, 1};
  const mesh::Mesh m(mesh::generate_box(spec));
  Solver solver(m, channel_settings(model, order));
  solver.set_freestream();
  const SteadyResult result = solver.solve_steady();
  const TurbulenceTransport& turbulence = *solver.discretisation().turbulence();
  const double k0 = turbulence.freestream().k, s0 = turbulence.freestream_second();
  const double u = velocity(solver.freestream()).norm();
  ChannelError e;
  e.converged = result.converged;
  e.min_k = e.min_second = 1e300;
  const PrimitiveValues& w = solver.discretisation().state().primitive();
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto [k, s] = exact(model, k0, s0, u, m.cell_centre(c).x());
    e.k = std::max(e.k, std::abs(w(TurbulenceTransport::kK, c) / k - 1.0));
    e.second = std::max(e.second, std::abs(w(TurbulenceTransport::kOmega, c) / s - 1.0));
    e.min_k = std::min(e.min_k, w(TurbulenceTransport::kK, c));
    e.min_second = std::min(e.min_second, w(TurbulenceTransport::kOmega, c));
  }
  return e;
}

/// The observed orders of k and the second variable between the last two of three meshes.
std::pair<double, double> observed_order(TurbulenceModel model, int order, mesh::CellType type) {
  // At 160 / 320 / 640 cells the errors reach the floor of the neglected diffusion and cross-diffusion
  // (about 1.4e-5): coarser meshes show the discretisation's order.
  const int cells[] = {40, 80, 160};
  ChannelError e[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = channel_error(model, order, cells[i], type);
    EXPECT_TRUE(e[i].converged) << cells[i] << " cells";
    EXPECT_GT(e[i].min_k, 0.0);
    EXPECT_GT(e[i].min_second, 0.0);
  }
  const double order_k = std::log2(e[1].k / e[2].k), order_s = std::log2(e[1].second / e[2].second);
  std::printf("%s, %s, order %d: errors k %.3e %.3e %.3e (observed %.2f), second %.3e %.3e %.3e (observed %.2f)\n",
              to_string(model).c_str(), mesh::to_string(type).c_str(), order, e[0].k, e[1].k, e[2].k, order_k,
              e[0].second, e[1].second, e[2].second, order_s);
  return {order_k, order_s};
}

}  // namespace

TEST(TurbulenceConvection, UpwindIsFirstOrder) {
  for (const TurbulenceModel model : {TurbulenceModel::sst, TurbulenceModel::k_epsilon}) {
    const auto [k, s] = observed_order(model, 1, mesh::CellType::quadrilateral);
    EXPECT_NEAR(k, 1.0, 0.15);
    EXPECT_NEAR(s, 1.0, 0.15);
  }
}

TEST(TurbulenceConvection, ReconstructionIsSecondOrderOnQuadrilaterals) {
  for (const TurbulenceModel model : {TurbulenceModel::sst, TurbulenceModel::k_epsilon}) {
    const auto [k, s] = observed_order(model, 2, mesh::CellType::quadrilateral);
    EXPECT_GT(k, 1.8);
    EXPECT_GT(s, 1.8);
  }
}

// Right triangles: their faces between rows are not orthogonal to the line between the cell centres, so
// this also checks the non-orthogonal part of the diffusion (without it the rows next to the slip walls
// kept an error of 4e-4 that grew under refinement).
TEST(TurbulenceConvection, ReconstructionIsSecondOrderOnTriangles) {
  for (const TurbulenceModel model : {TurbulenceModel::sst, TurbulenceModel::k_epsilon}) {
    const auto [k, s] = observed_order(model, 2, mesh::CellType::triangle);
    EXPECT_GT(k, 1.8);
    EXPECT_GT(s, 1.8);
  }
}
