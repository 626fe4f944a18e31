// Sensitivity and uncertainty analysis of a table of runs (a campaign's results or a sampled surrogate): Sobol'
// indices of a Saltelli sample, Morris effects of a Morris design, statistics and exceedance of any sample; JSON
// and text output.
#include "doe/sensitivity_analysis.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/text_table.hpp"

namespace bfsi::doe {
namespace {

std::vector<double> rows_of(const Vector& y, std::size_t from, std::size_t count) {
  std::vector<double> out;
  for (std::size_t r = from; r < from + count; ++r) out.push_back(y(static_cast<Eigen::Index>(r)));
  return out;
}

std::string interval(const Estimate& e) {
  return e.low == e.high ? "" : fmt::format("[{}, {}]", cell(e.low, 3), cell(e.high, 3));
}

bool inside(const Estimate& sampled, double value) {
  return sampled.low - 1e-12 <= value && value <= sampled.high + 1e-12;
}

}  // namespace

SensitivityMethod parse_sensitivity_method(const std::string& text) {
  if (text == "auto") return SensitivityMethod::automatic;
  if (text == "sobol") return SensitivityMethod::sobol;
  if (text == "morris") return SensitivityMethod::morris;
  if (text == "uncertainty") return SensitivityMethod::uncertainty;
  throw core::InputError(fmt::format("unknown method '{}': auto, sobol, morris or uncertainty", text));
}

SensitivityResult analyze_sensitivity(const Matrix& coded, const Vector& y, const std::vector<std::string>& factors,
                                      const std::string& response, SensitivityMethod method,
                                      const SobolOptions& options, const std::vector<Limit>& limits) {
  SensitivityResult result;
  result.response = response;
  const auto layout = detect_saltelli_layout(coded);
  if (method == SensitivityMethod::sobol && !layout) {
    throw core::InputError(
        fmt::format("{} runs over {} factors are not a Saltelli sample (design 'sensitivity'): "
                    "N (k + 2) or N (2k + 2) runs with the A, B, AB_i blocks",
                    coded.rows(), coded.cols()));
  }
  if ((method == SensitivityMethod::automatic || method == SensitivityMethod::sobol) && layout) {
    result.sobol = sobol_indices(*layout, y, factors, options);
    result.values = rows_of(y, 0, 2 * layout->n_base);
  } else if (method == SensitivityMethod::morris ||
             (method == SensitivityMethod::automatic && coded.rows() % (coded.cols() + 1) == 0 && [&] {
               try {
                 detect_morris_scheme(coded);
                 return true;
               } catch (const core::InputError&) {
                 return false;
               }
             }())) {
    result.morris = morris_effects(((coded.array() + 1.0) * 0.5).matrix(), y, factors, options);
    return result;
  } else {
    result.values = rows_of(y, 0, static_cast<std::size_t>(y.size()));
  }
  result.uncertainty = summarize(response, result.values, limits, options.confidence);
  return result;
}

io::CsvTable design_runs(const io::CsvTable& table) {
  if (!table.has_column("kind")) return table;
  const std::size_t kind = table.column("kind");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < table.n_rows(); ++r) {
    if (table.cell(r, kind) != "design") continue;
    std::vector<std::string> row;
    for (std::size_t c = 0; c < table.n_columns(); ++c) row.push_back(table.cell(r, c));
    rows.push_back(std::move(row));
  }
  return io::CsvTable(table.header(), std::move(rows), table.source());
}

RunTable read_run_table(const io::CsvTable& table) {
  RunTable out;
  for (const auto& name : table.header()) {
    if (name.size() > 6 && name.ends_with("_coded") && table.has_column(name.substr(0, name.size() - 6)))
      out.factors.push_back(name.substr(0, name.size() - 6));
  }
  if (out.factors.empty())
    throw core::InputError(
        fmt::format("{}: no factor columns (NAME with NAME_coded, as a design or campaign writes)", table.source()));
  out.coded.resize(static_cast<Eigen::Index>(table.n_rows()), static_cast<Eigen::Index>(out.factors.size()));
  for (std::size_t j = 0; j < out.factors.size(); ++j) {
    const auto values = table.numbers(out.factors[j] + "_coded");
    for (std::size_t i = 0; i < values.size(); ++i)
      out.coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = values[i];
  }
  return out;
}

