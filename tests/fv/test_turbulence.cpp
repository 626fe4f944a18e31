// The SST and k-epsilon kernels against hand values (blending functions, eddy viscosity and its limiter,
// sources and the production limiter, the wall value of omega, the wall functions and the log-law
// inversion, the free stream), and the transport equations on a mesh: positivity of k and omega (or
// epsilon) on a hard state, the free stream kept, laminar runs untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "fluid/fv/solver.hpp"
#include "fluid/fv/turbulence.hpp"
#include "mesh/flat_plate.hpp"
#include "small_plate_case.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;
using bfsi::fluid::fv::testing::plate_mesh;
using bfsi::fluid::fv::testing::plate_settings;

TEST(SstKernels, WallOmegaIsMentersSixtyNuOverBetaY2) {
  // 60 * 1.8e-5 / (1.2 * 0.075 * 1e-10) = 1.2e8
  EXPECT_NEAR(sst_wall_omega(1.8e-5, 1.2, 1e-5), 1.2e8, 1e-6 * 1.2e8);
}

TEST(SstKernels, FreestreamFromIntensityAndViscosityRatio) {
  // k = 1.5 (0.01 * 100)^2 = 1.5; omega = 1.2 * 1.5 / (10 * 1.8e-5) = 1e4
  const FreestreamTurbulence t = freestream_turbulence(1.2, 100.0, 1.8e-5, 0.01, 10.0);
  EXPECT_DOUBLE_EQ(t.k, 1.5);
  EXPECT_NEAR(t.omega, 1e4, 1e-8);
}

TEST(SstKernels, BlendingFunctions) {
  // Near the wall both are one.
  SstBlending b = sst_blending(1.0, 1e-3, 1e6, 1.8e-5, 1e-5, 0.0);
  EXPECT_DOUBLE_EQ(b.f1, 1.0);
  EXPECT_DOUBLE_EQ(b.f2, 1.0);
  EXPECT_DOUBLE_EQ(b.cd, 1e-10);
  // rho 1, k 1, omega 100, mu 1e-5, d 0.5: sqrt(k)/(beta* omega d) = 2/9 beats 500 nu/(d^2 omega) = 2e-4;
  // F1 = tanh((2/9)^4), F2 = tanh((4/9)^2).
  b = sst_blending(1.0, 1.0, 100.0, 1e-5, 0.5, 0.0);
  EXPECT_NEAR(b.f1, std::tanh(std::pow(2.0 / 9.0, 4)), 1e-15);
  EXPECT_NEAR(b.f2, std::tanh(std::pow(4.0 / 9.0, 2)), 1e-15);
  // A large grad k . grad omega = 1e6 at d 0.05: CD = 2 * 0.856 / 100 * 1e6 = 17120 and
  // 4 rho sigma_w2 k / (CD d^2) = 0.08 is the smallest argument: F1 = tanh(0.08^4).
  b = sst_blending(1.0, 1.0, 100.0, 1e-5, 0.05, 1e6);
  EXPECT_NEAR(b.cd, 17120.0, 1e-9);
  EXPECT_NEAR(b.f1, std::tanh(std::pow(0.08, 4)), 1e-15);
}

TEST(SstKernels, EddyViscosityAndItsShearStressLimiter) {
  // a1 omega = 31 > S F2 = 10: mu_t = rho k / omega = 0.01
  EXPECT_NEAR(sst_eddy_viscosity(1.0, 1.0, 100.0, 10.0, 1.0), 0.01, 1e-15);
  // S F2 = 500 > 31: mu_t = a1 rho k / (S F2) = 0.31 / 500
  EXPECT_NEAR(sst_eddy_viscosity(1.0, 1.0, 100.0, 1000.0, 0.5), 0.31 / 500.0, 1e-15);
}

