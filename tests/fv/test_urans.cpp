// Turbulence in dual time (URANS): the decay of homogeneous turbulence in a closed box at rest against its
// closed-form solution, second order in time with BDF2 for SST and k-epsilon, and on a randomly deforming
// mesh cell by cell as on the fixed one; a URANS run of the flat plate reaches the steady solver's state; the
// k-epsilon wall function sees the velocity relative to a moving wall.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid/fv/solver.hpp"
#include "mesh/flat_plate.hpp"
#include "moving_mesh_case.hpp"
#include "small_plate_case.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;
using namespace bfsi::fluid::fv::testing;
using mesh::Index;

namespace {

/// A closed box of slip walls (symmetry) holding a fluid at rest with the free-stream turbulence of a
/// Mach 0.2 stream (intensity 5 %, viscosity ratio 10): nothing is produced, k and omega (or epsilon)
/// decay as in homogeneous turbulence.
Settings box_settings(TurbulenceModel model) {
  Settings s;
  s.viscous = true;
  s.freestream.mach = 0.2;
  s.freestream.temperature = 300.0;
  s.freestream.pressure = 1e5;
  s.turbulence.model = model;
  s.turbulence.intensity = 0.05;
  s.turbulence.viscosity_ratio = 10.0;
  s.scheme = TimeScheme::bdf2;
  s.inner_iterations = 200;
  s.inner_tolerance = 1e-11;
  s.cfl = 1e3;
  s.cfl_max = 1e6;
  s.threads = 1;
  for (const char* p : {"xmin", "xmax", "ymin", "ymax"}) s.boundaries.push_back({p, BoundaryType::symmetry});
  return s;
}

Primitive at_rest(const Primitive& freestream) {
  Primitive w = freestream;
  w[1] = w[2] = w[3] = 0.0;
  return w;
}

/// Exact decay from (k0, s0) after time t: SST with F1 = 0 (no wall) has dk/dt = -beta* omega k and
/// d omega/dt = -beta2 omega^2; k-epsilon has dk/dt = -epsilon and d epsilon/dt = -C_e2 epsilon^2 / k.
std::pair<double, double> exact_decay(TurbulenceModel model, double k0, double s0, double t) {
  if (model == TurbulenceModel::sst) {
    const double x = 1.0 + kSst.beta2 * s0 * t;
    return {k0 * std::pow(x, -kSst.beta_star / kSst.beta2), s0 / x};
  }
  const double n = 1.0 / (kKEpsilon.c_e2 - 1.0), tau = n * k0 / s0;
  const double x = 1.0 + t / tau;
  return {k0 * std::pow(x, -n), s0 * std::pow(x, -n - 1.0)};
}

/// The decay time scale: omega (or epsilon / k) falls to half of its start in about this time.
double decay_time(TurbulenceModel model, double k0, double s0) {
  return model == TurbulenceModel::sst ? 1.0 / (kSst.beta2 * s0) : k0 / s0;
}

struct DecayError {
  double k = 0.0, second = 0.0;  ///< largest relative error over the cells at the end
};

/// `steps` BDF2 steps over twice the decay time.
DecayError decay_error(TurbulenceModel model, int steps) {
  const mesh::Mesh m = box({2, mesh::CellType::quadrilateral}, 6);
  Solver solver(m, box_settings(model));
  solver.set_uniform(at_rest(solver.freestream()));
  const TurbulenceTransport& turbulence = *solver.discretisation().turbulence();
  const double k0 = turbulence.freestream().k, s0 = turbulence.freestream_second();
  const double end = 2.0 * decay_time(model, k0, s0), dt = end / steps;
  for (int step = 1; step <= steps; ++step) solver.step_dual_time(dt);
  const auto [k_exact, s_exact] = exact_decay(model, k0, s0, end);
  DecayError e;
  const PrimitiveValues& w = solver.discretisation().state().primitive();
  for (Index c = 0; c < m.n_cells(); ++c) {
    e.k = std::max(e.k, std::abs(w(TurbulenceTransport::kK, c) / k_exact - 1.0));
    e.second = std::max(e.second, std::abs(w(TurbulenceTransport::kOmega, c) / s_exact - 1.0));
  }
  return e;
}

void expect_second_order(TurbulenceModel model) {
  // Steps of 0.025 to 0.00625 decay times: at 10 to 40 steps the observed orders are still 1.77-1.83
  // (pre-asymptotic); they tend to 2 (1.92-1.98 here).
  const int steps[] = {80, 160, 320};
  DecayError e[3];
  for (int i = 0; i < 3; ++i) e[i] = decay_error(model, steps[i]);
  const double order_k = std::log2(e[1].k / e[2].k), order_s = std::log2(e[1].second / e[2].second);
  std::printf("%s: errors k %.3e %.3e %.3e (order %.3f), second variable %.3e %.3e %.3e (order %.3f)\n",
              to_string(model).c_str(), e[0].k, e[1].k, e[2].k, order_k, e[0].second, e[1].second, e[2].second,
              order_s);
  EXPECT_GT(order_k, 1.9);
  EXPECT_GT(order_s, 1.9);
  EXPECT_LT(e[2].k, 1e-4);
}

}  // namespace

TEST(UransDecay, SstIsSecondOrderInTime) {
  expect_second_order(TurbulenceModel::sst);
}

TEST(UransDecay, KEpsilonIsSecondOrderInTime) {
  expect_second_order(TurbulenceModel::k_epsilon);
}

