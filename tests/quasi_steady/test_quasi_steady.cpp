// Unit tests of the quasi-steady aerodynamics: table interpolation and symmetry, the paper's
// Table 1 coefficients at 10 degrees, moment transfer, resistive strip loads and their directions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "fluid/quasi_steady/quasi_steady.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::fluid::quasi_steady {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

QuasiSteadyConfig default_config(double cg = 0.1) {
  const io::Case c = sim::case_schema().load_text("[case]\nname = \"t\"\n", "t.toml");
  return config_from_case(c, cg);
}

/// A straight strip from the origin at `angle` from +X, at rest in the flight frame.
StripState straight_strip(double length, double width, int n, double angle) {
  StripState s;
  s.width = width;
  for (int i = 0; i < n; ++i) {
    const double x = length * i / (n - 1);
    s.stations.push_back(x);
    s.positions.emplace_back(x * std::cos(angle), x * std::sin(angle));
    s.velocities.emplace_back(0.0, 0.0);
  }
  return s;
}

TEST(CoefficientTable, InterpolatesAndUsesSymmetry) {
  const CoefficientTable t({0, 10, 20}, {0.3, 0.6}, {0, 1, 2, 0, 2, 4}, true, "t");
  EXPECT_DOUBLE_EQ(t(5 * kDeg, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(t(5 * kDeg, 0.45), 0.75);
  EXPECT_DOUBLE_EQ(t(-5 * kDeg, 0.3), -0.5);
  EXPECT_DOUBLE_EQ(t(30 * kDeg, 0.9), 4.0);  // clamped in both directions
  const CoefficientTable even({0, 10}, {0.4}, {1, 3}, false, "e");
  EXPECT_DOUBLE_EQ(even(-5 * kDeg, 0.4), 2.0);
  EXPECT_THROW(CoefficientTable({0, 10}, {0.4}, {1}, true, "bad"), core::InputError);
  EXPECT_THROW(CoefficientTable({10, 0}, {0.4}, {1, 2}, true, "bad"), core::InputError);
}

// Consistency with the calibration, not validation: the default tables are built from Table 1.
TEST(QuasiSteady, CalibrationReadsBackTable1BodyAloneAt10Degrees) {
  const QuasiSteady model(default_config());
  const Vector3 c = model.body_coefficients(10 * kDeg);
  EXPECT_NEAR(c[0], 1.04, 1e-12);  // C_A
  EXPECT_NEAR(c[1], 0.11, 1e-12);  // C_N
  EXPECT_NEAR(c[2], 0.08, 1e-12);  // |C_m| about the CG at 0.1 m, destabilizing (docs/quasi-steady.md)
}

TEST(QuasiSteady, MomentTransfersToTheCg) {
  const QuasiSteady forward(default_config(0.08)), aft(default_config(0.12));
  const double alpha = 10 * kDeg;
  const double cn = forward.body_coefficients(alpha)[1];
  EXPECT_NEAR(aft.body_coefficients(alpha)[2] - forward.body_coefficients(alpha)[2], cn * 0.04 / 0.1, 1e-12);
}

TEST(QuasiSteady, BodyLoadsAndPitchDamping) {
  QuasiSteady model(default_config());
  BodyState body;
  body.pitch = 10 * kDeg;
  const FluidLoads still = model.solve(0, 1e-3, body, {});
  const double qs = model.dynamic_pressure() * 7.853981633974483e-3;
  EXPECT_NEAR(still.incidence, body.pitch, 1e-14);
  EXPECT_NEAR(still.body_moment, qs * 0.1 * 0.08, 1e-9);
  // Axial force points aft (toward -X for a body flying along +X), normal force up.
  EXPECT_LT(still.body_force.x(), 0.0);
  const Vector2 nose(std::cos(body.pitch), std::sin(body.pitch)), up(-nose.y(), nose.x());
  EXPECT_NEAR(still.body_force.dot(up), qs * 0.11, 1e-9);
  body.pitch_rate = 1.0;
  const FluidLoads turning = model.solve(0, 1e-3, body, {});
  EXPECT_NEAR(turning.body_moment - still.body_moment, qs * 0.1 * (-1.0) * 0.1 / (2 * model.flight_speed()), 1e-9);
  EXPECT_NEAR(model.flight_speed(), 0.4 * std::sqrt(1.4 * 287.05 * 288.15), 1e-9);
}

TEST(QuasiSteady, PrandtlGlauertScalesNormalForce) {
  QuasiSteadyConfig config = default_config();
  config.flow.mach = 0.6;
  const QuasiSteady fast(config);
  const double ratio = std::sqrt(1 - 0.16) / std::sqrt(1 - 0.36);
  EXPECT_NEAR(fast.body_coefficients(10 * kDeg)[1], 0.11 * ratio, 1e-12);
  EXPECT_NEAR(fast.body_coefficients(10 * kDeg)[0], 1.04, 1e-12);
}

TEST(QuasiSteady, AlignedStripFeelsOnlyDragAlongItself) {
  const QuasiSteady model(default_config());
  // Along the flow: aft of a body flying along +X is -X.
  const StripState strip = straight_strip(0.45, 0.02, 46, std::numbers::pi);
  const auto loads = model.strip_loads(strip);
  double drag = 0.0;
  for (std::size_t i = 0; i + 1 < strip.stations.size(); ++i) {
    EXPECT_NEAR(loads[i].y(), 0.0, 1e-9);
    EXPECT_LT(loads[i].x(), 0.0);  // pulls the strip aft, away from the body
    drag -= 0.5 * (loads[i].x() + loads[i + 1].x()) * (strip.stations[i + 1] - strip.stations[i]);
  }
  EXPECT_GT(drag, 0.0);
}

TEST(QuasiSteady, CalibratedFlutterDragGivesTheTable1Increment) {
  // Consistency with the calibration, not validation: fluid.strip.flutter_drag is chosen so that the
  // strip along the flow raises the axial coefficient by Table 1's increment, 1.35 - 1.04.
  const QuasiSteady model(default_config());
  const StripState strip = straight_strip(0.45, 0.02, 46, std::numbers::pi);
  const auto loads = model.strip_loads(strip);
  double drag = 0.0;
  for (std::size_t i = 0; i + 1 < strip.stations.size(); ++i) {
    drag -= 0.5 * (loads[i].x() + loads[i + 1].x()) * (strip.stations[i + 1] - strip.stations[i]);
  }
  const double delta_ca = drag / (model.dynamic_pressure() * 7.853981633974483e-3);
  EXPECT_NEAR(delta_ca, 0.31, 0.01);
}

TEST(QuasiSteady, InclinedStripIsPushedTowardTheFlow) {
  const QuasiSteady model(default_config());
  // Strip pointing aft but 10 degrees below the flow (a body pitched nose-up by 10 degrees).
  const StripState strip = straight_strip(0.45, 0.02, 10, std::numbers::pi + 10 * kDeg);
  const auto loads = model.strip_loads(strip);
  // The crossflow pushes the strip up, toward alignment with the flow.
  for (std::size_t i = 0; i < strip.stations.size(); ++i) EXPECT_GT(loads[i].y(), 0.0);
}

TEST(QuasiSteady, MovingStripIsDamped) {
  const QuasiSteady model(default_config());
  StripState strip = straight_strip(0.45, 0.02, 10, std::numbers::pi);
  for (auto& v : strip.velocities) v = Vector2(0.0, 5.0);  // moving up
  const auto loads = model.strip_loads(strip);
  for (std::size_t i = 0; i < strip.stations.size(); ++i) EXPECT_LT(loads[i].y(), 0.0);
}

}  // namespace
}  // namespace bfsi::fluid::quasi_steady
