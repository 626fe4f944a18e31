// Verification of the strip models against closed forms: FE frequency convergence, static tip
// deflections, impulse, harmonic and base-excited responses, and the large-deflection elastica.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>

#include "strip_test_util.hpp"
#include "structure/cantilever_modes.hpp"
#include "structure/modal_strip.hpp"
#include "structure/nonlinear_strip.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::structure {
namespace {

StripLoads zero_loads(const StripModel& strip) {
  const std::size_t n = strip.stations().size();
  return StripLoads{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
}

TEST(StripVerification, FeFrequenciesConvergeAtFourthOrder) {
  // Hermite cubics: eigenvalue error O(h^{2(p+1-m)}) = O(h^4) for p = 3, m = 2.
  for (int mode = 1; mode <= 3; ++mode) {
    const double exact = analytic_modes(testing::flap_config(StripModelKind::modal, mode, 8)).omega[mode - 1];
    double previous = 0.0;
    for (int n : {8, 16, 32}) {
      const double error =
          fe_modes(testing::flap_config(StripModelKind::fe_modal, mode, n)).omega[mode - 1] / exact - 1.0;
      if (previous > 0.0) {
        const double order = std::log2(previous / error);
        std::printf("mode %d, %2d elements: error %.3e, observed order %.2f\n", mode, n, error, order);
        EXPECT_NEAR(order, 4.0, 0.3) << "mode " << mode << ", " << n << " elements";
      }
      previous = error;
    }
  }
}

TEST(StripVerification, StaticTipDeflectionTable) {
  const StripConfig base = testing::flap_config(StripModelKind::modal, 1);
  const double L = base.length, EI = base.bending_stiffness, P = 1e-4, q = 1e-3;
  std::printf("modes  tip load error  uniform load error\n");
  for (int modes : {1, 2, 3, 4, 6, 8, 10, 20}) {
    auto strip = make_strip_model(testing::flap_config(StripModelKind::modal, modes));
    StripLoads tip = zero_loads(*strip);
    tip.tip_force = Vector2(0.0, P);
    strip->solve_static(tip, BaseMotion{});
    const double tip_error = strip->positions().back().y() / (P * L * L * L / (3.0 * EI)) - 1.0;
    StripLoads uniform = zero_loads(*strip);
    uniform.normal.assign(uniform.normal.size(), q);
    strip->solve_static(uniform, BaseMotion{});
    const double uniform_error = strip->positions().back().y() / (q * L * L * L * L / (8.0 * EI)) - 1.0;
    std::printf("%5d  %+.3e      %+.3e\n", modes, tip_error, uniform_error);
    if (modes >= 3) {
      EXPECT_LT(std::abs(tip_error), 5e-3) << modes;
    }
    if (modes >= 2) {
      EXPECT_LT(std::abs(uniform_error), 5e-3) << modes;
    }
  }
}

TEST(StripVerification, ImpulseResponseIsExact) {
  // A triangular tip-force pulse of half-width dt (impulse I = P dt) gives, for t >= 2 dt, exactly
  //   eta_i = W_i(L) I sinc^2(w_i dt / 2) sin(w_i (t - dt)) / w_i,
  // and the integrator is exact for loads linear over a step.
  const StripConfig config = testing::flap_config(StripModelKind::modal, 6);
  auto strip = make_strip_model(config);
  auto& modal = dynamic_cast<ModalStrip&>(*strip);
  const double dt = 2e-3, P = 1e-3;
  StripLoads pulse = zero_loads(*strip);
  pulse.tip_force = Vector2(0.0, P);
  strip->solve(dt, pulse, BaseMotion{});
  strip->accept();
  double worst = 0.0, largest = 0.0;
  for (int n = 2; n <= 400; ++n) {
    strip->solve(dt, zero_loads(*strip), BaseMotion{});
    strip->accept();
    const double t = n * dt;
    double expected = 0.0;
    for (int i = 0; i < 6; ++i) {
      const double w = modal.modes().omega[i], x = 0.5 * w * dt;
      const double sinc = std::sin(x) / x;
      expected += std::pow(modal.modes().tip_shape[i], 2) * P * dt * sinc * sinc * std::sin(w * (t - dt)) / w;
    }
    worst = std::max(worst, std::abs(modal.tip_deflection() - expected));
    largest = std::max(largest, std::abs(expected));
  }
  EXPECT_LT(worst, 1e-10 * largest);
}

// Steady state W(x) sin(W t) of EI W'''' - rhoA W^2 W = g (a uniform load amplitude g) for a
// uniform cantilever, by the closed form W = -g/(rhoA W^2) + C1 cosh bx + C2 sinh bx + C3 cos bx + C4 sin bx.
struct SteadyBeam {
  double particular, c1, c2, c3, c4, beta;
  double operator()(double x) const {
    const double b = beta * x;
    return particular + c1 * std::cosh(b) + c2 * std::sinh(b) + c3 * std::cos(b) + c4 * std::sin(b);
  }
  // Integral of W over [0, L].
  double integral(double L) const {
    const double b = beta * L;
    return particular * L +
           (c1 * std::sinh(b) + c2 * (std::cosh(b) - 1.0) + c3 * std::sin(b) + c4 * (1.0 - std::cos(b))) / beta;
  }
};

SteadyBeam steady_beam(const StripConfig& config, double frequency, double load) {
  const double EI = config.bending_stiffness, rhoA = config.mass_per_length, L = config.length;
  SteadyBeam out{};
  out.beta = std::pow(rhoA * frequency * frequency / EI, 0.25);
  out.particular = -load / (rhoA * frequency * frequency);
  const double bL = out.beta * L;
  Eigen::Matrix4d A;
  A << 1, 0, 1, 0,                                                 // W(0) = 0
      0, 1, 0, 1,                                                  // W'(0) = 0
      std::cosh(bL), std::sinh(bL), -std::cos(bL), -std::sin(bL),  // W''(L) = 0
      std::sinh(bL), std::cosh(bL), std::sin(bL), -std::cos(bL);   // W'''(L) = 0
  const Eigen::Vector4d c = A.partialPivLu().solve(Eigen::Vector4d(-out.particular, 0, 0, 0));
  out.c1 = c[0];
  out.c2 = c[1];
  out.c3 = c[2];
  out.c4 = c[3];
  return out;
}

TEST(StripVerification, HarmonicResponse) {
  // Uniform load q sin(W t) from rest, undamped: eta_i = Q_i (sin W t - (W/w_i) sin w_i t)/(w_i^2 - W^2).
  // The integrator sees the sine as piecewise linear: second-order error in dt. The modal particular
  // parts sum to the continuous steady state of the beam (closed form) as modes are added.
  const StripConfig config = testing::flap_config(StripModelKind::modal, 8);
  const double q = 1e-3;
  auto probe = make_strip_model(config);
  const ModeSet& modes = dynamic_cast<ModalStrip&>(*probe).modes();
  const double W = 0.6 * modes.omega[1];  // between modes 1 and 2
  Vector Q = modes.load * Vector::Constant(modes.n_stations(), q);
  const auto exact_tip = [&](double t) {
    double sum = 0.0;
    for (int i = 0; i < modes.n_modes(); ++i) {
      const double w = modes.omega[i];
      sum += modes.tip_shape[i] * Q[i] * (std::sin(W * t) - W / w * std::sin(w * t)) / (w * w - W * W);
    }
    return sum;
  };
  const double T_end = 4.0 * 2.0 * M_PI / W;
  double previous = 0.0;
  for (int n : {400, 800, 1600}) {
    auto strip = make_strip_model(config);
    auto& modal = dynamic_cast<ModalStrip&>(*strip);
    const double dt = T_end / n;
    double worst = 0.0, largest = 0.0;
    for (int k = 1; k <= n; ++k) {
      StripLoads loads = zero_loads(*strip);
      loads.normal.assign(loads.normal.size(), q * std::sin(W * k * dt));
      strip->solve(dt, loads, BaseMotion{});
      strip->accept();
      worst = std::max(worst, std::abs(modal.tip_deflection() - exact_tip(k * dt)));
      largest = std::max(largest, std::abs(exact_tip(k * dt)));
    }
    const double error = worst / largest;
    if (previous > 0.0) {
      std::printf("harmonic, %d steps: relative error %.3e, order %.2f\n", n, error, std::log2(previous / error));
      EXPECT_NEAR(std::log2(previous / error), 2.0, 0.2);
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-3);
  double modal_steady = 0.0;
  for (int i = 0; i < modes.n_modes(); ++i) {
    modal_steady += modes.tip_shape[i] * Q[i] / (modes.omega[i] * modes.omega[i] - W * W);
  }
  const double continuous = steady_beam(config, W, q)(config.length);  // EI W'''' - rhoA W^2 W = q
  std::printf("harmonic steady tip amplitude: modal %.6e, continuous %.6e\n", modal_steady, continuous);
  EXPECT_NEAR(modal_steady / continuous, 1.0, 1e-3);
}

TEST(StripVerification, BaseExcitedCantilever) {
  // Root acceleration a0_y = A sin(W t): the relative deflection of the continuous beam is
  // W(x) sin(W t) with EI W'''' - rhoA W^2 W = -rhoA A. Start the modal strip on that steady state
  // (eta(0) = 0, eta'(0) = projection of W W(x)) and follow it for three periods; the root shear is
  // -rhoA integral of (a0 + w'') = -(rhoA L A - rhoA W^2 integral of W) sin(W t).
  const StripConfig config = testing::flap_config(StripModelKind::modal, 10);
  auto strip = make_strip_model(config);
  auto& modal = dynamic_cast<ModalStrip&>(*strip);
  const ModeSet& modes = modal.modes();
  const double amplitude = 0.5, W = 1.7 * modes.omega[0];
  const SteadyBeam beam = steady_beam(config, W, -config.mass_per_length * amplitude);
  // Projection of the initial velocity field W * W(x): integral of rhoA W_i W W(x) dx by Gauss.
  Vector velocity = Vector::Zero(modes.n_modes());
  const int pieces = 200;
  for (int p = 0; p < pieces; ++p) {
    for (double g : {-std::sqrt(3.0 / 5.0), 0.0, std::sqrt(3.0 / 5.0)}) {
      const double weight = g == 0.0 ? 8.0 / 9.0 : 5.0 / 9.0;
      const double x = config.length * (p + 0.5 * (1.0 + g)) / pieces;
      velocity += 0.5 * config.length / pieces * weight * config.mass_per_length * W * beam(x) * modes.evaluate(x);
    }
  }
  modal.set_modal_state(Vector::Zero(modes.n_modes()), velocity);
  const double period = 2.0 * M_PI / W, dt = period / 200.0;
  const double shear_amplitude = -(config.mass_per_length * config.length * amplitude -
                                   config.mass_per_length * W * W * beam.integral(config.length));
  double worst_tip = 0.0, worst_shear = 0.0;
  for (int k = 1; k <= 600; ++k) {
    const double t = k * dt;
    BaseMotion base;
    base.acceleration = Vector2(0.0, amplitude * std::sin(W * t));
    strip->solve(dt, zero_loads(*strip), base);
    strip->accept();
    worst_tip = std::max(worst_tip, std::abs(modal.tip_deflection() - beam(config.length) * std::sin(W * t)));
    worst_shear = std::max(worst_shear, std::abs(strip->root_reaction().force.y() - shear_amplitude * std::sin(W * t)));
  }
  std::printf("base excited: tip amplitude %.4e, max error %.2e; root shear amplitude %.4e, max error %.2e\n",
              beam(config.length), worst_tip, shear_amplitude, worst_shear);
  EXPECT_LT(worst_tip, 5e-3 * std::abs(beam(config.length)));
  EXPECT_LT(worst_shear, 5e-3 * std::abs(shear_amplitude));
}

// Large-deflection cantilever under a fixed-direction tip load P normal to its undeformed axis.
// Published values (K. Mattiasson, Int. J. Numer. Meth. Engng 17 (1981) 145-153, Table 1: elliptic-
// integral solution of the elastica; the problem of Bisshopp & Drucker, Q. Appl. Math. 3 (1945) 272),
// checked here against an independent shooting solution (RK4, 20000 steps) to 1e-5:
//   P L^2/EI   tip deflection v/L   shortening u/L
struct Elastica {
  double load, v, u;
};
constexpr Elastica kElastica[] = {{1.0, 0.30172, 0.05643}, {2.0, 0.49346, 0.16064}, {3.0, 0.60325, 0.25442},
                                  {4.0, 0.66996, 0.32894}, {5.0, 0.71379, 0.38763}, {10.0, 0.81061, 0.55500}};

TEST(StripVerification, ElasticaUnderATipLoad) {
  StripConfig config = testing::flap_config(StripModelKind::nonlinear, 4, 50);
  // A very thin strip: the shear and axial flexibility (h/L = 0.015) change v/L by ~1e-4 at most.
  auto strip = make_strip_model(config);
  const double L = config.length, EI = config.bending_stiffness;
  std::printf("P L^2/EI   v/L (FE)   ref       error     u/L (FE)   ref       error\n");
  for (const Elastica& row : kElastica) {
    StripLoads loads = zero_loads(*strip);
    loads.tip_force = Vector2(0.0, row.load * EI / (L * L));
    strip->solve_static(loads, BaseMotion{});
    const Vector2 tip = strip->positions().back();
    const double v = tip.y() / L, u = 1.0 - tip.x() / L;
    std::printf("%6.1f     %.5f   %.5f  %+.2e  %.5f   %.5f  %+.2e\n", row.load, v, row.v, v / row.v - 1.0, u, row.u,
                u / row.u - 1.0);
    EXPECT_NEAR(v / row.v, 1.0, 2e-3) << "P L^2/EI = " << row.load;
    EXPECT_NEAR(u / row.u, 1.0, 5e-3) << "P L^2/EI = " << row.load;
    // The reaction carries the tip load whatever the deflection.
    EXPECT_NEAR(strip->root_reaction().force.y(), loads.tip_force.y(), 1e-12 * loads.tip_force.y());
    EXPECT_NEAR(strip->root_reaction().moment, loads.tip_force.y() * tip.x(), 1e-9 * loads.tip_force.y() * L);
  }
}

TEST(StripVerification, ElasticaConvergesWithElements) {
  // P L^2/EI = 3: error of the tip deflection against the elastica (shooting value 0.603253) as the
  // elements are refined. The discretisation error of the linear elements (second order) and the
  // shear and axial flexibility of the real strip (h/L = 0.015, about +1e-4) have opposite signs, so
  // the error does not fall at a clean rate.
  const double reference = 0.603253;
  std::printf("elements  v/L       error\n");
  for (int n : {10, 20, 40, 80}) {
    const StripConfig config = testing::flap_config(StripModelKind::nonlinear, 4, n);
    auto strip = make_strip_model(config);
    StripLoads loads = zero_loads(*strip);
    loads.tip_force = Vector2(0.0, 3.0 * config.bending_stiffness / (config.length * config.length));
    strip->solve_static(loads, BaseMotion{});
    const double error = strip->positions().back().y() / config.length / reference - 1.0;
    std::printf("%5d     %.6f  %+.3e\n", n, strip->positions().back().y() / config.length, error);
    EXPECT_LT(std::abs(error), n >= 20 ? 5e-4 : 2e-3) << n << " elements";
  }
}

TEST(StripVerification, NonlinearEnergyInFreeVibration) {
  // Released from the static shape under P L^2/EI = 2 (tip 0.49 L), undamped, generalized-alpha with
  // rho_inf = 0.95 and T1/200: the total energy stays within 0.5% over three periods (it only decays,
  // by the integrator's dissipation). rho_inf = 1 (the midpoint form) is not robust here: the stiff
  // axial and shear modes make it unstable after ~170 steps (Newton fails).
  StripConfig config = testing::flap_config(StripModelKind::nonlinear, 4, 30);
  config.integrator = StripIntegrator::generalized_alpha;
  config.rho_infinity = 0.95;
  auto strip = make_strip_model(config);
  StripLoads loads = zero_loads(*strip);
  loads.tip_force = Vector2(0.0, 2.0 * config.bending_stiffness / (config.length * config.length));
  strip->solve_static(loads, BaseMotion{});
  const double e0 = strip->strain_energy();
  const double period =
      2.0 * M_PI / cantilever_omega(1, config.length, config.bending_stiffness, config.mass_per_length);
  const double dt = period / 200.0;
  double worst = 0.0, lowest_tip = 1.0;
  int iterations = 0;
  for (int k = 1; k <= 600; ++k) {
    strip->solve(dt, zero_loads(*strip), BaseMotion{});
    iterations += dynamic_cast<NonlinearStrip&>(*strip).last_iterations();
    strip->accept();
    const double energy = strip->strain_energy() + strip->relative_kinetic_energy();
    worst = std::max(worst, std::abs(energy / e0 - 1.0));
    lowest_tip = std::min(lowest_tip, strip->positions().back().y() / config.length);
  }
  std::printf(
      "nonlinear free vibration: max |E/E0 - 1| = %.3e over 3 periods; lowest tip %.3f L; %.1f Newton "
      "iterations per step\n",
      worst, lowest_tip, iterations / 600.0);
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(lowest_tip, -0.3);  // it swings through to the other side
}

TEST(StripVerification, NonlinearSmallAmplitudeDynamicsMatchModal) {
  // A small tip step load: the nonlinear beam follows the modal strip (4 modes, exact integrator).
  StripConfig nonlinear = testing::flap_config(StripModelKind::nonlinear, 4, 50);
  nonlinear.integrator = StripIntegrator::generalized_alpha;
  nonlinear.rho_infinity = 1.0;
  auto beam = make_strip_model(nonlinear);
  auto modal = make_strip_model(testing::flap_config(StripModelKind::modal, 6));
  const double P = 1e-3 * nonlinear.bending_stiffness / (nonlinear.length * nonlinear.length);
  const double period = 1.0 / 3.03, dt = period / 400.0;
  double worst = 0.0, largest = 0.0;
  for (int k = 1; k <= 400; ++k) {
    StripLoads lb = zero_loads(*beam), lm = zero_loads(*modal);
    lb.tip_force = lm.tip_force = Vector2(0.0, P);
    beam->solve(dt, lb, BaseMotion{});
    beam->accept();
    modal->solve(dt, lm, BaseMotion{});
    modal->accept();
    worst = std::max(worst, std::abs(beam->positions().back().y() - modal->positions().back().y()));
    largest = std::max(largest, std::abs(modal->positions().back().y()));
  }
  std::printf("small-amplitude step response: max tip difference %.3e of %.3e\n", worst, largest);
  EXPECT_LT(worst, 1e-2 * largest);
}

}  // namespace
}  // namespace bfsi::structure
