// Ordinary least squares of a polynomial model: coefficients, ANOVA, R^2 statistics, lack of fit and predictions.
#include "doe/regression.hpp"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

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

// Keeps the columns of x that are not (numerically) linear combinations of the columns kept before
// them, by modified Gram-Schmidt on the columns in order.
std::vector<std::size_t> independent_columns(const Matrix& x) {
  std::vector<std::size_t> kept;
  Matrix basis(x.rows(), x.cols());
  Eigen::Index n_basis = 0;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    Vector v = x.col(c);
    const double norm0 = v.norm();
    if (norm0 == 0.0) continue;
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index b = 0; b < n_basis; ++b) v -= basis.col(b).dot(v) * basis.col(b);
    }
    if (v.norm() > 1e-9 * norm0) {
      basis.col(n_basis++) = v / v.norm();
      kept.push_back(static_cast<std::size_t>(c));
    }
  }
  return kept;
}

// Natural-unit polynomial: expand each coded term x_j = (v_j - c_j) / h_j (or (ln v_j - c_j) / h_j).
std::vector<NaturalCoefficient> to_natural(const Model& model, const Vector& beta, const std::vector<Factor>& factors) {
  const std::size_t k = factors.size();
  std::map<std::vector<int>, double> poly;
  for (std::size_t t = 0; t < model.n_terms(); ++t) {
    std::map<std::vector<int>, double> product{{std::vector<int>(k, 0), beta(static_cast<Eigen::Index>(t))}};
    const auto& powers = model.terms()[t].powers;
    for (std::size_t j = 0; j < k; ++j) {
      const Factor& f = factors[j];
      const bool log = f.coding == Coding::log;
      const double lo = log ? std::log(f.low) : f.low, hi = log ? std::log(f.high) : f.high;
      const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (int p = 0; p < powers[j]; ++p) {
        std::map<std::vector<int>, double> next;
        for (const auto& [mono, coef] : product) {
          auto up = mono;
          ++up[j];
          next[up] += coef / half;
          next[mono] += -coef * centre / half;
        }
        product.swap(next);
      }
    }
    for (const auto& [mono, coef] : product) poly[mono] += coef;
  }
  std::vector<std::pair<std::vector<int>, double>> ordered(poly.begin(), poly.end());
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    int oa = 0, ob = 0;
    for (int p : a.first) oa += p;
    for (int p : b.first) ob += p;
    if (oa != ob) return oa < ob;
    return std::lexicographical_compare(b.first.begin(), b.first.end(), a.first.begin(), a.first.end());
  });
  std::vector<NaturalCoefficient> out;
  for (const auto& [mono, coef] : ordered) {
    std::string name;
    for (std::size_t j = 0; j < k; ++j) {
      if (mono[j] == 0) continue;
      if (!name.empty()) name += "*";
      name += factors[j].coding == Coding::log ? "ln(" + factors[j].name + ")" : factors[j].name;
      if (mono[j] > 1) name += "^" + std::to_string(mono[j]);
    }
    out.push_back({name.empty() ? "1" : name, coef});
  }
  return out;
}

}  // namespace

