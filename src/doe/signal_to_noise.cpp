// Taguchi analysis: S/N ratios (Eqs. 21-23), response tables per level, optimal levels and ANOVA on S/N.
#include "doe/signal_to_noise.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {

std::string to_string(SnKind kind) {
  switch (kind) {
    case SnKind::smaller:
      return "smaller";
    case SnKind::larger:
      return "larger";
    case SnKind::nominal:
      return "nominal";
    case SnKind::nominal_variance:
      return "nominal-variance";
    case SnKind::nominal_target:
      return "nominal-target";
  }
  return "smaller";
}

SnKind parse_sn_kind(std::string_view text) {
  if (text == "smaller" || text == "smaller-the-better" || text == "lower") return SnKind::smaller;
  if (text == "larger" || text == "larger-the-better" || text == "higher") return SnKind::larger;
  if (text == "nominal" || text == "nominal-the-best") return SnKind::nominal;
  if (text == "nominal-variance") return SnKind::nominal_variance;
  if (text == "nominal-target") return SnKind::nominal_target;
  throw core::InputError(
      fmt::format("S/N kind '{}': expected smaller, larger, nominal, nominal-variance or "
                  "nominal-target",
                  text));
}

double sn_ratio(SnKind kind, std::span<const double> y, double target) {
  const auto n = static_cast<double>(y.size());
  if (y.empty()) throw core::InputError("an S/N ratio needs at least one response");
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sum = 0.0;
  switch (kind) {
    case SnKind::smaller:
      for (double v : y) sum += v * v;
      if (sum == 0.0) throw core::InputError("smaller-the-better S/N is undefined when every response is 0");
      return -10.0 * std::log10(sum / n);
    case SnKind::larger:
      for (double v : y) {
        if (v == 0.0) throw core::InputError("larger-the-better S/N is undefined for a response of 0");
        sum += 1.0 / (v * v);
      }
      return -10.0 * std::log10(sum / n);
    case SnKind::nominal_target:
      for (double v : y) sum += (v - target) * (v - target);
      if (sum == 0.0) throw core::InputError("nominal-target S/N is undefined when every response equals the target");
      return -10.0 * std::log10(sum / n);
    case SnKind::nominal:
    case SnKind::nominal_variance: {
      if (y.size() < 2) {
        throw core::InputError(
            fmt::format("nominal-the-best S/N needs at least 2 repeats per run (a variance); "
                        "give several response columns or repeated rows"));
      }
      for (double v : y) sum += (v - mean) * (v - mean);
      const double variance = sum / (n - 1.0);
      if (variance == 0.0) throw core::InputError("nominal-the-best S/N is undefined for repeats with zero variance");
      return kind == SnKind::nominal ? 10.0 * std::log10(mean * mean / variance) : -10.0 * std::log10(variance);
    }
  }
  return 0.0;
}