TEST(SstKernels, SourcesAndTheProductionLimiter) {
  // mu_t shear = 100 > 10 beta* rho k omega = 90: limited.
  SstSources s = sst_sources(1.0, 1.0, 100.0, 0.01, 1e4, 1.0, 0.0);
  EXPECT_NEAR(s.production_k, 90.0, 1e-12);
  EXPECT_NEAR(s.destruction_k, 9.0, 1e-12);
  EXPECT_NEAR(s.production_omega, 5.0 / 9.0 * 1e4, 1e-9);  // gamma1 rho shear, unlimited
  EXPECT_NEAR(s.destruction_omega, 7.5, 1e-12);            // beta1 omega
  // Unlimited production (mu_t shear = 10 < 90).
  EXPECT_NEAR(sst_sources(1.0, 1.0, 100.0, 0.01, 1e3, 1.0, 0.0).production_k, 10.0, 1e-12);
  // Outer set with a negative cross diffusion: CD = 2 * 0.856 / 100 * (-50) = -0.856, taken implicitly.
  s = sst_sources(1.0, 1.0, 100.0, 0.01, 1e4, 0.0, -50.0);
  EXPECT_NEAR(s.cross_diffusion, -0.856, 1e-12);
  EXPECT_NEAR(s.production_omega, 0.44 * 1e4, 1e-9);
  EXPECT_NEAR(s.destruction_omega, 0.0828 * 100.0 + 0.856 / 100.0, 1e-12);
  // A positive cross diffusion is an explicit production.
  s = sst_sources(1.0, 1.0, 100.0, 0.01, 1e4, 0.5, 50.0);
  EXPECT_NEAR(s.production_omega, blend(0.5, 5.0 / 9.0, 0.44) * 1e4 + 0.428, 1e-9);
  EXPECT_NEAR(s.destruction_omega, blend(0.5, 0.075, 0.0828) * 100.0, 1e-12);
}

TEST(SstKernels, ParsesTheModelNames) {
  EXPECT_EQ(parse_turbulence_model("sst"), TurbulenceModel::sst);
  EXPECT_EQ(parse_turbulence_model("k_epsilon"), TurbulenceModel::k_epsilon);
  EXPECT_EQ(turbulence_models().choices().names(), (std::vector<std::string>{"none", "sst", "k_epsilon"}));
  EXPECT_EQ(to_string(parse_turbulence_model("none")), "none");
  EXPECT_THROW(parse_turbulence_model("k_omega"), core::InputError);
}

TEST(KEpsilonKernels, EddyViscosityAndFreestream) {
  // 0.09 * 1.2 * 4 / 0.5
  EXPECT_NEAR(ke_eddy_viscosity(1.2, 2.0, 0.5), 0.864, 1e-15);
  // epsilon = C_mu k omega gives back mu_t = ratio mu: 0.09 * 1.2 * 1.5^2 / (0.09 * 1.5 * 1e4) = 1.8e-4 = 10 mu.
  const FreestreamTurbulence t = freestream_turbulence(1.2, 100.0, 1.8e-5, 0.01, 10.0);
  EXPECT_NEAR(ke_eddy_viscosity(1.2, t.k, freestream_epsilon(t)), 10.0 * 1.8e-5, 1e-18);
}

TEST(KEpsilonKernels, SourcesAndTheProductionLimiter) {
  // rho 1, k 1, epsilon 10, mu_t = 0.09 * 1 / 10 = 0.009; shear 1e3: mu_t shear = 9 < 10 rho eps = 100.
  KEpsilonSources s = ke_sources(1.0, 1.0, 10.0, 0.009, 1e3);
  EXPECT_NEAR(s.production_k, 9.0, 1e-12);
  EXPECT_NEAR(s.destruction_k, 10.0, 1e-12);                   // eps / k
  EXPECT_NEAR(s.production_epsilon, 1.44 * 10.0 * 9.0, 1e-9);  // C_e1 eps / k P_k
  EXPECT_NEAR(s.destruction_epsilon, 1.92 * 10.0, 1e-12);      // C_e2 eps / k
  // shear 1e5: mu_t shear = 900 is limited to 100, and the epsilon production with it.
  s = ke_sources(1.0, 1.0, 10.0, 0.009, 1e5);
  EXPECT_NEAR(s.production_k, 100.0, 1e-12);
  EXPECT_NEAR(s.production_epsilon, 1.44 * 10.0 * 100.0, 1e-9);
  // Every explicit part is non-negative and every rate finite and non-negative, also at k = 0 and for a
  // (transiently) negative k.
  for (const double k : {0.0, -1e-3, 1e-30, 1e-10, 1.0, 1e6}) {
    for (const double shear : {0.0, 1.0, 1e8}) {
      const double mu_t = ke_eddy_viscosity(1.0, k, 10.0);
      s = ke_sources(1.0, k, 10.0, mu_t, shear);
      for (const double v : {s.production_k, s.destruction_k, s.production_epsilon, s.destruction_epsilon}) {
        EXPECT_TRUE(std::isfinite(v)) << "k " << k << " shear " << shear;
        EXPECT_GE(v, 0.0) << "k " << k << " shear " << shear;
      }
      EXPECT_LE(s.production_k, 10.0 * 10.0 + 1e-12);
    }
  }
}