double t_p_value(double t, double df) {
  if (!(df > 0) || !std::isfinite(t)) return std::isinf(t) && df > 0 ? 0.0 : kNaN;
  const boost::math::students_t dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

double f_p_value(double f, double df1, double df2) {
  if (!(df1 > 0) || !(df2 > 0) || std::isnan(f)) return kNaN;
  if (std::isinf(f)) return 0.0;
  if (f < 0) f = 0;
  const boost::math::fisher_f dist(df1, df2);
  return boost::math::cdf(boost::math::complement(dist, f));
}

double t_quantile(double confidence, double df) {
  if (!(df > 0) || !(confidence > 0 && confidence < 1)) return kNaN;
  const boost::math::students_t dist(df);
  return boost::math::quantile(dist, 0.5 + 0.5 * confidence);
}

const AnovaRow* FitResult::anova_row(const std::string& source) const {
  for (const auto& row : anova) {
    if (row.source == source) return &row;
  }
  return nullptr;
}

const Coefficient* FitResult::coefficient(const std::string& term) const {
  for (const auto& c : coefficients) {
    if (c.term == term) return &c;
  }
  return nullptr;
}

FitResult fit_model(const Model& full_model, const Matrix& coded, const Vector& y, const std::vector<Factor>& factors) {
  const Eigen::Index n = coded.rows();
  if (y.size() != n) throw core::LogicError("fit_model: responses and points differ in number");
  if (!y.allFinite() || !coded.allFinite()) throw core::InputError("the data hold NaN or infinite values");
  if (n < 2) throw core::InputError(fmt::format("a fit needs at least 2 runs, not {}", n));
  const double cells = static_cast<double>(n) * static_cast<double>(full_model.n_terms());
  if (full_model.n_terms() > 5000 || cells > 5e7) {
    throw core::InputError(fmt::format("model '{}' has {} terms for {} runs: too large to fit (use a smaller model)",
                                       full_model.spec(), full_model.n_terms(), n));
  }
  const Matrix x_full = full_model.matrix(coded);
  const auto kept = independent_columns(x_full);
  FitResult fit;
  std::vector<Term> terms;
  const auto names = full_model.term_names();
  for (std::size_t t = 0, next = 0; t < full_model.n_terms(); ++t) {
    if (next < kept.size() && kept[next] == t) {
      terms.push_back(full_model.terms()[t]);
      ++next;
    } else {
      fit.aliased.push_back(names[t]);
    }
  }
  fit.model = Model(terms, full_model.factor_names(), full_model.spec());
  const auto p = static_cast<Eigen::Index>(terms.size());
  Matrix x(n, p);
  for (Eigen::Index c = 0; c < p; ++c)
    x.col(c) = x_full.col(static_cast<Eigen::Index>(kept[static_cast<std::size_t>(c)]));

  const Eigen::HouseholderQR<Matrix> qr(x);
  const Matrix r = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  fit.beta = qr.solve(y);
  const Matrix r_inv = r.triangularView<Eigen::Upper>().solve(Matrix::Identity(p, p));
  fit.cov_unscaled = r_inv * r_inv.transpose();
  const Matrix q = qr.householderQ() * Matrix::Identity(n, p);
  fit.leverage = q.rowwise().squaredNorm();

  fit.n_obs = static_cast<std::size_t>(n);
  fit.y = y;
  fit.coded = coded;
  fit.factors = factors;
  fit.fitted = x * fit.beta;
  fit.residuals = y - fit.fitted;
  fit.mean = y.mean();
  fit.ss_total = (y.array() - fit.mean).square().sum();
  fit.ss_residual = fit.residuals.squaredNorm();
  if (fit.ss_residual <= 1e-20 * fit.ss_total) fit.ss_residual = 0.0;  // an exact (saturated) fit, not round-off
  fit.df_residual = static_cast<double>(n - p);
  const bool has_intercept = !terms.empty() && terms.front().is_intercept();
  const double df_model = static_cast<double>(p) - (has_intercept ? 1.0 : 0.0);
  double ss_model = std::max(0.0, fit.ss_total - fit.ss_residual);
  if (ss_model <= 1e-12 * fit.ss_total) ss_model = 0.0;
  const bool exact = fit.df_residual <= 0 || fit.ss_residual <= 1e-24 * std::max(1.0, fit.ss_total);
  fit.mse = fit.df_residual > 0 ? fit.ss_residual / fit.df_residual : kNaN;
  fit.s = std::sqrt(fit.mse);
  const double mse_for_tests = fit.df_residual > 0 ? fit.mse : kNaN;

  // Coefficients: se from (X'X)^-1; VIF = [(X'X)^-1]_jj * sum (x_ij - mean_j)^2 for non-intercept columns.
  for (Eigen::Index c = 0; c < p; ++c) {
    Coefficient coef;
    coef.term = terms[static_cast<std::size_t>(c)].name(full_model.factor_names());
    coef.estimate = fit.beta(c);
    coef.se = std::sqrt(mse_for_tests * fit.cov_unscaled(c, c));
    coef.t = coef.estimate / coef.se;
    coef.p = t_p_value(coef.t, fit.df_residual);
    const double ss_x = (x.col(c).array() - x.col(c).mean()).square().sum();
    coef.vif = terms[static_cast<std::size_t>(c)].is_intercept() ? kNaN : fit.cov_unscaled(c, c) * ss_x;
    fit.coefficients.push_back(coef);
  }

  // ANOVA: model, each term by its adjusted (type III) sum of squares b^2 / [(X'X)^-1]_jj.
  auto row = [&](std::string source, double df, double ss, bool test) {
    AnovaRow a{std::move(source), df, ss, df > 0 ? ss / df : kNaN, kNaN, kNaN};
    if (test && df > 0 && mse_for_tests > 0) {
      a.f = a.ms / mse_for_tests;
      a.p = f_p_value(a.f, df, fit.df_residual);
    } else if (test && df > 0 && exact && fit.df_residual > 0 && ss > 0) {
      a.f = std::numeric_limits<double>::infinity();
      a.p = 0.0;
    }
    return a;
  };
  fit.anova.push_back(row("Model", df_model, ss_model, true));
  for (Eigen::Index c = 0; c < p; ++c) {
    if (terms[static_cast<std::size_t>(c)].is_intercept()) continue;
    const double ss = fit.beta(c) * fit.beta(c) / fit.cov_unscaled(c, c);
    fit.anova.push_back(row(fit.coefficients[static_cast<std::size_t>(c)].term, 1.0, ss, true));
  }
  fit.anova.push_back(row("Residual", fit.df_residual, fit.ss_residual, false));

  // Lack of fit against pure error from runs at identical settings.
  std::map<std::vector<long long>, std::vector<Eigen::Index>> groups;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<long long> key;
    for (Eigen::Index j = 0; j < coded.cols(); ++j) key.push_back(std::llround(coded(i, j) * 1e9));
    groups[key].push_back(i);
  }
  for (const auto& [key, members] : groups) {
    double mean = 0;
    for (auto i : members) mean += y(i);
    mean /= static_cast<double>(members.size());
    for (auto i : members) fit.ss_pure_error += (y(i) - mean) * (y(i) - mean);
  }
  fit.df_pure_error = static_cast<double>(n) - static_cast<double>(groups.size());
  const double df_lof = static_cast<double>(groups.size()) - static_cast<double>(p);
  if (fit.df_pure_error > 0 && df_lof > 0) {
    const double ss_lof = std::max(0.0, fit.ss_residual - fit.ss_pure_error);
    AnovaRow lof{"Lack of fit", df_lof, ss_lof, ss_lof / df_lof, kNaN, kNaN};
    const double ms_pe = fit.ss_pure_error / fit.df_pure_error;
    if (ms_pe > 0) {
      lof.f = lof.ms / ms_pe;
      lof.p = f_p_value(lof.f, df_lof, fit.df_pure_error);
    }
    fit.anova.push_back(lof);
    fit.anova.push_back({"Pure error", fit.df_pure_error, fit.ss_pure_error, ms_pe, kNaN, kNaN});
  }
  fit.anova.push_back({"Total", static_cast<double>(n) - 1.0, fit.ss_total, kNaN, kNaN, kNaN});

  // Curvature (Montgomery, Sec. 6.8): two-level factorial points plus centre points, no squares in the model.
  bool has_square = false;
  for (const auto& t : terms) {
    for (int pw : t.powers) has_square = has_square || pw > 1;
  }
  std::vector<Eigen::Index> centre, corner;
  bool two_level = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double max_abs = coded.row(i).cwiseAbs().maxCoeff();
    if (max_abs < 1e-9) {
      centre.push_back(i);
    } else if ((coded.row(i).cwiseAbs().array() - 1.0).abs().maxCoeff() < 1e-9) {
      corner.push_back(i);
    } else {
      two_level = false;
    }
  }
  if (!has_square && two_level && !centre.empty() && !corner.empty()) {
    CurvatureTest c;
    for (auto i : corner) c.mean_factorial += y(i);
    for (auto i : centre) c.mean_center += y(i);
    c.mean_factorial /= static_cast<double>(corner.size());
    c.mean_center /= static_cast<double>(centre.size());
    const double nf = static_cast<double>(corner.size()), nc = static_cast<double>(centre.size());
    c.ss = nf * nc * std::pow(c.mean_factorial - c.mean_center, 2) / (nf + nc);
    c.f = kNaN;
    c.p = kNaN;
    if (fit.df_pure_error > 0 && fit.ss_pure_error > 0) {
      c.f = c.ss / (fit.ss_pure_error / fit.df_pure_error);
      c.p = f_p_value(c.f, 1.0, fit.df_pure_error);
    }
    fit.curvature = c;
  }

  // R^2, adjusted R^2 and predicted R^2 from PRESS = sum (e_i / (1 - h_ii))^2.
  fit.r2 = fit.ss_total > 0 ? ss_model / fit.ss_total : kNaN;
  fit.adj_r2 =
      fit.df_residual > 0 && fit.ss_total > 0 ? 1.0 - fit.mse / (fit.ss_total / (static_cast<double>(n) - 1.0)) : kNaN;
  fit.press = 0.0;
  bool press_defined = fit.df_residual > 0;
  for (Eigen::Index i = 0; i < n && press_defined; ++i) {
    if (1.0 - fit.leverage(i) < 1e-10) {
      press_defined = false;
    } else {
      fit.press += std::pow(fit.residuals(i) / (1.0 - fit.leverage(i)), 2);
    }
  }
  if (!press_defined) fit.press = kNaN;
  fit.pred_r2 = press_defined && fit.ss_total > 0 ? 1.0 - fit.press / fit.ss_total : kNaN;
  fit.standardized_residuals.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double denominator = fit.s * std::sqrt(std::max(0.0, 1.0 - fit.leverage(i)));
    fit.standardized_residuals(i) = denominator > 0 ? fit.residuals(i) / denominator : kNaN;
  }

  bool ranged = factors.size() == static_cast<std::size_t>(coded.cols());
  for (const auto& f : factors) ranged = ranged && f.has_range();
  if (ranged) fit.natural = to_natural(fit.model, fit.beta, factors);
  return fit;
}

Prediction predict(const FitResult& fit, const Vector& coded_point, double confidence) {
  if (coded_point.size() != static_cast<Eigen::Index>(fit.model.factor_names().size())) {
    throw core::InputError(
        fmt::format("a point needs {} factor values, not {}", fit.model.factor_names().size(), coded_point.size()));
  }
  const Vector row = fit.model.row(coded_point);
  Prediction out;
  out.value = row.dot(fit.beta);
  const double quad = row.dot(fit.cov_unscaled * row);
  out.se_fit = std::sqrt(fit.mse * quad);
  const double t = t_quantile(confidence, fit.df_residual);
  const double half_ci = t * out.se_fit, half_pi = t * std::sqrt(fit.mse * (1.0 + quad));
  out.ci_low = out.value - half_ci;
  out.ci_high = out.value + half_ci;
  out.pi_low = out.value - half_pi;
  out.pi_high = out.value + half_pi;
  return out;
}

}  // namespace bfsi::doe
