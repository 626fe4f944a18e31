// General linear model of categorical factors (main effects, sum-to-zero coding).
#include "doe/general_linear_model.hpp"

#include <fmt/format.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"

namespace bfsi::doe {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> levels_of(const Vector& column) {
  std::vector<double> levels(column.data(), column.data() + column.size());
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }),
               levels.end());
  return levels;
}

std::size_t index_of(const std::vector<double>& levels, double value) {
  std::size_t best = 0;
  for (std::size_t l = 1; l < levels.size(); ++l) {
    if (std::abs(levels[l] - value) < std::abs(levels[best] - value)) best = l;
  }
  return best;
}

/// Residual sum of squares of the least-squares fit of y on the columns of x (QR with pivoting).
double residual_ss(const Matrix& x, const Vector& y, Vector* beta = nullptr) {
  const Eigen::ColPivHouseholderQR<Matrix> qr(x);
  const Vector b = qr.solve(y);
  if (beta != nullptr) *beta = b;
  return (y - x * b).squaredNorm();
}

}  // namespace

GeneralLinearModel fit_general_linear_model(const Matrix& settings, const Vector& y,
                                            const std::vector<std::string>& names) {
  const Eigen::Index n = y.size();
  const auto k = static_cast<std::size_t>(settings.cols());
  if (names.size() != k) throw core::LogicError("fit_general_linear_model: one name per factor column");
  GeneralLinearModel glm;
  glm.n_obs = static_cast<std::size_t>(n);
  // Model matrix: intercept, then L_j - 1 effect-coded columns per factor.
  std::vector<std::vector<std::size_t>> index(k, std::vector<std::size_t>(static_cast<std::size_t>(n)));
  std::vector<Eigen::Index> first(k);
  Eigen::Index p = 1;
  for (std::size_t j = 0; j < k; ++j) {
    CategoricalFactor f;
    f.name = names[j];
    f.levels = levels_of(settings.col(static_cast<Eigen::Index>(j)));
    if (f.levels.size() < 2) {
      throw core::InputError(
          fmt::format("categorical factor '{}' has a single level: it cannot explain anything", f.name));
    }
    f.counts.assign(f.levels.size(), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      index[j][static_cast<std::size_t>(i)] = index_of(f.levels, settings(i, static_cast<Eigen::Index>(j)));
      ++f.counts[index[j][static_cast<std::size_t>(i)]];
    }
    first[j] = p;
    p += static_cast<Eigen::Index>(f.levels.size()) - 1;
    glm.factors.push_back(std::move(f));
  }
  if (n <= p) {
    throw core::InputError(
        fmt::format("general linear model: {} observations for {} parameters: no residual left; "
                    "add repeats or use fewer factors",
                    n, p));
  }
  Matrix x = Matrix::Zero(n, p);
  x.col(0).setOnes();
  for (std::size_t j = 0; j < k; ++j) {
    const auto last = glm.factors[j].levels.size() - 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::size_t l = index[j][static_cast<std::size_t>(i)];
      if (l == last) {
        x.block(i, first[j], 1, static_cast<Eigen::Index>(last)).setConstant(-1.0);
      } else {
        x(i, first[j] + static_cast<Eigen::Index>(l)) = 1.0;
      }
    }
  }
  Vector beta;
  const double sse = residual_ss(x, y, &beta);
  const Eigen::ColPivHouseholderQR<Matrix> rank_check(x);
  const double df_residual = static_cast<double>(n - rank_check.rank());
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  glm.grand_mean = beta(0);
  glm.df_residual = df_residual;
  const double mse = df_residual > 0 ? sse / df_residual : kNaN;
  for (std::size_t j = 0; j < k; ++j) {
    CategoricalFactor& f = glm.factors[j];
    const auto m = static_cast<Eigen::Index>(f.levels.size()) - 1;
    double sum = 0.0;
    for (Eigen::Index l = 0; l < m; ++l) {
      f.effects.push_back(beta(first[j] + l));
      sum += beta(first[j] + l);
    }
    f.effects.push_back(-sum);
    for (const double e : f.effects) f.fitted_means.push_back(glm.grand_mean + e);
    // Type III: the residual SS without this factor's columns, minus the full model's.
    Matrix reduced(n, p - m);
    reduced << x.leftCols(first[j]), x.rightCols(p - first[j] - m);
    const double ss = residual_ss(reduced, y) - sse;
    const double df = static_cast<double>(m);
    const double ms = ss / df;
    const double f_value = df_residual > 0 ? ms / mse : kNaN;
    glm.anova.push_back({f.name, df, ss, ms, f_value, f_p_value(f_value, df, df_residual)});
  }
  glm.anova.push_back({"Residual", df_residual, sse, mse, kNaN, kNaN});
  // Pure error: the spread of observations at identical settings of every factor.
  std::map<std::vector<std::size_t>, std::vector<Eigen::Index>> groups;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<std::size_t> key;
    for (std::size_t j = 0; j < k; ++j) key.push_back(index[j][static_cast<std::size_t>(i)]);
    groups[key].push_back(i);
  }
  double ss_pe = 0.0;
  for (const auto& [key, members] : groups) {
    double group_mean = 0.0;
    for (const auto i : members) group_mean += y(i);
    group_mean /= static_cast<double>(members.size());
    for (const auto i : members) ss_pe += (y(i) - group_mean) * (y(i) - group_mean);
  }
  const double df_pe = static_cast<double>(n) - static_cast<double>(groups.size());
  const double df_lof = df_residual - df_pe;
  if (df_pe > 0 && df_lof > 0) {
    const double ss_lof = std::max(0.0, sse - ss_pe);
    const double ms_lof = ss_lof / df_lof, ms_pe = ss_pe / df_pe;
    const double f_lof = ms_pe > 0 ? ms_lof / ms_pe : kNaN;
    glm.anova.push_back({"Lack of fit", df_lof, ss_lof, ms_lof, f_lof, f_p_value(f_lof, df_lof, df_pe)});
    glm.anova.push_back({"Pure error", df_pe, ss_pe, ms_pe, kNaN, kNaN});
  }
  glm.anova.push_back({"Total", static_cast<double>(n - 1), sst, kNaN, kNaN, kNaN});
  glm.r2 = sst > 0 ? 1.0 - sse / sst : kNaN;
  glm.adj_r2 = sst > 0 && df_residual > 0 ? 1.0 - mse / (sst / static_cast<double>(n - 1)) : kNaN;
  glm.s = std::sqrt(mse);
  return glm;
}

}  // namespace bfsi::doe
