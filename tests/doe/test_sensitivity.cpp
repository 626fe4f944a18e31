// Unit tests of the sensitivity and uncertainty pieces: scrambled Sobol' points, Saltelli layouts, Morris designs,
// Legendre expansions, distributions, limits and exceedance intervals.
#include <gtest/gtest.h>

#include <boost/math/distributions/lognormal.hpp>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "doe/design_builder.hpp"
#include "doe/morris.hpp"
#include "doe/polynomial_sobol.hpp"
#include "doe/sensitivity_design.hpp"
#include "doe/sobol_indices.hpp"
#include "doe/uncertainty.hpp"

namespace bfsi::doe {
namespace {

TEST(ScrambledSobol, PointsAreInTheOpenCubeStratifiedAndSeedDependent) {
  const Matrix p = scrambled_sobol(64, 3, 7);
  EXPECT_GT(p.minCoeff(), 0.0);
  EXPECT_LT(p.maxCoeff(), 1.0);
  // A (t, m, s)-net in base 2 stays one under the scramble: 64 points put 8 in each eighth of every axis.
  for (Eigen::Index j = 0; j < 3; ++j) {
    std::vector<int> count(8, 0);
    for (Eigen::Index i = 0; i < 64; ++i) ++count[static_cast<std::size_t>(p(i, j) * 8)];
    for (int c : count) EXPECT_EQ(c, 8);
  }
  EXPECT_EQ(scrambled_sobol(64, 3, 7), p);
  EXPECT_NE(scrambled_sobol(64, 3, 8), p);
}

TEST(Saltelli, SampleHasTheLayoutAndIsRecognised) {
  for (bool second : {false, true}) {
    const SaltelliLayout layout{16, 3, second};
    const Matrix s = saltelli_sample(layout, 3);
    ASSERT_EQ(static_cast<std::size_t>(s.rows()), layout.n_runs());
    EXPECT_EQ(s.rows(), second ? 16 * 8 : 16 * 5);
    for (std::size_t j = 0; j < 16; ++j) {
      EXPECT_EQ(s(static_cast<Eigen::Index>(layout.ab(1, j)), 1), s(static_cast<Eigen::Index>(layout.b(j)), 1));
      EXPECT_EQ(s(static_cast<Eigen::Index>(layout.ab(1, j)), 0), s(static_cast<Eigen::Index>(layout.a(j)), 0));
    }
    const auto found = detect_saltelli_layout((2.0 * s.array() - 1.0).matrix());
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->n_base, 16u);
    EXPECT_EQ(found->second_order, second);
  }
  EXPECT_FALSE(detect_saltelli_layout(scrambled_sobol(80, 3, 1)).has_value());
}

TEST(Saltelli, FailedRunsDropTheirBasePoint) {
  const SaltelliLayout layout{64, 2, false};
  const Matrix s = saltelli_sample(layout, 1);
  Vector y = s.col(0) + 2.0 * s.col(1);
  y(static_cast<Eigen::Index>(layout.ab(0, 5))) = std::nan("");
  const auto indices = sobol_indices(layout, y, {"a", "b"}, {100, 0.95, 1});
  EXPECT_EQ(indices.n_used, 63u);
  EXPECT_THROW(sobol_indices(layout, Vector::Zero(y.size()), {"a", "b"}), core::InputError);
}

TEST(Morris, TrajectoriesMoveOneFactorByDeltaOnTheGrid) {
  const MorrisOptions options{MorrisScheme::trajectory, 6, 4, 5};
  const Matrix m = morris_design(3, options);
  ASSERT_EQ(m.rows(), 24);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < 3; ++j) {
      const double level = m(i, j) * 3.0;  // p = 4: levels 0, 1/3, 2/3, 1
      EXPECT_NEAR(level, std::round(level), 1e-12);
    }
  }
  for (Eigen::Index t = 0; t < 6; ++t) {
    for (Eigen::Index r = 1; r <= 3; ++r) {
      const Vector step = m.row(4 * t + r) - m.row(4 * t + r - 1);
      EXPECT_NEAR(step.cwiseAbs().sum(), 2.0 / 3.0, 1e-12);
      EXPECT_NEAR(step.cwiseAbs().maxCoeff(), 2.0 / 3.0, 1e-12);
    }
  }
  EXPECT_EQ(detect_morris_scheme(m), MorrisScheme::trajectory);
  EXPECT_EQ(detect_morris_scheme(morris_design(3, {MorrisScheme::radial, 6, 4, 5})), MorrisScheme::radial);
  EXPECT_THROW(detect_morris_scheme(scrambled_sobol(24, 3, 1)), core::InputError);
}

