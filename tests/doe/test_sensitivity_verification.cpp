// Verification of the Sobol' indices, the analytic indices of a polynomial and the exceedance probability against
// closed forms: Ishigami, Sobol's g-function, additive and purely interacting functions, a linear normal response.
#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "doe/polynomial_sobol.hpp"
#include "doe/sobol_indices.hpp"
#include "doe/uncertainty.hpp"

namespace bfsi::doe {
namespace {

constexpr double pi = std::numbers::pi;

// Indices of f over U(0,1)^k from a Saltelli sample of N base points.
template <class F>
SobolIndices indices_of(F f, std::size_t k, std::size_t n_base, bool second_order, std::size_t bootstrap = 300) {
  const SaltelliLayout layout{n_base, k, second_order};
  const Matrix unit = saltelli_sample(layout, 2024);
  Vector y(unit.rows());
  for (Eigen::Index i = 0; i < unit.rows(); ++i) y(i) = f(unit.row(i));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < k; ++i) names.push_back("x" + std::to_string(i + 1));
  return sobol_indices(layout, y, names, {bootstrap, 0.95, 11});
}

// The estimate holds the analytic value in its bootstrap interval and is within `tolerance` of it.
void expect_index(const Estimate& e, double analytic, double tolerance, const std::string& what) {
  EXPECT_NEAR(e.value, analytic, tolerance) << what;
  EXPECT_LE(e.low - 1e-12, analytic) << what << " interval [" << e.low << ", " << e.high << "]";
  EXPECT_GE(e.high + 1e-12, analytic) << what << " interval [" << e.low << ", " << e.high << "]";
}

TEST(SobolVerification, IshigamiFunction) {
  // f = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i ~ U(-pi, pi), a = 7, b = 0.1 (Ishigami & Homma 1990):
  // V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V13 = 8 b^2 pi^8 / 225, V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2.
  const double a = 7.0, b = 0.1;
  const double v1 = 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2), v2 = a * a / 8.0;
  const double v13 = 8.0 * b * b * std::pow(pi, 8) / 225.0;
  const double v = a * a / 8.0 + b * std::pow(pi, 4) / 5.0 + b * b * std::pow(pi, 8) / 18.0 + 0.5;
  // The published values the issue quotes, to four digits.
  EXPECT_NEAR(v1 / v, 0.3139, 5e-5);
  EXPECT_NEAR(v2 / v, 0.4424, 5e-5);
  EXPECT_NEAR((v1 + v13) / v, 0.5576, 5e-5);
  EXPECT_NEAR(v13 / v, 0.2437, 5e-5);

  // N = 2^14 base points, with second order: 8 N = 131072 evaluations.
  const auto s = indices_of(
      [&](const auto& u) {
        const double x1 = pi * (2 * u(0) - 1), x2 = pi * (2 * u(1) - 1), x3 = pi * (2 * u(2) - 1);
        return std::sin(x1) + a * std::pow(std::sin(x2), 2) + b * std::pow(x3, 4) * std::sin(x1);
      },
      3, 1 << 14, true);
  expect_index(s.first[0], v1 / v, 0.01, "S1");
  expect_index(s.first[1], v2 / v, 0.01, "S2");
  expect_index(s.first[2], 0.0, 0.01, "S3");
  expect_index(s.total[0], (v1 + v13) / v, 0.01, "ST1");
  expect_index(s.total[1], v2 / v, 0.01, "ST2");
  expect_index(s.total[2], v13 / v, 0.01, "ST3");
  ASSERT_EQ(s.second.size(), 3u);
  expect_index(s.second[0].index, 0.0, 0.02, "S12");
  expect_index(s.second[1].index, v13 / v, 0.02, "S13");
  expect_index(s.second[2].index, 0.0, 0.02, "S23");
  EXPECT_NEAR(s.variance, v, 0.01 * v);
  for (std::size_t i = 0; i < 3; ++i) {
    std::printf("Ishigami N = %zu: S%zu = %.4f [%.4f, %.4f], ST%zu = %.4f [%.4f, %.4f]\n", s.n_base, i + 1,
                s.first[i].value, s.first[i].low, s.first[i].high, i + 1, s.total[i].value, s.total[i].low,
                s.total[i].high);
  }
  std::printf("Ishigami S13 = %.4f [%.4f, %.4f]\n", s.second[1].index.value, s.second[1].index.low,
              s.second[1].index.high);
}

