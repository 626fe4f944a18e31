// Unit tests of the geometrically exact strip: the element kernel, repeatable solves, reactions,
// follower loads, and the small-deflection limit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "strip_test_util.hpp"
#include "structure/modal_strip.hpp"
#include "structure/nonlinear_strip.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::structure {
namespace {

StripLoads zero_loads(const StripModel& strip) {
  const std::size_t n = strip.stations().size();
  return StripLoads{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
}

StripConfig nonlinear_config(int elements = 20) {
  StripConfig config = testing::flap_config(StripModelKind::nonlinear, 4, elements);
  config.integrator = StripIntegrator::generalized_alpha;
  return config;
}

TEST(ReissnerElement, ForceIsTheEnergyGradientAndTangentItsJacobian) {
  const BeamSection section{50.0, 20.0, 0.3};
  Vector6 q;
  q << 0.01, -0.02, 0.3, 0.11, 0.05, 0.7;
  const auto element = [&](const Vector6& u) {
    return reissner_element(u.segment<2>(0), u[2], u.segment<2>(3), u[5], 0.1, section);
  };
  const ReissnerElement e = element(q);
  for (int i = 0; i < 6; ++i) {
    const double step = 1e-6;
    Vector6 plus = q, minus = q;
    plus[i] += step;
    minus[i] -= step;
    EXPECT_NEAR(e.force[i], (element(plus).energy - element(minus).energy) / (2 * step), 1e-6 * e.force.norm());
    const Vector6 column = (element(plus).force - element(minus).force) / (2 * step);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(e.stiffness(j, i), column[j], 1e-5 * e.stiffness.norm());
  }
  EXPECT_LT((e.stiffness - e.stiffness.transpose()).norm(), 1e-12 * e.stiffness.norm());
}

TEST(ReissnerElement, RigidMotionIsStrainFree) {
  const BeamSection section{50.0, 20.0, 0.3};
  const double angle = 1.1, h = 0.1;
  const Vector2 ra(0.3, -0.2);
  const Vector2 rb = ra + h * Vector2(std::cos(angle), std::sin(angle));
  const ReissnerElement e = reissner_element(ra, angle, rb, angle, h, section);
  EXPECT_LT(e.strain.norm(), 1e-14);
  EXPECT_LT(e.force.norm(), 1e-12);
}

TEST(NonlinearStrip, SolveIsRepeatableAndAcceptCommits) {
  auto strip = make_strip_model(nonlinear_config());
  StripLoads loads = zero_loads(*strip);
  for (auto& value : loads.normal) value = 1e-3;
  BaseMotion base;
  base.acceleration = Vector2(0.5, 1.0);
  base.angular_velocity = 1.5;
  base.angular_acceleration = -2.0;
  strip->solve(1e-3, loads, base);
  const auto first = strip->positions();
  const RootReaction r1 = strip->root_reaction();
  strip->solve(1e-3, zero_loads(*strip), BaseMotion{});
  strip->solve(1e-3, loads, base);
  for (std::size_t j = 0; j < first.size(); ++j) EXPECT_EQ(first[j], strip->positions()[j]);
  EXPECT_EQ(r1.force, strip->root_reaction().force);
  strip->accept();
  strip->solve(1e-3, loads, base);
  EXPECT_NE(strip->positions().back(), first.back());
}

TEST(NonlinearStrip, SmallDeflectionMatchesTheLinearBeam) {
  // Tip load with P L^2 / EI = 1e-4: w(L) = P L^3 / (3 EI) within 0.1% (50 elements).
  const StripConfig config = nonlinear_config(50);
  auto strip = make_strip_model(config);
  StripLoads loads = zero_loads(*strip);
  const double L = config.length, EI = config.bending_stiffness;
  loads.tip_force = Vector2(0.0, 1e-4 * EI / (L * L));
  strip->solve_static(loads, BaseMotion{});
  const double expected = loads.tip_force.y() * L * L * L / (3.0 * EI);
  EXPECT_NEAR(strip->positions().back().y() / expected, 1.0, 1e-3);
  EXPECT_NEAR(strip->root_reaction().force.y(), loads.tip_force.y(), 1e-18);
  EXPECT_NEAR(strip->root_reaction().moment, loads.tip_force.y() * L, 1e-4 * loads.tip_force.y() * L);
}

TEST(NonlinearStrip, FollowerPressureBendsWithTheChordMoment) {
  // A follower pressure p has the resultant p k x (r(L) - r(s)) beyond s, so the bending moment at s
  // is M(s) = p |r(L) - r(s)|^2 / 2 exactly (large deflection).
  const StripConfig config = nonlinear_config(80);
  auto strip = make_strip_model(config);
  auto& beam = dynamic_cast<NonlinearStrip&>(*strip);
  StripLoads loads = zero_loads(*strip);
  const double L = config.length, EI = config.bending_stiffness;
  const double p = 3.0 * EI / (L * L * L);  // p L^3 / EI = 3: tip rotation about 0.5 rad
  loads.pressure.assign(strip->stations().size(), p);
  strip->solve_static(loads, BaseMotion{});
  const auto r = strip->positions();
  const auto stresses = beam.element_stresses();
  double worst = 0.0;
  for (std::size_t e = 0; e < stresses.size(); ++e) {
    const Vector2 mid = 0.5 * (r[e] + r[e + 1]);
    const double expected = 0.5 * p * (r.back() - mid).squaredNorm();
    worst = std::max(worst, std::abs(stresses[e][2] - expected));
  }
  EXPECT_LT(worst, 2e-3 * 0.5 * p * L * L);
  EXPECT_GT(beam.rotations().back(), 0.3);
  // The follower keeps pushing normal to the bent strip: it lifts the tip higher than a load of the
  // same size fixed along y, whose lever arm shrinks as the strip bends.
  StripLoads fixed = zero_loads(*strip);
  fixed.normal.assign(strip->stations().size(), p);
  auto other = make_strip_model(config);
  other->solve_static(fixed, BaseMotion{});
  EXPECT_GT(r.back().y(), other->positions().back().y());
}

struct Momentum {
  Vector2 linear;
  double angular;
};

Momentum momentum(const StripModel& strip, double theta, double omega) {
  const Vector2 S = strip.first_moment_of_mass();
  const Vector2 p_root = omega * Vector2(-S.y(), S.x()) + strip.relative_linear_momentum();
  return {Eigen::Rotation2D<double>(theta) * p_root,
          omega * strip.moment_of_inertia_about_root() + strip.relative_angular_momentum()};
}

TEST(NonlinearStrip, ReactionIsMinusTheRateOfMomentum) {
  // As for the modal strip: the root turns about the fixed origin, here with the smooth start
  // theta = A (1 - cos w t)^2 / 4 (rate and angular acceleration zero at t = 0), enough to bend the
  // strip visibly; the reaction is -dP/dt and -dH/dt (central differences).
  StripConfig config = nonlinear_config(20);
  config.rho_infinity = 1.0;
  config.newton_tolerance = 1e-13;
  auto strip = make_strip_model(config);
  const double A = 0.6, w = 25.0, dt = 2e-5;
  const auto angle = [&](double t) { return 0.25 * A * std::pow(1.0 - std::cos(w * t), 2); };
  const auto motion = [&](double t) {
    const double c = std::cos(w * t), s = std::sin(w * t);
    BaseMotion base;
    base.angular_velocity = 0.5 * A * w * (1.0 - c) * s;
    base.angular_acceleration = 0.5 * A * w * w * (s * s + (1.0 - c) * c);
    return base;
  };
  std::vector<Momentum> history;
  std::vector<RootReaction> reactions;
  const StripLoads none = zero_loads(*strip);
  for (int n = 1; n <= 2500; ++n) {
    const double t = n * dt;
    strip->solve(dt, none, motion(t));
    strip->accept();
    history.push_back(momentum(*strip, angle(t), motion(t).angular_velocity));
    reactions.push_back(strip->root_reaction());
  }
  double worst_force = 0.0, worst_moment = 0.0, scale_force = 0.0, scale_moment = 0.0;
  for (std::size_t n = 1; n + 1 < history.size(); ++n) {
    const double t = (static_cast<double>(n) + 1.0) * dt;
    const Vector2 rate = (history[n + 1].linear - history[n - 1].linear) / (2.0 * dt);
    const Vector2 force = Eigen::Rotation2D<double>(angle(t)) * reactions[n].force;
    const double rate_h = (history[n + 1].angular - history[n - 1].angular) / (2.0 * dt);
    worst_force = std::max(worst_force, (force + rate).norm());
    worst_moment = std::max(worst_moment, std::abs(reactions[n].moment + rate_h));
    scale_force = std::max(scale_force, force.norm());
    scale_moment = std::max(scale_moment, std::abs(reactions[n].moment));
  }
  EXPECT_LT(worst_force, 1e-3 * scale_force);
  EXPECT_LT(worst_moment, 1e-3 * scale_moment);
}

TEST(NonlinearStrip, VanishingStepGivesConsistentAccelerations) {
  // A vanishing step under a sudden root acceleration leaves the strip in place and gives it the
  // accelerations of the equations: undeformed, the free nodes feel no elastic force, so only the
  // root element's share of the mass (consistent mass) follows the root at once, and the reaction is
  // a small part of -m a0; a normal step follows without a start-up jolt.
  auto strip = make_strip_model(nonlinear_config(20));
  BaseMotion base;
  base.acceleration = Vector2(0.0, 5.0);
  strip->solve(1e-12, zero_loads(*strip), base);
  EXPECT_LT(strip->root_reaction().force.y(), 0.0);
  EXPECT_GT(strip->root_reaction().force.y(), -0.05 * strip->mass() * 5.0);
  EXPECT_EQ(strip->positions().back(), Vector2(0.04, 0.0));
  strip->accept();
  strip->solve(1e-3, zero_loads(*strip), base);
  EXPECT_LE(dynamic_cast<NonlinearStrip&>(*strip).last_iterations(), 6);
}

TEST(NonlinearStrip, SteadyRotationPullsOnTheRoot) {
  const StripConfig config = nonlinear_config(20);
  auto strip = make_strip_model(config);
  BaseMotion base;
  base.angular_velocity = 2.0;
  strip->solve_static(zero_loads(*strip), base);
  // Omega^2 times the first moment of the (slightly stretched) strip.
  EXPECT_NEAR(strip->root_reaction().force.x(), 4.0 * strip->first_moment_of_mass().x(), 1e-15);
  EXPECT_NEAR(strip->first_moment_of_mass().x(), 0.5 * config.mass_per_length * config.length * config.length,
              1e-6 * config.mass_per_length * config.length * config.length);
  EXPECT_NEAR(strip->mass(), config.mass_per_length * config.length, 1e-15);
}

}  // namespace
}  // namespace bfsi::structure