TEST(WallFunctions, TheSwitchIsWhereTheTwoLawsMeet) {
  const double y = log_law_switch();
  EXPECT_NEAR(y, std::log(9.8 * y) / 0.41, 1e-12);
  EXPECT_NEAR(y, 11.53, 0.01);
  // The often quoted 11.225 belongs to kappa 0.4187, E 9.793.
  EXPECT_NEAR(log_law_switch(WallFunctionConstants{0.4187, 9.793}), 11.225, 0.001);
  // u+ is continuous across the switch, y+ below it and the log law above.
  EXPECT_NEAR(wall_law_u_plus(y * (1.0 - 1e-9)), wall_law_u_plus(y * (1.0 + 1e-9)), 1e-7);
  EXPECT_DOUBLE_EQ(wall_law_u_plus(5.0), 5.0);
  EXPECT_NEAR(wall_law_u_plus(100.0), std::log(980.0) / 0.41, 1e-12);
}

TEST(WallFunctions, LogLawInversionGivesBackTheFrictionVelocity) {
  const double nu = 1.5e-5;
  for (const double u_tau : {0.05, 1.0, 3.0}) {
    for (const double y_plus : {1.0, 5.0, 11.0, 12.0, 30.0, 100.0, 1e4}) {
      const double y = y_plus * nu / u_tau;
      const double u = u_tau * wall_law_u_plus(y_plus);
      EXPECT_NEAR(log_law_friction_velocity(u, y, nu), u_tau, 1e-12 * u_tau) << "y+ " << y_plus;
    }
  }
  EXPECT_EQ(log_law_friction_velocity(0.0, 1e-3, nu), 0.0);
}

TEST(WallFunctions, StandardWallFunctionInEquilibrium) {
  // In equilibrium k = u_tau^2 / sqrt(C_mu), so u_k = u_tau and y* = y+; with U on the log law the wall
  // function returns tau_w = rho u_tau^2, P_k = rho u_tau^3 / (kappa y) = rho epsilon.
  const double rho = 1.2, mu = 1.8e-5, u_tau = 0.8, nu = mu / rho;
  const double k = u_tau * u_tau / std::sqrt(0.09);
  for (const double y_plus : {30.0, 100.0}) {
    const double y = y_plus * nu / u_tau;
    const double u = u_tau * std::log(9.8 * y_plus) / 0.41;
    const WallFunction w = wall_function(rho, mu, k, u, y);
    EXPECT_NEAR(w.y_star, y_plus, 1e-9 * y_plus);
    EXPECT_NEAR(w.tau_w, rho * u_tau * u_tau, 1e-12 * rho * u_tau * u_tau);
    EXPECT_NEAR(w.epsilon, std::pow(u_tau, 3) / (0.41 * y), 1e-9 * w.epsilon);
    EXPECT_NEAR(w.production_k, rho * w.epsilon, 1e-9 * rho * w.epsilon);
    EXPECT_NEAR(w.wall_viscosity * u / y, w.tau_w, 1e-12 * w.tau_w);
  }
  // Below the switch the laminar stress mu U / y, and u_k from k still sets epsilon.
  const double y = 5.0 * nu / u_tau;
  const WallFunction w = wall_function(rho, mu, k, 5.0 * u_tau, y);
  EXPECT_NEAR(w.y_star, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.wall_viscosity, mu);
  EXPECT_NEAR(w.tau_w, mu * 5.0 * u_tau / y, 1e-12);
  EXPECT_NEAR(w.epsilon, std::pow(0.09, 0.75) * std::pow(k, 1.5) / (0.41 * y), 1e-9 * w.epsilon);
  // No k: no stress from the log law, the laminar one; no epsilon.
  const WallFunction none = wall_function(rho, mu, 0.0, 10.0, 1e-4);
  EXPECT_DOUBLE_EQ(none.tau_w, mu * 10.0 / 1e-4);
  EXPECT_EQ(none.epsilon, 0.0);
}

TEST(SstTransport, StartsFromTheFreestreamAndKeepsIt) {
  const mesh::Mesh m = plate_mesh();
  Solver solver(m, plate_settings());
  const Discretisation& d = solver.discretisation();
  ASSERT_NE(d.turbulence(), nullptr);
  EXPECT_EQ(d.state().n_vars(), kNumVars + 2);
  const FreestreamTurbulence inf = d.turbulence()->freestream();
  EXPECT_NEAR(inf.k / std::pow(sound_speed(solver.freestream(), solver.settings().gas), 2), 9e-9, 1e-11);
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_DOUBLE_EQ(d.state().primitive()(TurbulenceTransport::kK, c), inf.k);
    EXPECT_DOUBLE_EQ(d.state().primitive()(TurbulenceTransport::kOmega, c), inf.omega);
  }
  // The wall distance of the plate's cells is their height; the run-up's is the distance to the leading edge.
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vector3& x = m.cell_centre(c);
    const double expected = x.x() >= 0.0 ? x.y() : x.norm();
    EXPECT_NEAR(d.turbulence()->wall_distance().distance(c), expected, 1e-12);
  }
}