TEST(SobolVerification, SobolGFunction) {
  // g = prod (|4 x_i - 2| + a_i) / (1 + a_i): V_i = 1 / (3 (1 + a_i)^2), V = prod (1 + V_i) - 1,
  // S_i = V_i / V, S_Ti = V_i prod_{j != i} (1 + V_j) / V (Saltelli et al. 2010, Sec. 4).
  const std::vector<double> coefficient = {0.0, 1.0, 4.5, 9.0, 99.0, 99.0};
  const std::size_t k = coefficient.size();
  std::vector<double> vi(k);
  double product = 1.0;
  for (std::size_t i = 0; i < k; ++i) {
    vi[i] = 1.0 / (3.0 * std::pow(1.0 + coefficient[i], 2));
    product *= 1.0 + vi[i];
  }
  const double v = product - 1.0;
  const auto s = indices_of(
      [&](const auto& u) {
        double g = 1.0;
        for (std::size_t i = 0; i < k; ++i)
          g *= (std::abs(4.0 * u(static_cast<Eigen::Index>(i)) - 2.0) + coefficient[i]) / (1.0 + coefficient[i]);
        return g;
      },
      k, 1 << 13, false);
  for (std::size_t i = 0; i < k; ++i) {
    expect_index(s.first[i], vi[i] / v, 0.01, "S" + std::to_string(i + 1));
    expect_index(s.total[i], vi[i] * product / (1.0 + vi[i]) / v, 0.01, "ST" + std::to_string(i + 1));
  }
}

TEST(SobolVerification, AdditiveFunctionHasEqualFirstAndTotal) {
  // f = x1 + 2 x2 (x3 inert) on U(0,1)^3: V_i = c_i^2 / 12, S_i = S_Ti = c_i^2 / sum c^2 = 1/5, 4/5, 0.
  const auto s = indices_of([](const auto& u) { return u(0) + 2.0 * u(1); }, 3, 1 << 12, true);
  const double expected[3] = {0.2, 0.8, 0.0};
  for (int i = 0; i < 3; ++i) {
    expect_index(s.first[static_cast<std::size_t>(i)], expected[i], 0.01, "S");
    expect_index(s.total[static_cast<std::size_t>(i)], expected[i], 0.01, "ST");
  }
  for (const auto& p : s.second) expect_index(p.index, 0.0, 0.01, "S_ij");
}

TEST(SobolVerification, PurelyInteractingFunctionSeparatesFirstAndTotal) {
  // f = (x1 - 1/2)(x2 - 1/2) on U(0,1)^3: no main effect, all variance in the pair: S1 = S2 = 0, ST1 = ST2 = 1,
  // S12 = 1; x3 inert.
  const auto s = indices_of([](const auto& u) { return (u(0) - 0.5) * (u(1) - 0.5); }, 3, 1 << 12, true);
  expect_index(s.first[0], 0.0, 0.01, "S1");
  expect_index(s.first[1], 0.0, 0.01, "S2");
  expect_index(s.total[0], 1.0, 0.01, "ST1");
  expect_index(s.total[1], 1.0, 0.01, "ST2");
  expect_index(s.total[2], 0.0, 0.01, "ST3");
  expect_index(s.second[0].index, 1.0, 0.02, "S12");
}

