// Unit tests of the modal strip behind the StripModel interface: statics, repeatable solves,
// root reactions and their consistency with the strip's momentum.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "strip_test_util.hpp"
#include "structure/modal_strip.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::structure {
namespace {

StripLoads uniform_load(const StripModel& strip, double fx, double fy) {
  const std::size_t n = strip.stations().size();
  return StripLoads{std::vector<double>(n, fx), std::vector<double>(n, fy)};
}

TEST(ModalStrip, StaticReactionIsTheLoadResultantWhateverTheModes) {
  for (int modes : {1, 4}) {
    const StripConfig config = testing::flap_config(StripModelKind::modal, modes);
    auto strip = make_strip_model(config);
    const double q = 0.01;
    strip->solve_static(uniform_load(*strip, 0.0, -q), BaseMotion{});
    const RootReaction r = strip->root_reaction();
    const double L = config.length;
    EXPECT_NEAR(r.force.y(), -q * L, 1e-15);
    EXPECT_NEAR(r.force.x(), 0.0, 1e-15);
    // Moment of the load on the (slightly) deflected chords: -q L^2/2 to first order.
    EXPECT_NEAR(r.moment, -0.5 * q * L * L, 1e-9);
    EXPECT_LT(strip->positions().back().y(), 0.0);
  }
}

TEST(ModalStrip, SolveIsRepeatableAndAcceptCommits) {
  auto strip = make_strip_model(testing::flap_config(StripModelKind::modal, 4));
  const StripLoads loads = uniform_load(*strip, 0.0, 0.02);
  BaseMotion base;
  base.acceleration = Vector2(1.0, -2.0);
  base.angular_velocity = 0.5;
  base.angular_acceleration = 3.0;
  strip->solve(1e-3, loads, base);
  const auto first = strip->positions();
  const RootReaction r1 = strip->root_reaction();
  strip->solve(1e-3, uniform_load(*strip, 0.0, -5.0), BaseMotion{});  // another iterate
  strip->solve(1e-3, loads, base);
  const auto again = strip->positions();
  for (std::size_t j = 0; j < first.size(); ++j) EXPECT_EQ(first[j], again[j]);
  EXPECT_EQ(r1.force, strip->root_reaction().force);
  EXPECT_EQ(r1.moment, strip->root_reaction().moment);
  strip->accept();
  EXPECT_EQ(strip->positions().back(), first.back());
  strip->solve(1e-3, loads, base);
  EXPECT_NE(strip->positions().back(), first.back());
}

TEST(ModalStrip, StaticTipDeflectionConvergesWithModes) {
  // w(L) = P L^3 / (3 EI) for a tip load and q L^4 / (8 EI) for a uniform load.
  const StripConfig base_config = testing::flap_config(StripModelKind::modal, 1);
  const double L = base_config.length, EI = base_config.bending_stiffness;
  const double P = 1e-4, q = 1e-3;
  double previous_tip_error = 1.0;
  for (int modes = 1; modes <= 10; ++modes) {
    auto strip = make_strip_model(testing::flap_config(StripModelKind::modal, modes));
    StripLoads tip = uniform_load(*strip, 0.0, 0.0);
    tip.tip_force = Vector2(0.0, P);
    strip->solve_static(tip, BaseMotion{});
    const double tip_error = strip->positions().back().y() / (P * L * L * L / (3.0 * EI)) - 1.0;
    strip->solve_static(uniform_load(*strip, 0.0, q), BaseMotion{});
    const double uniform_error = strip->positions().back().y() / (q * L * L * L * L / (8.0 * EI)) - 1.0;
    EXPECT_LT(std::abs(tip_error), previous_tip_error) << modes << " modes";
    previous_tip_error = std::abs(tip_error);
    if (modes >= 4) {
      EXPECT_LT(std::abs(tip_error), 5e-3) << modes << " modes";
      EXPECT_LT(std::abs(uniform_error), 5e-3) << modes << " modes";
    }
  }
}

// Absolute linear momentum (inertial components) and angular momentum about the root of a strip
// whose root stays at the inertial origin and turns by theta.
struct Momentum {
  Vector2 linear;
  double angular;
};

Momentum momentum(const StripModel& strip, double theta, double omega) {
  const Vector2 S = strip.first_moment_of_mass();
  const Vector2 p_root = omega * Vector2(-S.y(), S.x()) + strip.relative_linear_momentum();
  const Eigen::Rotation2D<double> rotation(theta);
  return {rotation * p_root, omega * strip.moment_of_inertia_about_root() + strip.relative_angular_momentum()};
}

TEST(ModalStrip, ReactionIsMinusTheRateOfMomentum) {
  // The root turns about the (fixed) inertial origin with theta(t) = A sin(w t) and also accelerates
  // along y (root-frame components); in vacuum the reaction on the body is -dP/dt (and -dH/dt about
  // the root, for a fixed root). Checked against central differences of the momenta.
  for (auto integrator : {StripIntegrator::exact, StripIntegrator::generalized_alpha}) {
    StripConfig config = testing::flap_config(StripModelKind::modal, 5);
    config.integrator = integrator;
    config.damping_ratios = {0.02};
    auto strip = make_strip_model(config);
    const double A = 0.4, w = 15.0, dt = 2e-5;
    const auto motion = [&](double t) {
      BaseMotion base;
      base.angular_velocity = A * w * std::cos(w * t);
      base.angular_acceleration = -A * w * w * std::sin(w * t);
      return base;
    };
    std::vector<Momentum> history;
    std::vector<RootReaction> reactions;
    const StripLoads none = uniform_load(*strip, 0.0, 0.0);
    for (int n = 1; n <= 4000; ++n) {
      const double t = n * dt;
      strip->solve(dt, none, motion(t));
      strip->accept();
      history.push_back(momentum(*strip, A * std::sin(w * t), motion(t).angular_velocity));
      reactions.push_back(strip->root_reaction());
    }
    double worst_force = 0.0, worst_moment = 0.0, scale_force = 0.0, scale_moment = 0.0;
    for (std::size_t n = 1; n + 1 < history.size(); ++n) {
      const double t = (static_cast<double>(n) + 1.0) * dt;
      const Vector2 rate = (history[n + 1].linear - history[n - 1].linear) / (2.0 * dt);
      const Vector2 force = Eigen::Rotation2D<double>(A * std::sin(w * t)) * reactions[n].force;
      const double rate_h = (history[n + 1].angular - history[n - 1].angular) / (2.0 * dt);
      worst_force = std::max(worst_force, (force + rate).norm());
      worst_moment = std::max(worst_moment, std::abs(reactions[n].moment + rate_h));
      scale_force = std::max(scale_force, force.norm());
      scale_moment = std::max(scale_moment, std::abs(reactions[n].moment));
    }
    EXPECT_LT(worst_force, 1e-4 * scale_force) << to_string(integrator);
    EXPECT_LT(worst_moment, 1e-4 * scale_moment) << to_string(integrator);
  }
}

TEST(ModalStrip, SteadyRotationPullsOnTheRoot) {
  // Constant rate, no deflection: the strip pulls outwards with Omega^2 times its first moment.
  const StripConfig config = testing::flap_config(StripModelKind::modal, 3);
  auto strip = make_strip_model(config);
  BaseMotion base;
  base.angular_velocity = 2.0;
  strip->solve_static(uniform_load(*strip, 0.0, 0.0), base);
  const double S = 0.5 * config.mass_per_length * config.length * config.length;
  EXPECT_NEAR(strip->root_reaction().force.x(), 4.0 * S, 1e-15);
  EXPECT_NEAR(strip->root_reaction().force.y(), 0.0, 1e-18);
}

TEST(ModalStrip, BaseAccelerationIsAnInertialLoad) {
  // A steady root acceleration a0 deflects the strip as the load -rhoA a0 does, and the root
  // carries -m a0 (d'Alembert).
  const StripConfig config = testing::flap_config(StripModelKind::modal, 4);
  auto by_base = make_strip_model(config);
  auto by_load = make_strip_model(config);
  BaseMotion base;
  base.acceleration = Vector2(0.0, 9.81);
  by_base->solve_static(uniform_load(*by_base, 0.0, 0.0), base);
  by_load->solve_static(uniform_load(*by_load, 0.0, -config.mass_per_length * 9.81), BaseMotion{});
  EXPECT_NEAR(by_base->positions().back().y(), by_load->positions().back().y(), 1e-15);
  EXPECT_NEAR(by_base->root_reaction().force.y(), -by_base->mass() * 9.81, 1e-15);
}

TEST(ModalStrip, VanishingStepGivesConsistentAccelerations) {
  // FlyingBody starts a motion with a vanishing step; generalized-alpha then returns the accelerations
  // of the equations themselves, as the exact integrator does.
  StripConfig config = testing::flap_config(StripModelKind::modal, 4);
  auto exact = make_strip_model(config);
  config.integrator = StripIntegrator::generalized_alpha;
  auto alpha = make_strip_model(config);
  StripLoads loads = uniform_load(*exact, 0.0, 0.01);
  BaseMotion base;
  base.acceleration = Vector2(0.0, 3.0);
  base.angular_velocity = 1.0;
  base.angular_acceleration = 2.0;
  exact->solve(1e-9, loads, base);
  alpha->solve(1e-9, loads, base);
  const Vector& a_exact = dynamic_cast<ModalStrip&>(*exact).modal_acceleration();
  const Vector& a_alpha = dynamic_cast<ModalStrip&>(*alpha).modal_acceleration();
  EXPECT_LT((a_exact - a_alpha).norm(), 1e-9 * a_exact.norm());
  EXPECT_NEAR(exact->root_reaction().force.y(), alpha->root_reaction().force.y(),
              1e-9 * std::abs(exact->root_reaction().force.y()));
}

TEST(ModalStrip, EnergyOfFreeVibrationIsConstant) {
  auto strip = make_strip_model(testing::flap_config(StripModelKind::modal, 4));
  auto& modal = dynamic_cast<ModalStrip&>(*strip);
  Vector x = Vector::Zero(4), v = Vector::Zero(4);
  x << 1e-3, -2e-4, 5e-5, 1e-5;
  modal.set_modal_state(x, v);
  const double e0 = strip->strain_energy() + strip->relative_kinetic_energy();
  for (int n = 0; n < 500; ++n) {
    strip->solve(1e-3, {}, BaseMotion{});
    strip->accept();
  }
  EXPECT_NEAR((strip->strain_energy() + strip->relative_kinetic_energy()) / e0, 1.0, 1e-12);
}

}  // namespace
}  // namespace bfsi::structure
