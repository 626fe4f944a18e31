// Unit tests of the clamped-free modes: frequency equation roots, analytic and FE modes.
#include <gtest/gtest.h>

#include <cmath>

#include "strip_test_util.hpp"
#include "structure/cantilever_modes.hpp"
#include "structure/quadrature.hpp"

namespace bfsi::structure {
namespace {

TEST(CantileverModes, FrequencyEquationRoots) {
  // Roots of cos x cosh x = -1 (e.g. Blevins, Formulas for natural frequency and mode shape, Table 8-1).
  const double expected[] = {1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755, 14.1371683910465};
  for (int i = 1; i <= 5; ++i) EXPECT_NEAR(cantilever_beta_l(i), expected[i - 1], 1e-12) << "mode " << i;
  for (int i = 1; i <= 50; ++i) {
    const double x = cantilever_beta_l(i);
    EXPECT_NEAR(std::cos(x) + 1.0 / std::cosh(x), 0.0, 1e-13) << "mode " << i;
  }
}

TEST(CantileverModes, GaussLegendreIsExact) {
  for (int n : {1, 3, 6, 12}) {
    const GaussRule rule = gauss_legendre(n);
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      double sum = 0.0;
      for (std::size_t q = 0; q < rule.points.size(); ++q) sum += rule.weights[q] * std::pow(rule.points[q], degree);
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / (degree + 1.0);
      EXPECT_NEAR(sum, exact, 1e-14) << n << " points, degree " << degree;
    }
  }
}

TEST(CantileverModes, AnalyticFrequenciesAndOrthonormality) {
  const StripConfig config = testing::flap_config(StripModelKind::modal, 10, 40);
  const ModeSet modes = analytic_modes(config);
  ASSERT_EQ(modes.n_modes(), 10);
  // f1 = 3.03 Hz for the flap (benchmarks.md 1.5).
  EXPECT_NEAR(modes.omega[0] / (2.0 * M_PI), 3.03, 0.005);
  const double scale = std::sqrt(config.bending_stiffness / (config.mass_per_length * std::pow(config.length, 4)));
  for (int i = 0; i < 10; ++i) {
    const double bl = cantilever_beta_l(i + 1);
    EXPECT_NEAR(modes.omega[i] / (bl * bl * scale), 1.0, 1e-12);
    EXPECT_GT(modes.tip_shape[i], 0.0);
    // Unit modal mass of the classical shape: its tip value is 2 / sqrt(m).
    EXPECT_NEAR(modes.tip_shape[i] * std::sqrt(modes.mass), 2.0, 1e-9) << "mode " << i + 1;
  }
  // Orthonormality by an independent fine Gauss quadrature.
  const GaussRule rule = gauss_legendre(40);
  Matrix gram = Matrix::Zero(10, 10);
  const int pieces = 20;
  for (int p = 0; p < pieces; ++p) {
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double s = config.length * (p + 0.5 * (1.0 + rule.points[q])) / pieces;
      const Vector w = modes.evaluate(s);
      gram += 0.5 * config.length / pieces * rule.weights[q] * config.mass_per_length * w * w.transpose();
    }
  }
  EXPECT_LT((gram - Matrix::Identity(10, 10)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(modes.mass, config.mass_per_length * config.length, 1e-15);
}

TEST(CantileverModes, StableShapesForHighModes) {
  // The classical form cancels cosh and sinh of bL ~ 150; the stable form keeps |W| <= ~2.
  for (int i : {20, 35, 50}) {
    double largest = 0.0;
    for (int k = 0; k <= 200; ++k) largest = std::max(largest, std::abs(cantilever_shape(i, 1.0, k / 200.0)));
    EXPECT_LT(largest, 2.01) << "mode " << i;
    EXPECT_NEAR(std::abs(cantilever_shape(i, 1.0, 1.0)), 2.0, 1e-9) << "mode " << i;
  }
}

TEST(CantileverModes, FeModesMatchAnalytic) {
  const StripConfig config = testing::flap_config(StripModelKind::fe_modal, 6, 40);
  const ModeSet fe = fe_modes(config);
  const ModeSet exact = analytic_modes(testing::flap_config(StripModelKind::modal, 6, 40));
  for (int i = 0; i < 6; ++i) {
    // Hermite cubics: the frequency error grows like (beta h)^4 (1e-6 for the first three modes).
    const double bh = cantilever_beta_l(i + 1) / 40.0;
    const double tolerance = 1e-3 * std::pow(bh, 4);
    EXPECT_GT(fe.omega[i], exact.omega[i]) << "mode " << i + 1;  // Rayleigh-Ritz: from above
    EXPECT_NEAR(fe.omega[i] / exact.omega[i], 1.0, tolerance) << "mode " << i + 1;
    EXPECT_NEAR(fe.tip_shape[i] / exact.tip_shape[i], 1.0, 3 * tolerance) << "mode " << i + 1;
    EXPECT_NEAR(fe.participation[i] / exact.participation[i], 1.0, 3 * tolerance) << "mode " << i + 1;
  }
}

TEST(CantileverModes, TaperedStripStiffensTowardsTheRoot) {
  StripConfig config = testing::flap_config(StripModelKind::fe_modal, 3, 40);
  config.tip_width_ratio = 0.5;
  const ModeSet tapered = fe_modes(config);
  const ModeSet uniform = analytic_modes(testing::flap_config(StripModelKind::modal, 3, 40));
  // Less mass far from the root: the first frequency rises (for a width taper to 1/2: about +20%).
  EXPECT_GT(tapered.omega[0], 1.1 * uniform.omega[0]);
  EXPECT_NEAR(tapered.mass, 0.75 * uniform.mass, 1e-12);
}

}  // namespace
}  // namespace bfsi::structure