TEST(Morris, LinearFunctionHasItsSlopesAndNoSpread) {
  // f = 3 x1 - 2 x2 + 0.5 x3: every elementary effect is the slope, so mu = c, mu* = |c|, sigma = 0.
  for (MorrisScheme scheme : {MorrisScheme::trajectory, MorrisScheme::radial}) {
    const Matrix m = morris_design(3, {scheme, 10, 4, 2});
    const Vector y = 3.0 * m.col(0) - 2.0 * m.col(1) + 0.5 * m.col(2);
    const auto r = morris_effects(m, y, {"a", "b", "c"}, {200, 0.95, 1});
    const double c[3] = {3.0, -2.0, 0.5};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.effects[i].mu, c[i], 1e-9);
      EXPECT_NEAR(r.effects[i].mu_star.value, std::abs(c[i]), 1e-9);
      EXPECT_NEAR(r.effects[i].sigma, 0.0, 1e-9);
    }
  }
}

TEST(Morris, InteractionShowsAsSpread) {
  const Matrix m = morris_design(3, {MorrisScheme::trajectory, 20, 4, 3});
  const Vector y = m.col(0).cwiseProduct(m.col(1)) + m.col(2);
  const auto r = morris_effects(m, y, {"a", "b", "c"});
  EXPECT_GT(r.effects[0].sigma, 0.1);
  EXPECT_GT(r.effects[1].sigma, 0.1);
  EXPECT_NEAR(r.effects[2].sigma, 0.0, 1e-9);
}