TEST(UransDecay, ARandomlyDeformingMeshDecaysAsTheFixedOne) {
  // The physical time term and the fluxes are in the convective form: a uniform k and omega see no flux
  // from the grid's motion, so each cell decays as on the fixed mesh whatever its volume does, even
  // when every interior node jumps at random each step (the BDF1 and variable-step BDF2 steps too).
  const mesh::Mesh m = box({2, mesh::CellType::triangle}, 8);
  const double steps[] = {2e-5, 2.6e-5, 1.6e-5, 2.4e-5, 2.4e-5, 1.4e-5};
  std::vector<double> k[2], omega[2];
  for (int moving = 0; moving < 2; ++moving) {
    Solver solver(m, box_settings(TurbulenceModel::sst));
    solver.set_uniform(at_rest(solver.freestream()));
    const std::vector<Vector3> reference = m.nodes();
    for (int step = 0; step < 6; ++step) {
      std::vector<Vector3> next;
      if (moving == 1) {
        next = random_positions(m, reference, 0.02, 40u + static_cast<unsigned>(step));
        for (std::size_t i = 0; i < next.size(); ++i) {
          const Vector3& x = reference[i];
          if (std::min({x.x(), x.y(), 1.0 - x.x(), 1.0 - x.y()}) < 1e-12) next[i] = x;
        }
      }
      solver.step_dual_time(steps[step], next);
    }
    const PrimitiveValues& w = solver.discretisation().state().primitive();
    for (Index c = 0; c < m.n_cells(); ++c) {
      k[moving].push_back(w(TurbulenceTransport::kK, c));
      omega[moving].push_back(w(TurbulenceTransport::kOmega, c));
    }
    if (moving == 0) {
      EXPECT_LT(k[0][0], 0.9 * solver.discretisation().turbulence()->freestream().k) << "k must have decayed";
    }
  }
  double worst = 0.0;
  for (std::size_t c = 0; c < k[0].size(); ++c) {
    worst = std::max({worst, std::abs(k[1][c] / k[0][c] - 1.0), std::abs(omega[1][c] / omega[0][c] - 1.0)});
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Urans, TheFlatPlateInDualTimeReachesTheSteadyState) {
  // At a steady state phi^(n+1) = phi^n = phi^(n-1) and the physical time terms vanish: dual time steps
  // from the free stream must end in the steady solver's state (its drag and k field).
  const mesh::Mesh m = plate_mesh();
  Settings steady_settings = plate_settings();
  steady_settings.tolerance = 1e-10;
  steady_settings.max_iterations = 4000;
  Solver steady(m, steady_settings);
  ASSERT_TRUE(steady.solve_steady().converged);
  const double drag_steady = steady.coefficients(steady.loads()).drag;

  Settings s = plate_settings();
  s.scheme = TimeScheme::bdf2;
  s.inner_iterations = 60;
  s.inner_tolerance = 1e-6;
  Solver urans(m, s);
  const double flow_time = 1.0 / velocity(urans.freestream()).norm();  // the plate is 2 m: L / U = 2 flow_time
  for (int step = 0; step < 40; ++step) urans.step_dual_time(10.0 * flow_time);
  urans.compute_residual(urans.time());
  const double drag_urans = urans.coefficients(urans.loads()).drag;
  std::printf("flat plate: steady C_D %.8f, URANS after 40 steps %.8f\n", drag_steady, drag_urans);
  EXPECT_NEAR(drag_urans / drag_steady, 1.0, 1e-4);
  const PrimitiveValues& a = steady.discretisation().state().primitive();
  const PrimitiveValues& b = urans.discretisation().state().primitive();
  double k_max = 0.0, k_error = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    k_max = std::max(k_max, a(TurbulenceTransport::kK, c));
    k_error = std::max(k_error, std::abs(a(TurbulenceTransport::kK, c) - b(TurbulenceTransport::kK, c)));
  }
  EXPECT_LT(k_error / k_max, 1e-3);
}

TEST(Urans, TheWallFunctionTakesTheVelocityRelativeToAMovingWall) {
  // A uniform stream over a plate moving with it has no shear: its k equation in the wall cells must be
  // that of a fluid at rest over a plate at rest (no wall-function production), not that of a stream
  // slipping over a fixed wall.
  const mesh::Mesh m = plate_mesh();
  Settings s = plate_settings();
  s.turbulence.model = TurbulenceModel::k_epsilon;
  std::vector<double> rows[2];
  for (int moving = 0; moving < 2; ++moving) {
    Solver solver(m, s);
    const Primitive w = moving == 1 ? solver.freestream() : at_rest(solver.freestream());
    solver.set_uniform(w);
    solver.discretisation().boundaries().set_wall_velocity("plate", velocity(w));
    solver.compute_residual(0.0);
    const mesh::Patch& plate = m.patch("plate");
    for (Index f = plate.first_face; f < plate.first_face + plate.n_faces; ++f) {
      const Index c = m.owner(f);
      rows[moving].push_back(solver.discretisation().residual().values(TurbulenceTransport::kK, c) / m.cell_volume(c));
    }
  }
  ASSERT_GE(rows[0].size(), 8u);
  for (std::size_t i = 0; i < rows[0].size(); ++i) {
    EXPECT_NEAR(rows[1][i], rows[0][i], 1e-9 * std::abs(rows[0][i])) << "wall cell " << i;
  }
}