TEST(SstTransport, KAndOmegaStayPositiveOnAHardState) {
  const mesh::Mesh m = plate_mesh();
  Settings s = plate_settings();
  s.cfl = 1e4;  // huge pseudo time steps: the update is nearly the steady M-matrix solve
  Solver solver(m, s);
  Discretisation& d = solver.discretisation();
  // A hard state: random velocities up to 3x the free stream (strong shear everywhere), k from 1e-14 to
  // 1e3 times and omega from 1e-6 to 1e6 times the free stream's, cell by cell.
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decades(0.0, 1.0);
  const Primitive inf = solver.freestream();
  const double speed = velocity(inf).norm();
  const FreestreamTurbulence t = d.turbulence()->freestream();
  ConservativeValues& u = d.state().conservative();
  for (Index c = 0; c < m.n_cells(); ++c) {
    Primitive w = inf;
    w[1] = speed * 3.0 * unit(rng);
    w[2] = speed * 3.0 * unit(rng);
    d.state().set_conservative(c, to_conservative(w, s.gas));
    u(TurbulenceTransport::kK, c) = w[0] * t.k * std::pow(10.0, -14.0 + 17.0 * decades(rng));
    u(TurbulenceTransport::kOmega, c) = w[0] * t.omega * std::pow(10.0, -6.0 + 12.0 * decades(rng));
  }
  d.state_changed();
  const double round_off = 1e-300;
  for (int it = 0; it < 20; ++it) {
    d.evaluate(0.0, 1);
    std::vector<State> rhs(static_cast<std::size_t>(m.n_cells()));
    for (Index c = 0; c < m.n_cells(); ++c) rhs[static_cast<std::size_t>(c)] = -d.residual().cell(c);
    d.implicit_update(0.0, 1, rhs, s.cfl, 0.0, 0.0);
    for (Index c = 0; c < m.n_cells(); ++c) {
      const double k = u(TurbulenceTransport::kK, c), omega = u(TurbulenceTransport::kOmega, c);
      ASSERT_TRUE(std::isfinite(k) && std::isfinite(omega)) << "iteration " << it << " cell " << c;
      ASSERT_GE(k, 0.0) << "iteration " << it << " cell " << c;
      ASSERT_GT(omega, round_off) << "iteration " << it << " cell " << c;
      ASSERT_GE(d.turbulence()->eddy_viscosity()[static_cast<std::size_t>(c)], 0.0);
    }
  }
}