TEST(PolynomialSobol, LegendreExpansionOfMonomials) {
  const auto c3 = monomial_in_legendre(3);  // x^3 = (3/5) P1 + (2/5) P3
  ASSERT_EQ(c3.size(), 4u);
  EXPECT_NEAR(c3[0], 0.0, 1e-15);
  EXPECT_NEAR(c3[1], 0.6, 1e-15);
  EXPECT_NEAR(c3[2], 0.0, 1e-15);
  EXPECT_NEAR(c3[3], 0.4, 1e-15);
  const auto c2 = monomial_in_legendre(2);  // x^2 = 1/3 + (2/3) P2
  EXPECT_NEAR(c2[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(c2[2], 2.0 / 3.0, 1e-15);
}

TEST(PolynomialSobol, HandWorkedIndices) {
  // y = x1 + x2^2 on [-1, 1]^2: V(x1) = 1/3, V(x2^2) = (2/3)^2 / 5 = 4/45, mean 1/3.
  const Model model = Model::parse("A + B^2", {"A", "B"});
  Vector beta(3);
  beta << 0.0, 1.0, 1.0;
  const auto s = polynomial_sobol_indices(model, beta);
  EXPECT_NEAR(s.mean, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(s.variance, 1.0 / 3.0 + 4.0 / 45.0, 1e-14);
  EXPECT_NEAR(s.first[0].value, 15.0 / 19.0, 1e-14);
  EXPECT_NEAR(s.total[1].value, 4.0 / 19.0, 1e-14);
  EXPECT_NEAR(s.second[0].index.value, 0.0, 1e-14);
}

TEST(Distribution, QuantilesAndMomentsOfEachKind) {
  Distribution n{DistributionKind::normal, 2.0, 0.5, 0, 0};
  EXPECT_NEAR(n.quantile(0.5), 2.0, 1e-14);
  EXPECT_NEAR(n.cdf(n.quantile(0.9)), 0.9, 1e-12);
  Distribution ln{DistributionKind::lognormal, 0.4, 0.02, 0, 0};
  // The lognormal is parametrised by the mean and sd of the variable itself.
  const double sigma2 = std::log1p(0.0025);
  const boost::math::lognormal reference(std::log(0.4) - 0.5 * sigma2, std::sqrt(sigma2));
  EXPECT_NEAR(boost::math::mean(reference), 0.4, 1e-14);
  EXPECT_NEAR(boost::math::standard_deviation(reference), 0.02, 1e-14);
  EXPECT_NEAR(ln.quantile(0.3), boost::math::quantile(reference, 0.3), 1e-14);
  Distribution t{DistributionKind::truncated_normal, 1.0, 1.0, 0.0, 3.0};
  EXPECT_NEAR(t.quantile(0.0), 0.0, 1e-12);
  EXPECT_NEAR(t.quantile(1.0), 3.0, 1e-12);
  EXPECT_NEAR(t.cdf(t.quantile(0.37)), 0.37, 1e-12);
  Distribution sym{DistributionKind::truncated_normal, 1.0, 1.0, 0.0, 2.0};
  EXPECT_NEAR(sym.expected(), 1.0, 1e-14);
  // Var of N(0,1) cut to [-1, 1]: 1 - 2 phi(1) / (2 Phi(1) - 1) = 0.29112.
  EXPECT_NEAR(std::pow(sym.standard_deviation(), 2), 0.291125, 1e-5);
  Distribution u{DistributionKind::uniform, 0, 0, 0.3, 0.5};
  EXPECT_NEAR(u.quantile(0.25), 0.35, 1e-14);
}

TEST(Distribution, ParsesSpecsAndRejectsBadOnes) {
  const auto [name, d] = parse_distribution("W=truncated_normal:0.02:0.001:0.018:0.022");
  EXPECT_EQ(name, "W");
  EXPECT_EQ(d.kind, DistributionKind::truncated_normal);
  EXPECT_DOUBLE_EQ(d.high, 0.022);
  EXPECT_THROW(parse_distribution("W=normal:0.02"), core::InputError);
  EXPECT_THROW(parse_distribution("W=normal:0.02:-1"), core::InputError);
  EXPECT_THROW(parse_distribution("W=gamma:1:2"), core::InputError);
  EXPECT_THROW(parse_distribution("W=lognormal:-1:2"), core::InputError);
  EXPECT_THROW(parse_distribution("normal:1:2"), core::InputError);
}

TEST(Uncertainty, LimitsAndClopperPearsonIntervals) {
  const Limit l = parse_limit("max_angular_acceleration_rad_s2>60.5");
  EXPECT_EQ(l.response, "max_angular_acceleration_rad_s2");
  EXPECT_TRUE(l.above);
  EXPECT_DOUBLE_EQ(l.value, 60.5);
  EXPECT_FALSE(parse_limit("theta_max_deg < 3").above);
  EXPECT_THROW(parse_limit("theta_max_deg"), core::InputError);
  EXPECT_THROW(parse_limit("theta>x"), core::InputError);
  // 0 of 10: the exact upper bound is 1 - (alpha/2)^(1/n) (the rule of three's exact form).
  const auto none = exceedance(std::vector<double>(10, 0.0), {"y", true, 1.0}, 0.95);
  EXPECT_EQ(none.count, 0u);
  EXPECT_NEAR(none.probability.high, 1.0 - std::pow(0.025, 0.1), 1e-10);
  EXPECT_EQ(none.probability.low, 0.0);
  // 5 of 10: the textbook interval (0.187, 0.813).
  std::vector<double> half = {0, 0, 0, 0, 0, 2, 2, 2, 2, 2};
  const auto e = exceedance(half, {"y", true, 1.0}, 0.95);
  EXPECT_NEAR(e.probability.low, 0.187086, 1e-5);
  EXPECT_NEAR(e.probability.high, 0.812914, 1e-5);
}

TEST(SensitivityDesigns, BuiltThroughTheBuilderWithDistributions) {
  DesignSpec spec;
  spec.type = "sensitivity";
  Factor length = coded_factor("L"), mach = coded_factor("M");
  length.low = 0.36;
  length.high = 0.54;
  mach.low = 0.3;
  mach.high = 0.5;
  spec.factors = {length, mach};
  spec.runs = 8;
  spec.second_order = true;
  const Design d = build_design(spec);
  EXPECT_EQ(d.n_runs(), 8u * 6u);
  EXPECT_EQ(d.point_type[16], "AB_1");
  ASSERT_TRUE(detect_saltelli_layout(d.coded).has_value());
  EXPECT_GE(d.natural.col(0).minCoeff(), 0.36);
  EXPECT_LE(d.natural.col(0).maxCoeff(), 0.54);
  spec.type = "quasi_monte_carlo";
  spec.runs = 32;
  spec.distributions = {Distribution{DistributionKind::normal, 0.45, 0.01, 0, 0},
                        Distribution{DistributionKind::uniform, 0, 0, 0.38, 0.42}};
  const Design mc = build_design(spec);
  EXPECT_EQ(mc.n_runs(), 32u);
  EXPECT_NEAR(mc.natural.col(0).mean(), 0.45, 0.005);
  EXPECT_GE(mc.natural.col(1).minCoeff(), 0.38);
  spec.type = "morris";
  spec.runs = 5;
  EXPECT_EQ(build_design(spec).n_runs(), 15u);
  spec.options.randomize = true;
  EXPECT_THROW(build_design(spec), core::InputError);
}

}  // namespace
}  // namespace bfsi::doe