TaguchiResult taguchi_analysis(const Matrix& settings, const std::vector<std::vector<double>>& responses,
                               const std::vector<Factor>& factors, SnKind kind, double target,
                               const std::vector<std::string>& pool) {
  for (const auto& name : pool) {
    const bool known = std::any_of(factors.begin(), factors.end(), [&](const Factor& f) { return f.name == name; });
    if (!known) throw core::InputError(fmt::format("pool: '{}' is not a factor", name));
  }
  const auto k = static_cast<std::size_t>(settings.cols());
  if (factors.size() != k) throw core::LogicError("taguchi_analysis: factors and settings differ");
  if (static_cast<std::size_t>(settings.rows()) != responses.size()) throw core::LogicError("taguchi_analysis: rows");
  // Group identical rows: they are repeats of one run.
  std::map<std::vector<double>, std::vector<double>> runs;
  std::vector<std::vector<double>> order;
  for (Eigen::Index i = 0; i < settings.rows(); ++i) {
    std::vector<double> key(k);
    for (std::size_t j = 0; j < k; ++j) key[j] = settings(i, static_cast<Eigen::Index>(j));
    auto [it, inserted] = runs.try_emplace(key);
    if (inserted) order.push_back(key);
    const auto& r = responses[static_cast<std::size_t>(i)];
    it->second.insert(it->second.end(), r.begin(), r.end());
  }
  TaguchiResult out;
  out.kind = kind;
  out.target = target;
  out.settings.resize(static_cast<Eigen::Index>(order.size()), static_cast<Eigen::Index>(k));
  for (std::size_t r = 0; r < order.size(); ++r) {
    const auto& y = runs[order[r]];
    out.sn.push_back(sn_ratio(kind, y, target));
    out.run_mean.push_back(std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size()));
    for (std::size_t j = 0; j < k; ++j)
      out.settings(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = order[r][j];
  }
  const auto n_runs = static_cast<double>(out.sn.size());
  out.grand_sn = std::accumulate(out.sn.begin(), out.sn.end(), 0.0) / n_runs;
  out.grand_mean = std::accumulate(out.run_mean.begin(), out.run_mean.end(), 0.0) / n_runs;
  double ss_total = 0.0;
  for (double v : out.sn) ss_total += (v - out.grand_sn) * (v - out.grand_sn);
  double ss_factors = 0.0, df_factors = 0.0;
  out.predicted_sn = out.grand_sn;
  out.predicted_mean = out.grand_mean;
  for (std::size_t j = 0; j < k; ++j) {
    LevelTable table;
    table.factor = factors[j].name;
    std::map<double, std::pair<std::vector<double>, std::vector<double>>> by_level;
    for (std::size_t r = 0; r < order.size(); ++r) {
      by_level[order[r][j]].first.push_back(out.sn[r]);
      by_level[order[r][j]].second.push_back(out.run_mean[r]);
    }
    double ss = 0.0;
    for (const auto& [level, values] : by_level) {
      const double m_sn =
          std::accumulate(values.first.begin(), values.first.end(), 0.0) / static_cast<double>(values.first.size());
      const double m_y =
          std::accumulate(values.second.begin(), values.second.end(), 0.0) / static_cast<double>(values.second.size());
      table.levels.push_back(level);
      table.mean_sn.push_back(m_sn);
      table.mean_response.push_back(m_y);
      ss += static_cast<double>(values.first.size()) * (m_sn - out.grand_sn) * (m_sn - out.grand_sn);
    }
    const auto [lo_sn, hi_sn] = std::minmax_element(table.mean_sn.begin(), table.mean_sn.end());
    const auto [lo_y, hi_y] = std::minmax_element(table.mean_response.begin(), table.mean_response.end());
    table.delta_sn = *hi_sn - *lo_sn;
    table.delta_mean = *hi_y - *lo_y;
    table.best_level = static_cast<std::size_t>(hi_sn - table.mean_sn.begin());
    out.optimum.push_back(table.levels[table.best_level]);
    out.predicted_sn += table.mean_sn[table.best_level] - out.grand_sn;
    out.predicted_mean += table.mean_response[table.best_level] - out.grand_mean;
    const double df = static_cast<double>(table.levels.size()) - 1.0;
    out.anova.push_back({table.factor, df, ss, df > 0 ? ss / df : 0.0, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::quiet_NaN()});
    ss_factors += ss;
    df_factors += df;
    out.tables.push_back(std::move(table));
  }
  auto rank = [&](auto member, auto rank_member) {
    std::vector<std::size_t> idx(out.tables.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t a, std::size_t b) { return out.tables[a].*member > out.tables[b].*member; });
    for (std::size_t r = 0; r < idx.size(); ++r) out.tables[idx[r]].*rank_member = static_cast<int>(r + 1);
  };
  rank(&LevelTable::delta_sn, &LevelTable::rank_sn);
  rank(&LevelTable::delta_mean, &LevelTable::rank_mean);
  const double df_total = n_runs - 1.0;
  double df_error = df_total - df_factors, ss_error = std::max(0.0, ss_total - ss_factors);
  std::vector<bool> pooled(out.anova.size(), false);
  for (std::size_t j = 0; j < out.anova.size(); ++j) {
    if (std::find(pool.begin(), pool.end(), out.anova[j].source) == pool.end()) continue;
    pooled[j] = true;
    df_error += out.anova[j].df;
    ss_error += out.anova[j].ss;
    out.anova[j].source += " (pooled)";
  }
  if (df_error > 0) {
    const double ms_error = ss_error / df_error;
    for (std::size_t j = 0; j < out.anova.size(); ++j) {
      auto& row = out.anova[j];
      if (!pooled[j] && ms_error > 0 && row.df > 0) {
        row.f = row.ms / ms_error;
        row.p = f_p_value(row.f, row.df, df_error);
      }
    }
    out.anova.push_back({pool.empty() ? "Error" : "Error (with pooled)", df_error, ss_error, ms_error,
                         std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
  }
  for (std::size_t j = 0; j < out.anova.size(); ++j) {
    // A pooled factor's share is counted in the error row.
    const bool in_error = j < pooled.size() && pooled[j];
    out.percent.push_back(in_error       ? std::numeric_limits<double>::quiet_NaN()
                          : ss_total > 0 ? 100.0 * out.anova[j].ss / ss_total
                                         : 0.0);
  }
  out.anova.push_back({"Total", df_total, ss_total, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
  return out;
}

}  // namespace bfsi::doe