TEST(KEpsilonTransport, KAndEpsilonStayPositiveAndTheWallCellsTakeTheWallFunction) {
  const mesh::Mesh m = plate_mesh();
  Settings s = plate_settings();
  s.turbulence.model = TurbulenceModel::k_epsilon;
  s.cfl = 1e4;
  Solver solver(m, s);
  Discretisation& d = solver.discretisation();
  const TurbulenceTransport& turbulence = *d.turbulence();
  EXPECT_NEAR(turbulence.freestream_second(), 0.09 * turbulence.freestream().k * turbulence.freestream().omega,
              1e-12 * turbulence.freestream_second());
  for (Index c = 0; c < m.n_cells(); ++c)
    EXPECT_DOUBLE_EQ(d.state().primitive()(TurbulenceTransport::kEpsilon, c), turbulence.freestream_second());
  // The hard state of the SST test: random velocities, k and epsilon over many decades.
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decades(0.0, 1.0);
  const Primitive inf = solver.freestream();
  const double speed = velocity(inf).norm();
  const double k_inf = turbulence.freestream().k, eps_inf = turbulence.freestream_second();
  ConservativeValues& u = d.state().conservative();
  for (Index c = 0; c < m.n_cells(); ++c) {
    Primitive w = inf;
    w[1] = speed * 3.0 * unit(rng);
    w[2] = speed * 3.0 * unit(rng);
    d.state().set_conservative(c, to_conservative(w, s.gas));
    u(TurbulenceTransport::kK, c) = w[0] * k_inf * std::pow(10.0, -14.0 + 17.0 * decades(rng));
    u(TurbulenceTransport::kEpsilon, c) = w[0] * eps_inf * std::pow(10.0, -6.0 + 12.0 * decades(rng));
  }
  d.state_changed();
  const mesh::Patch& plate = m.patch("plate");
  for (int it = 0; it < 20; ++it) {
    d.evaluate(0.0, 1);
    std::vector<State> rhs(static_cast<std::size_t>(m.n_cells()));
    for (Index c = 0; c < m.n_cells(); ++c) rhs[static_cast<std::size_t>(c)] = -d.residual().cell(c);
    d.implicit_update(0.0, 1, rhs, s.cfl, 0.0, 0.0);
    for (Index c = 0; c < m.n_cells(); ++c) {
      const double k = u(TurbulenceTransport::kK, c), eps = u(TurbulenceTransport::kEpsilon, c);
      ASSERT_TRUE(std::isfinite(k) && std::isfinite(eps)) << "iteration " << it << " cell " << c;
      ASSERT_GE(k, 0.0) << "iteration " << it << " cell " << c;
      ASSERT_GT(eps, 0.0) << "iteration " << it << " cell " << c;
      ASSERT_GE(turbulence.eddy_viscosity()[static_cast<std::size_t>(c)], 0.0);
    }
  }
  // The wall cells hold epsilon = C_mu^(3/4) k^(3/2) / (kappa y), and every plate face a wall viscosity.
  for (Index f = plate.first_face; f < plate.first_face + plate.n_faces; ++f) {
    const Index c = m.owner(f);
    const PrimitiveValues& w = d.state().primitive();
    const double k = w(TurbulenceTransport::kK, c), eps = w(TurbulenceTransport::kEpsilon, c);
    const double y = m.cell_centre(c).y();
    if (k <= 0.0) continue;
    EXPECT_NEAR(eps, std::pow(0.09, 0.75) * std::pow(k, 1.5) / (0.41 * y), 1e-9 * eps);
    EXPECT_GT(turbulence.wall_viscosity()[static_cast<std::size_t>(f - m.n_interior_faces())], 0.0);
  }
}

TEST(KEpsilonTransport, WallFacesPassTheWallFunctionStressToTheMomentumEquation) {
  // A wall-function mesh (first cell 100 wall units high) and a uniform flow with k = 5 m^2/s^2: every
  // plate face's viscous traction is the wall function's tau_w of its cell, in the flow direction.
  mesh::FlatPlateSpec spec;
  spec.cells_runup = 4;
  spec.cells_plate = 12;
  spec.cells_normal = 16;
  spec.y_plus = 100.0;
  const mesh::Mesh m(mesh::generate_flat_plate(spec));
  Settings s = plate_settings();
  s.turbulence.model = TurbulenceModel::k_epsilon;
  Solver solver(m, s);
  Discretisation& d = solver.discretisation();
  ConservativeValues& u = d.state().conservative();
  const double k = 5.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    u(TurbulenceTransport::kK, c) = u(0, c) * k;
    u(TurbulenceTransport::kEpsilon, c) = u(0, c) * 100.0;
  }
  d.state_changed();
  d.evaluate(0.0, 1);
  const mesh::Patch& plate = m.patch("plate");
  int log_layer = 0;
  for (Index f = plate.first_face; f < plate.first_face + plate.n_faces; ++f) {
    const Index c = m.owner(f);
    const Primitive w = solver.primitive(c);
    const double mu = viscosity(temperature(w, s.gas), s.gas);
    const WallFunction wf = wall_function(w[0], mu, k, w[1], m.cell_centre(c).y());
    if (wf.y_star > log_law_switch()) ++log_layer;
    const Vector3 traction =
        d.residual().viscous_force[static_cast<std::size_t>(f - m.n_interior_faces())] / m.face_area_magnitude(f);
    EXPECT_NEAR(traction.x(), wf.tau_w, 1e-9 * wf.tau_w) << "face " << f;
    EXPECT_NEAR(d.turbulence()->wall_y_star(f), wf.y_star, 1e-9 * wf.y_star);
  }
  EXPECT_EQ(log_layer, plate.n_faces);
}

TEST(SstTransport, LaminarRunsHaveNoTurbulenceVariables) {
  const mesh::Mesh m = plate_mesh();
  Settings s = plate_settings();
  s.turbulence.model = TurbulenceModel::none;
  const Solver solver(m, s);
  EXPECT_EQ(solver.discretisation().turbulence(), nullptr);
  EXPECT_EQ(solver.discretisation().state().n_vars(), kNumVars);
}
