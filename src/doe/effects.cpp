// Effects of two-level designs, percent contributions, and Lenth's method for unreplicated (saturated) designs.
#include "doe/effects.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::doe {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size();
  return m % 2 ? values[m / 2] : 0.5 * (values[m / 2 - 1] + values[m / 2]);
}

}  // namespace

LenthResult lenth(std::span<const double> effects, double alpha) {
  if (effects.size() < 2) throw core::InputError("Lenth's method needs at least 2 effects");
  if (!(alpha > 0 && alpha < 1)) throw core::InputError(fmt::format("alpha = {}: must be in (0, 1)", alpha));
  std::vector<double> magnitudes;
  for (double e : effects) magnitudes.push_back(std::abs(e));
  LenthResult out;
  out.alpha = alpha;
  out.s0 = 1.5 * median(magnitudes);
  std::vector<double> trimmed;
  for (double a : magnitudes) {
    if (a < 2.5 * out.s0) trimmed.push_back(a);
  }
  out.pse = trimmed.empty() ? out.s0 : 1.5 * median(trimmed);
  const auto m = static_cast<double>(effects.size());
  out.df = m / 3.0;
  const boost::math::students_t dist(out.df);
  out.t = boost::math::quantile(dist, 1.0 - alpha / 2.0);
  out.me = out.t * out.pse;
  const double gamma = 0.5 * (1.0 + std::pow(1.0 - alpha, 1.0 / m));
  out.t_simultaneous = boost::math::quantile(dist, gamma);
  out.sme = out.t_simultaneous * out.pse;
  return out;
}

bool is_two_level(const Matrix& coded) {
  if (coded.rows() == 0) return false;
  bool any_corner = false;
  for (Eigen::Index i = 0; i < coded.rows(); ++i) {
    const bool centre = coded.row(i).cwiseAbs().maxCoeff() < 1e-9;
    if (centre) continue;
    any_corner = true;
    for (Eigen::Index j = 0; j < coded.cols(); ++j) {
      if (std::abs(std::abs(coded(i, j)) - 1.0) > 1e-9) return false;
    }
  }
  return any_corner;
}

std::vector<Effect> two_level_effects(const FitResult& fit, double alpha, std::optional<LenthResult>& lenth_out) {
  std::vector<Effect> effects;
  for (const auto& c : fit.coefficients) {
    if (c.term == "1") continue;
    Effect e;
    e.term = c.term;
    e.coefficient = c.estimate;
    e.effect = 2.0 * c.estimate;
    const AnovaRow* row = fit.anova_row(c.term);
    e.ss = row ? row->ss : 0.0;
    e.percent = fit.ss_total > 0 ? 100.0 * e.ss / fit.ss_total : 0.0;
    e.standardized = c.t;
    e.p = c.p;
    effects.push_back(e);
  }
  lenth_out.reset();
  if (fit.df_residual <= 0 && effects.size() >= 2) {
    std::vector<double> values;
    for (const auto& e : effects) values.push_back(e.effect);
    lenth_out = lenth(values, alpha);
    const boost::math::students_t dist(lenth_out->df);
    for (auto& e : effects) {
      e.standardized = lenth_out->pse > 0 ? e.effect / lenth_out->pse : std::numeric_limits<double>::quiet_NaN();
      e.p = std::isfinite(e.standardized)
                ? 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(e.standardized)))
                : std::numeric_limits<double>::quiet_NaN();
    }
  }
  for (auto& e : effects) e.significant = std::isfinite(e.p) && e.p < alpha;
  return effects;
}

std::vector<Contribution> contributions(const FitResult& fit) {
  std::vector<Contribution> out;
  for (const auto& row : fit.anova) {
    if (row.source == "Model" || row.source == "Total" || row.source == "Lack of fit" || row.source == "Pure error")
      continue;
    if (row.source == "Residual" && row.df <= 0) continue;
    out.push_back({row.source, row.ss, fit.ss_total > 0 ? 100.0 * row.ss / fit.ss_total : 0.0});
  }
  return out;
}

}  // namespace bfsi::doe