TEST(SobolVerification, QuadraticSurrogateAnalyticEqualsSampled) {
  // A quadratic in three coded factors: the exact indices from the Legendre expansion of its coefficients
  // lie inside the bootstrap intervals of the indices sampled from the same polynomial.
  const Model model = Model::parse("quadratic", {"L", "W", "CG"});
  Vector beta(static_cast<Eigen::Index>(model.n_terms()));
  for (std::size_t t = 0; t < model.n_terms(); ++t) beta(static_cast<Eigen::Index>(t)) = 0.0;
  const std::pair<const char*, double> coefficients[] = {{"1", 11.5},   {"L", 3.2},    {"W", -1.7},    {"CG", 2.8},
                                                         {"L:W", -0.5}, {"L:CG", 1.5}, {"W:CG", -0.8}, {"L^2", 0.9},
                                                         {"W^2", -0.4}, {"CG^2", 1.2}};
  for (const auto& [term, value] : coefficients) {
    ASSERT_LT(model.find(term), model.n_terms()) << term;
    beta(static_cast<Eigen::Index>(model.find(term))) = value;
  }
  const auto exact = polynomial_sobol_indices(model, beta);
  const auto sampled = sampled_polynomial_indices(model, beta, 1 << 13, true, {500, 0.95, 5});
  for (std::size_t i = 0; i < 3; ++i) {
    expect_index(sampled.first[i], exact.first[i].value, 0.01, "S of " + exact.factors[i]);
    expect_index(sampled.total[i], exact.total[i].value, 0.01, "ST of " + exact.factors[i]);
  }
  for (std::size_t p = 0; p < exact.second.size(); ++p)
    expect_index(sampled.second[p].index, exact.second[p].index.value, 0.01, "S_ij");
  // The closed form itself: V_L = 3.2^2/3 + (2/3 0.9)^2/5, V_{L,W} = 0.5^2/9.
  EXPECT_NEAR(exact.first[0].value * exact.variance, 3.2 * 3.2 / 3.0 + std::pow(0.6, 2) / 5.0, 1e-12);
  EXPECT_NEAR(exact.second[0].index.value * exact.variance, 0.25 / 9.0, 1e-12);
}

TEST(UncertaintyVerification, ExceedanceOfALinearFunctionOfNormalFactors) {
  // y = 2 + 3 x1 - x2, x1 ~ N(0.5, 0.1), x2 ~ N(1, 0.2): y ~ N(2.5, sqrt(0.09 + 0.04)),
  // P(y > 3) = 1 - Phi(0.5 / 0.36056) = 0.08276.
  const std::vector<Distribution> d = {{DistributionKind::normal, 0.5, 0.1, 0, 0},
                                       {DistributionKind::normal, 1.0, 0.2, 0, 0}};
  const double sd = std::sqrt(0.13);
  const double exact = boost::math::cdf(boost::math::complement(boost::math::normal(2.5, sd), 3.0));
  EXPECT_NEAR(exact, 0.08276, 1e-5);
  for (SamplingMethod method : {SamplingMethod::monte_carlo, SamplingMethod::quasi_monte_carlo}) {
    const Matrix x = to_natural(unit_sample(20000, 2, method, 42), d);
    const Vector y = (2.0 + 3.0 * x.col(0).array() - x.col(1).array()).matrix();
    const std::vector<double> values(y.data(), y.data() + y.size());
    const auto s = summarize("y", values, {parse_limit("y>3")}, 0.95);
    ASSERT_EQ(s.exceedances.size(), 1u);
    const auto& p = s.exceedances[0].probability;
    EXPECT_LE(p.low, exact) << to_string(method);
    EXPECT_GE(p.high, exact) << to_string(method);
    EXPECT_NEAR(p.value, exact, 0.006) << to_string(method);
    EXPECT_LE(s.mean_interval.low, 2.5);
    EXPECT_GE(s.mean_interval.high, 2.5);
    EXPECT_NEAR(s.sd, sd, 0.01 * sd);
    EXPECT_NEAR(s.quantiles[5].second, boost::math::quantile(boost::math::normal(2.5, sd), 0.95), 0.01);
  }
}

}  // namespace
}  // namespace bfsi::doe