Vector response_column(const io::CsvTable& table, const std::string& name) {
  if (!table.has_column(name)) {
    const auto guess = core::closest_match(name, table.header());
    throw core::InputError(fmt::format("{}: no column '{}'{}", table.source(), name, core::did_you_mean(guess)));
  }
  const std::size_t c = table.column(name);
  Vector y(static_cast<Eigen::Index>(table.n_rows()));
  for (std::size_t r = 0; r < table.n_rows(); ++r) {
    const std::string t = core::trim(table.cell(r, c));
    double value = std::nan("");
    if (!(t.empty() || t == "nan" || t == "NA")) {
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
      if (ec != std::errc() || end != t.data() + t.size())
        throw core::InputError(
            fmt::format("{}: row {}: column '{}': '{}' is not a number", table.source(), r + 2, name, t));
    }
    y(static_cast<Eigen::Index>(r)) = value;
  }
  return y;
}

nlohmann::json to_json(const SobolIndices& s) {
  nlohmann::json doc = {{"method", "sobol"},          {"n_base", s.n_base},      {"n_used", s.n_used},
                        {"n_runs", s.n_runs},         {"mean", s.mean},          {"variance", s.variance},
                        {"confidence", s.confidence}, {"bootstrap", s.bootstrap}};
  doc["indices"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.factors.size(); ++i) {
    doc["indices"].push_back({{"factor", s.factors[i]},
                              {"S1", s.first[i].value},
                              {"S1_interval", {s.first[i].low, s.first[i].high}},
                              {"ST", s.total[i].value},
                              {"ST_interval", {s.total[i].low, s.total[i].high}}});
  }
  doc["second_order"] = nlohmann::json::array();
  for (const auto& p : s.second) {
    doc["second_order"].push_back({{"factors", {s.factors[p.i], s.factors[p.j]}},
                                   {"S2", p.index.value},
                                   {"interval", {p.index.low, p.index.high}}});
  }
  return doc;
}

nlohmann::json to_json(const MorrisResult& r) {
  nlohmann::json doc = {{"method", "morris"},
                        {"scheme", to_string(r.scheme)},
                        {"repetitions", r.repetitions},
                        {"n_runs", r.n_runs},
                        {"confidence", r.confidence}};
  doc["effects"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.factors.size(); ++i) {
    const auto& e = r.effects[i];
    doc["effects"].push_back({{"factor", r.factors[i]},
                              {"mu", e.mu},
                              {"mu_star", e.mu_star.value},
                              {"mu_star_interval", {e.mu_star.low, e.mu_star.high}},
                              {"sigma", e.sigma},
                              {"n", e.n}});
  }
  return doc;
}

nlohmann::json to_json(const UncertaintySummary& s) {
  nlohmann::json doc = {{"n", s.n},       {"n_failed", s.n_failed},
                        {"mean", s.mean}, {"mean_interval", {s.mean_interval.low, s.mean_interval.high}},
                        {"sd", s.sd},     {"min", s.min},
                        {"max", s.max},   {"confidence", s.confidence}};
  doc["quantiles"] = nlohmann::json::array();
  for (const auto& [p, v] : s.quantiles) doc["quantiles"].push_back({{"p", p}, {"value", v}});
  doc["exceedances"] = nlohmann::json::array();
  for (const auto& e : s.exceedances) {
    doc["exceedances"].push_back({{"limit", e.limit.text()},
                                  {"count", e.count},
                                  {"n", e.n},
                                  {"probability", e.probability.value},
                                  {"interval", {e.probability.low, e.probability.high}}});
  }
  return doc;
}

nlohmann::json to_json(const SensitivityResult& r) {
  return {{"response", r.response},
          {"sobol", r.sobol ? to_json(*r.sobol) : nlohmann::json(nullptr)},
          {"morris", r.morris ? to_json(*r.morris) : nlohmann::json(nullptr)},
          {"uncertainty", r.uncertainty ? to_json(*r.uncertainty) : nlohmann::json(nullptr)}};
}

std::string to_text(const SobolIndices& s) {
  std::string text = fmt::format(
      "Sobol' indices: N = {} base points ({} used), {} runs; mean {}, variance {}; "
      "{:.0f}% bootstrap intervals ({} resamples)\n",
      s.n_base, s.n_used, s.n_runs, cell(s.mean), cell(s.variance), 100 * s.confidence, s.bootstrap);
  TextTable table({"factor", "S_i", "interval", "S_Ti", "interval", "S_Ti - S_i"});
  for (std::size_t i = 0; i < s.factors.size(); ++i) {
    table.row({s.factors[i], cell(s.first[i].value, 4), interval(s.first[i]), cell(s.total[i].value, 4),
               interval(s.total[i]), cell(s.total[i].value - s.first[i].value, 3)});
  }
  double sum = 0.0;
  for (const auto& e : s.first) sum += e.value;
  text += table.str() + fmt::format("sum of S_i = {} (1 for an additive response)\n", cell(sum, 4));
  if (!s.second.empty()) {
    TextTable pairs({"pair", "S_ij", "interval"});
    for (const auto& p : s.second)
      pairs.row({s.factors[p.i] + ":" + s.factors[p.j], cell(p.index.value, 4), interval(p.index)});
    text += pairs.str();
  }
  return text;
}

std::string to_text(const MorrisResult& r) {
  std::string text = fmt::format("Morris screening: {} {}, {} runs; effects per factor range\n", r.repetitions,
                                 r.scheme == MorrisScheme::trajectory ? "trajectories" : "radial blocks", r.n_runs);
  TextTable table({"factor", "mu", "mu*", "interval", "sigma", "sigma/mu*"});
  for (std::size_t i = 0; i < r.factors.size(); ++i) {
    const auto& e = r.effects[i];
    table.row({r.factors[i], cell(e.mu, 4), cell(e.mu_star.value, 4), interval(e.mu_star), cell(e.sigma, 4),
               e.mu_star.value > 0 ? cell(e.sigma / e.mu_star.value, 3) : "-"});
  }
  return text + table.str();
}

std::string to_text(const UncertaintySummary& s) {
  std::string text =
      fmt::format("{}: {} samples{}; mean {} ({:.0f}% interval [{}, {}]), sd {}, min {}, max {}\n", s.response, s.n,
                  s.n_failed ? fmt::format(" ({} failed, left out)", s.n_failed) : "", cell(s.mean), 100 * s.confidence,
                  cell(s.mean_interval.low), cell(s.mean_interval.high), cell(s.sd), cell(s.min), cell(s.max));
  std::vector<std::string> header = {"quantile"}, row = {s.response};
  for (const auto& [p, v] : s.quantiles) {
    header.push_back(fmt::format("{}%", 100 * p));
    row.push_back(cell(v, 5));
  }
  TextTable table(header);
  table.row(row);
  text += table.str();
  for (const auto& e : s.exceedances) {
    text += fmt::format("P({}) = {} ({} of {}), {:.0f}% Clopper-Pearson interval [{}, {}]\n", e.limit.text(),
                        cell(e.probability.value, 4), e.count, e.n, 100 * s.confidence, cell(e.probability.low, 4),
                        cell(e.probability.high, 4));
  }
  return text;
}

std::string to_text(const SensitivityResult& r) {
  std::string text = fmt::format("== {} ==\n", r.response);
  if (r.sobol) text += to_text(*r.sobol);
  if (r.morris) text += to_text(*r.morris);
  if (r.uncertainty) text += to_text(*r.uncertainty);
  return text;
}

std::string comparison_text(const SobolIndices& analytic, const SobolIndices& sampled) {
  TextTable table({"index", "analytic", "sampled", "interval", "difference", "in interval"});
  auto add = [&](const std::string& name, double exact, const Estimate& e) {
    table.row({name, cell(exact, 4), cell(e.value, 4), interval(e), cell(e.value - exact, 2),
               inside(e, exact) ? "yes" : "no"});
  };
  for (std::size_t i = 0; i < analytic.factors.size(); ++i)
    add("S_" + analytic.factors[i], analytic.first[i].value, sampled.first[i]);
  for (std::size_t i = 0; i < analytic.factors.size(); ++i)
    add("ST_" + analytic.factors[i], analytic.total[i].value, sampled.total[i]);
  for (std::size_t p = 0; p < analytic.second.size() && p < sampled.second.size(); ++p) {
    const auto& a = analytic.second[p];
    add("S_" + analytic.factors[a.i] + ":" + analytic.factors[a.j], a.index.value, sampled.second[p].index);
  }
  return fmt::format(
             "Analytic (Legendre expansion of the coefficients, factors uniform on their ranges) against sampled "
             "(N = {}, {} evaluations)\nmean {} against {}, variance {} against {}\n",
             sampled.n_base, sampled.n_runs, cell(analytic.mean), cell(sampled.mean), cell(analytic.variance),
             cell(sampled.variance)) +
         table.str();
}

nlohmann::json comparison_json(const SobolIndices& analytic, const SobolIndices& sampled) {
  nlohmann::json diff = nlohmann::json::array();
  for (std::size_t i = 0; i < analytic.factors.size(); ++i) {
    diff.push_back({{"factor", analytic.factors[i]},
                    {"S1", sampled.first[i].value - analytic.first[i].value},
                    {"ST", sampled.total[i].value - analytic.total[i].value},
                    {"S1_in_interval", inside(sampled.first[i], analytic.first[i].value)},
                    {"ST_in_interval", inside(sampled.total[i], analytic.total[i].value)}});
  }
  return {{"analytic", to_json(analytic)}, {"sampled", to_json(sampled)}, {"difference", diff}};
}

}  // namespace bfsi::doe
