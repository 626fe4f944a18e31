// The analysis of a designed experiment from a table of runs: fit, ANOVA, effects, Lenth, S/N, as text and JSON.
#include "doe/analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "doe/text_table.hpp"

namespace bfsi::doe {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A response cell: a number, or NaN for an empty / NaN / NA cell (a failed run). Other text: nullopt.
std::optional<double> response_cell(const std::string& text) {
  const std::string t = core::trim(text);
  if (t.empty() || t == "nan" || t == "NaN" || t == "NA" || t == "-") return kNaN;
  double value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return value;
}

std::vector<double> distinct_levels(const Vector& column) {
  std::vector<double> levels;
  for (Eigen::Index i = 0; i < column.size(); ++i) {
    const double v = column(i);
    const bool seen = std::any_of(levels.begin(), levels.end(),
                                  [&](double l) { return std::abs(l - v) <= 1e-9 * std::max(1.0, std::abs(v)); });
    if (!seen) levels.push_back(v);
  }
  std::sort(levels.begin(), levels.end());
  return levels;
}

std::size_t level_index(const std::vector<double>& levels, double v) {
  for (std::size_t l = 0; l < levels.size(); ++l) {
    if (std::abs(levels[l] - v) <= 1e-9 * std::max(1.0, std::abs(v))) return l;
  }
  return levels.size();
}

nlohmann::json anova_json(const std::vector<AnovaRow>& rows) {
  auto out = nlohmann::json::array();
  for (const auto& r : rows)
    out.push_back({{"source", r.source}, {"df", r.df}, {"ss", r.ss}, {"ms", r.ms}, {"f", r.f}, {"p", r.p}});
  return out;
}

std::string anova_text(const std::vector<AnovaRow>& rows, const std::vector<double>* percent = nullptr) {
  std::vector<std::string> header{"source", "df", "SS", "MS", "F", "p"};
  if (percent) header.push_back("%");
  TextTable table(header);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    std::vector<std::string> cells{r.source, cell(r.df), cell(r.ss), cell(r.ms), cell(r.f, 5), p_cell(r.p)};
    if (percent) {
      cells.push_back(i < percent->size() && std::isfinite((*percent)[i]) ? fmt::format("{:.2f}", (*percent)[i]) : "-");
    }
    table.row(cells);
  }
  return table.str();
}

}  // namespace

DesignData read_design_data(const io::CsvTable& table, const AnalysisOptions& options) {
  DesignData data;
  data.source = table.source();
  std::vector<Factor> factors = options.factors;
  if (factors.empty()) {
    for (const auto& name : table.header()) {
      if (table.has_column(name + "_coded")) factors.push_back(Factor{name, "", kNaN, kNaN, {}, Coding::linear});
    }
    if (factors.empty()) {
      throw core::InputError(
          fmt::format("{}: name the factor columns (--factors L=0.36:0.54,W,...): the table has no "
                      "NAME_coded columns to find them from",
                      table.source()));
    }
  }
  if (options.response.empty()) throw core::InputError("name the response column (--response NAME)");
  const std::size_t n_rows = table.n_rows();
  const auto k = static_cast<Eigen::Index>(factors.size());
  Matrix coded_all(static_cast<Eigen::Index>(n_rows), k), natural_all(static_cast<Eigen::Index>(n_rows), k);
  for (Eigen::Index j = 0; j < k; ++j) {
    Factor& f = factors[static_cast<std::size_t>(j)];
    const bool has_natural = table.has_column(f.name);
    const bool has_coded = table.has_column(f.name + "_coded");
    if (!has_natural && !has_coded) table.column(f.name);  // throws with a "did you mean"
    std::vector<double> natural, coded;
    if (has_natural) natural = table.numbers(f.name);
    if (has_coded) coded = table.numbers(f.name + "_coded");
    if (options.coded_input && has_natural) {
      coded = natural;
      natural.clear();
    }
    if (!f.has_range()) {
      if (!natural.empty() && !coded.empty()) {
        // Both columns: recover the linear coding from two runs at different coded values.
        std::size_t a = 0, b = n_rows;
        for (std::size_t i = 1; i < n_rows; ++i) {
          if (std::abs(coded[i] - coded[a]) > 1e-9) {
            b = i;
            break;
          }
        }
        if (b == n_rows) throw core::InputError(fmt::format("{}: factor '{}' does not vary", table.source(), f.name));
        const double half = (natural[b] - natural[a]) / (coded[b] - coded[a]);
        const double centre = natural[a] - coded[a] * half;
        f.low = centre - half;
        f.high = centre + half;
      } else if (!natural.empty()) {
        const auto [lo, hi] = std::minmax_element(natural.begin(), natural.end());
        if (!(*hi > *lo)) throw core::InputError(fmt::format("{}: factor '{}' does not vary", table.source(), f.name));
        f.low = *lo;
        f.high = *hi;
      } else {
        f.low = -1.0;
        f.high = 1.0;
      }
    }
    for (std::size_t i = 0; i < n_rows; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      if (!natural.empty()) {
        if (f.coding == Coding::log && !(natural[i] > 0)) {
          throw core::InputError(fmt::format("{}: factor '{}' is log-coded but row {} holds {}", table.source(), f.name,
                                             i + 1, natural[i]));
        }
        natural_all(r, j) = natural[i];
        coded_all(r, j) = f.to_coded(natural[i]);
      } else {
        coded_all(r, j) = coded[i];
        natural_all(r, j) = f.to_natural(coded[i]);
      }
    }
  }
  std::vector<std::string> columns{options.response};
  columns.insert(columns.end(), options.repeats.begin(), options.repeats.end());
  std::vector<std::size_t> indices;
  for (const auto& c : columns) indices.push_back(table.column(c));
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < n_rows; ++i) {
    std::vector<double> values;
    bool missing = false;
    for (std::size_t c = 0; c < indices.size(); ++c) {
      const auto v = response_cell(table.cell(i, indices[c]));
      if (!v) table.numbers(columns[c]);  // throws naming the line
      if (!v || std::isnan(*v)) {
        missing = true;
      } else {
        values.push_back(*v);
      }
    }
    if (missing || values.empty()) {
      ++dropped;
      continue;
    }
    data.rows.push_back(i);
    data.repeats.push_back(values);
  }
  if (dropped > 0) {
    core::logger("doe")->warn("{}: {} of {} rows have no value of '{}' and are left out", table.source(), dropped,
                              n_rows, options.response);
  }
  const auto n = static_cast<Eigen::Index>(data.rows.size());
  data.coded.resize(n, k);
  data.natural.resize(n, k);
  data.y.resize(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto from = static_cast<Eigen::Index>(data.rows[static_cast<std::size_t>(r)]);
    data.coded.row(r) = coded_all.row(from);
    data.natural.row(r) = natural_all.row(from);
    data.y(r) = data.repeats[static_cast<std::size_t>(r)].front();
  }
  data.factors = std::move(factors);
  return data;
}

namespace {

/// The observations of a design: one row per response value (a run with r repeats gives r rows).
struct Observations {
  Matrix coded, natural;
  Vector y;
};

Observations stack_repeats(const DesignData& data) {
  Observations obs;
  Eigen::Index n = 0;
  for (const auto& values : data.repeats) n += static_cast<Eigen::Index>(values.size());
  if (data.repeats.size() != static_cast<std::size_t>(data.y.size()) || n == data.y.size()) {
    return {data.coded, data.natural, data.y};
  }
  obs.coded.resize(n, data.coded.cols());
  obs.natural.resize(n, data.natural.cols());
  obs.y.resize(n);
  Eigen::Index row = 0;
  for (Eigen::Index run = 0; run < data.y.size(); ++run) {
    for (const double value : data.repeats[static_cast<std::size_t>(run)]) {
      obs.coded.row(row) = data.coded.row(run);
      obs.natural.row(row) = data.natural.row(run);
      obs.y(row) = value;
      ++row;
    }
  }
  return obs;
}

}  // namespace

Analysis analyze(const io::CsvTable& table, const AnalysisOptions& options) {
  return analyze(read_design_data(table, options), options);
}

Analysis analyze(DesignData data, const AnalysisOptions& options) {
  if (!(options.alpha > 0 && options.alpha < 1))
    throw core::InputError(fmt::format("alpha = {}: must be in (0, 1)", options.alpha));
  if (data.y.size() < 2) throw core::InputError(fmt::format("{}: fewer than 2 runs with a response", data.source));
  Analysis a;
  a.options = options;
  std::vector<std::string> names;
  for (const auto& f : data.factors) names.push_back(f.name);
  const Model model = Model::parse(options.model, names);
  // Every observation enters the fit: with repeat columns each run gives one row per repeat, so the
  // residual splits into lack of fit and pure error (the spread of the repeats about their mean).
  const Observations obs = stack_repeats(data);
  if (options.backward) {
    a.fit = backward_elimination(model, obs.coded, obs.y, data.factors, options.alpha_out, options.hierarchical,
                                 a.eliminated);
  } else {
    a.fit = fit_model(model, obs.coded, obs.y, data.factors);
  }
  a.two_level = is_two_level(obs.coded);
  if (a.two_level) a.effects = two_level_effects(a.fit, options.alpha, a.lenth);
  a.contributions = contributions(a.fit);
  if (options.fit_summary) a.fit_summary = fit_summary(obs.coded, obs.y, names, options.alpha);
  // Means per level and per pair of levels, for factors with few levels.
  std::vector<std::vector<double>> levels;
  for (Eigen::Index j = 0; j < obs.natural.cols(); ++j) levels.push_back(distinct_levels(obs.natural.col(j)));
  for (std::size_t j = 0; j < levels.size(); ++j) {
    if (levels[j].size() > 7) continue;
    LevelMeans m{data.factors[j].name, levels[j], std::vector<double>(levels[j].size(), 0.0)};
    std::vector<int> count(levels[j].size(), 0);
    for (Eigen::Index i = 0; i < obs.y.size(); ++i) {
      const std::size_t l = level_index(levels[j], obs.natural(i, static_cast<Eigen::Index>(j)));
      m.means[l] += obs.y(i);
      ++count[l];
    }
    for (std::size_t l = 0; l < m.means.size(); ++l) m.means[l] /= count[l];
    a.main_effects.push_back(std::move(m));
  }
  for (std::size_t p = 0; p < levels.size(); ++p) {
    for (std::size_t q = p + 1; q < levels.size(); ++q) {
      if (levels[p].size() > 5 || levels[q].size() > 5) continue;
      InteractionMeans im{
          data.factors[p].name, data.factors[q].name, levels[p], levels[q],
          Matrix::Zero(static_cast<Eigen::Index>(levels[p].size()), static_cast<Eigen::Index>(levels[q].size()))};
      Matrix count = Matrix::Zero(im.means.rows(), im.means.cols());
      for (Eigen::Index i = 0; i < obs.y.size(); ++i) {
        const auto la = static_cast<Eigen::Index>(level_index(levels[p], obs.natural(i, static_cast<Eigen::Index>(p))));
        const auto lb = static_cast<Eigen::Index>(level_index(levels[q], obs.natural(i, static_cast<Eigen::Index>(q))));
        im.means(la, lb) += obs.y(i);
        count(la, lb) += 1.0;
      }
      for (Eigen::Index r = 0; r < im.means.rows(); ++r) {
        for (Eigen::Index c = 0; c < im.means.cols(); ++c)
          im.means(r, c) = count(r, c) > 0 ? im.means(r, c) / count(r, c) : kNaN;
      }
      a.interactions.push_back(std::move(im));
    }
  }
  if (!options.categorical.empty()) {
    std::vector<std::string> chosen;
    std::vector<Eigen::Index> columns;
    const bool all = options.categorical.size() == 1 && options.categorical.front() == "all";
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (all ||
          std::find(options.categorical.begin(), options.categorical.end(), names[j]) != options.categorical.end()) {
        chosen.push_back(names[j]);
        columns.push_back(static_cast<Eigen::Index>(j));
      }
    }
    for (const auto& name : options.categorical) {
      if (!all && std::find(names.begin(), names.end(), name) == names.end()) {
        throw core::InputError(fmt::format("--categorical {}: not a factor{}", name,
                                           core::did_you_mean(core::closest_match(name, names))));
      }
    }
    Matrix settings(obs.natural.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      settings.col(static_cast<Eigen::Index>(c)) = obs.natural.col(columns[c]);
    a.glm = fit_general_linear_model(settings, obs.y, chosen);
  }
  if (options.sn)
    a.taguchi =
        taguchi_analysis(data.natural, data.repeats, data.factors, *options.sn, options.sn_target, options.pool);
  a.data = std::move(data);
  return a;
}

nlohmann::json to_json(const Analysis& a) {
  using nlohmann::json;
  const FitResult& fit = a.fit;
  json doc;
  doc["source"] = a.data.source;
  doc["response"] = a.options.response;
  doc["model"] = a.options.model;
  doc["n_runs"] = fit.n_obs;
  doc["factors"] = json::array();
  for (const auto& f : a.data.factors) {
    doc["factors"].push_back(
        {{"name", f.name}, {"unit", f.unit}, {"low", f.low}, {"high", f.high}, {"coding", to_string(f.coding)}});
  }
  doc["terms"] = fit.model.term_names();
  doc["aliased"] = fit.aliased;
  doc["eliminated"] = a.eliminated;
  doc["coefficients"] = json::array();
  for (const auto& c : fit.coefficients) {
    doc["coefficients"].push_back(
        {{"term", c.term}, {"estimate", c.estimate}, {"se", c.se}, {"t", c.t}, {"p", c.p}, {"vif", c.vif}});
  }
  doc["natural_coefficients"] = json::array();
  for (const auto& c : fit.natural) doc["natural_coefficients"].push_back({{"term", c.term}, {"estimate", c.estimate}});
  doc["anova"] = anova_json(fit.anova);
  doc["r2"] = fit.r2;
  doc["adj_r2"] = fit.adj_r2;
  doc["pred_r2"] = fit.pred_r2;
  doc["press"] = fit.press;
  doc["s"] = fit.s;
  doc["df_residual"] = fit.df_residual;
  doc["mean"] = fit.mean;
  doc["effects"] = json::array();
  for (const auto& e : a.effects) {
    doc["effects"].push_back({{"term", e.term},
                              {"effect", e.effect},
                              {"coefficient", e.coefficient},
                              {"ss", e.ss},
                              {"percent", e.percent},
                              {"standardized", e.standardized},
                              {"p", e.p},
                              {"significant", e.significant}});
  }
  doc["contributions"] = json::array();
  for (const auto& c : a.contributions)
    doc["contributions"].push_back({{"source", c.source}, {"ss", c.ss}, {"percent", c.percent}});
  doc["lenth"] = nullptr;
  if (a.lenth) {
    const auto& l = *a.lenth;
    doc["lenth"] = {{"s0", l.s0},
                    {"pse", l.pse},
                    {"df", l.df},
                    {"alpha", l.alpha},
                    {"t", l.t},
                    {"me", l.me},
                    {"t_simultaneous", l.t_simultaneous},
                    {"sme", l.sme}};
  }
  doc["curvature"] = nullptr;
  if (fit.curvature) {
    const auto& c = *fit.curvature;
    doc["curvature"] = {
        {"ss", c.ss}, {"mean_factorial", c.mean_factorial}, {"mean_center", c.mean_center}, {"f", c.f}, {"p", c.p}};
  }
  doc["fit_summary"] = json::array();
  for (const auto& r : a.fit_summary) {
    doc["fit_summary"].push_back({{"model", r.model},
                                  {"n_terms", r.n_terms},
                                  {"n_aliased", r.n_aliased},
                                  {"sequential_f", r.sequential_f},
                                  {"sequential_p", r.sequential_p},
                                  {"lack_of_fit_p", r.lack_of_fit_p},
                                  {"r2", r.r2},
                                  {"adj_r2", r.adj_r2},
                                  {"pred_r2", r.pred_r2},
                                  {"suggested", r.suggested}});
  }
  doc["main_effects"] = json::array();
  for (const auto& m : a.main_effects)
    doc["main_effects"].push_back({{"factor", m.factor}, {"levels", m.levels}, {"means", m.means}});
  doc["interactions"] = json::array();
  for (const auto& im : a.interactions) {
    json rows = json::array();
    for (Eigen::Index r = 0; r < im.means.rows(); ++r) {
      std::vector<double> row(static_cast<std::size_t>(im.means.cols()));
      for (Eigen::Index c = 0; c < im.means.cols(); ++c) row[static_cast<std::size_t>(c)] = im.means(r, c);
      rows.push_back(row);
    }
    doc["interactions"].push_back({{"factor_a", im.factor_a},
                                   {"factor_b", im.factor_b},
                                   {"levels_a", im.levels_a},
                                   {"levels_b", im.levels_b},
                                   {"means", rows}});
  }
  doc["taguchi"] = nullptr;
  if (a.taguchi) {
    const auto& t = *a.taguchi;
    json tables = json::array();
    json optimum = json::object();
    for (std::size_t j = 0; j < t.tables.size(); ++j) {
      const auto& lt = t.tables[j];
      tables.push_back({{"factor", lt.factor},
                        {"levels", lt.levels},
                        {"mean_sn", lt.mean_sn},
                        {"mean_response", lt.mean_response},
                        {"delta_sn", lt.delta_sn},
                        {"delta_mean", lt.delta_mean},
                        {"rank_sn", lt.rank_sn},
                        {"rank_mean", lt.rank_mean},
                        {"best_level", lt.levels[lt.best_level]}});
      optimum[lt.factor] = t.optimum[j];
    }
    doc["taguchi"] = {{"kind", to_string(t.kind)},
                      {"target", t.target},
                      {"sn", t.sn},
                      {"run_mean", t.run_mean},
                      {"response_tables", tables},
                      {"optimum", optimum},
                      {"grand_sn", t.grand_sn},
                      {"predicted_sn", t.predicted_sn},
                      {"predicted_mean", t.predicted_mean},
                      {"anova", anova_json(t.anova)},
                      {"percent", t.percent}};
  }
  doc["general_linear_model"] = nullptr;
  if (a.glm) {
    const auto& g = *a.glm;
    json factors = json::array();
    for (const auto& f : g.factors) {
      factors.push_back({{"factor", f.name},
                         {"levels", f.levels},
                         {"counts", f.counts},
                         {"fitted_means", f.fitted_means},
                         {"effects", f.effects}});
    }
    doc["general_linear_model"] = {
        {"n_obs", g.n_obs}, {"grand_mean", g.grand_mean},   {"r2", g.r2},        {"adj_r2", g.adj_r2},
        {"s", g.s},         {"anova", anova_json(g.anova)}, {"factors", factors}};
  }
  return doc;
}

std::string to_text(const Analysis& a) {
  const FitResult& fit = a.fit;
  std::string out = fmt::format("analysis of '{}' in {}: {} runs, model {} ({} terms)\n", a.options.response,
                                a.data.source, fit.n_obs, a.options.model, fit.model.n_terms());
  for (const auto& f : a.data.factors) {
    out += fmt::format("  factor {}{}: coded -1 = {}, +1 = {}{}\n", f.name, f.unit.empty() ? "" : " [" + f.unit + "]",
                       cell(f.low), cell(f.high), f.coding == Coding::log ? " (log coding)" : "");
  }
  if (!fit.aliased.empty())
    out += fmt::format("  not estimable (aliased with earlier terms): {}\n", fmt::join(fit.aliased, ", "));
  if (!a.eliminated.empty())
    out += fmt::format("  removed by backward elimination: {}\n", fmt::join(a.eliminated, ", "));
  if (!a.fit_summary.empty()) {
    out += "\nfit summary\n";
    TextTable t({"model", "terms", "aliased", "seq. F", "seq. p", "lack-of-fit p", "R2", "adj R2", "pred R2", ""});
    for (const auto& r : a.fit_summary) {
      t.row({r.model, std::to_string(r.n_terms), std::to_string(r.n_aliased), cell(r.sequential_f, 5),
             p_cell(r.sequential_p), p_cell(r.lack_of_fit_p), cell(r.r2, 4), cell(r.adj_r2, 4), cell(r.pred_r2, 4),
             r.suggested ? "suggested" : ""});
    }
    out += t.str();
  }
  out += "\ncoefficients (coded units)\n";
  TextTable coefficients({"term", "estimate", "se", "t", "p", "VIF"});
  for (const auto& c : fit.coefficients) {
    coefficients.row({c.term, cell(c.estimate), cell(c.se, 4), cell(c.t, 4), p_cell(c.p), cell(c.vif, 3)});
  }
  out += coefficients.str();
  std::string equation = a.options.response + " =";
  for (std::size_t i = 0; i < fit.coefficients.size(); ++i) {
    const auto& c = fit.coefficients[i];
    const std::string value = cell(std::abs(c.estimate), 5);
    equation +=
        i == 0 ? " " + cell(c.estimate, 5) : fmt::format(" {} {}*{}", c.estimate < 0 ? "-" : "+", value, c.term);
  }
  out += "  " + equation + "  (coded)\n";
  if (!fit.natural.empty()) {
    std::string natural = a.options.response + " =";
    for (std::size_t i = 0; i < fit.natural.size(); ++i) {
      const auto& c = fit.natural[i];
      natural += i == 0 && c.term == "1"
                     ? " " + cell(c.estimate, 6)
                     : fmt::format(" {} {}{}", c.estimate < 0 ? "-" : "+", cell(std::abs(c.estimate), 6),
                                   c.term == "1" ? "" : "*" + c.term);
    }
    out += "  " + natural + "  (natural)\n";
  }
  out += "\nanalysis of variance\n" + anova_text(fit.anova);
  out += fmt::format("  R2 = {}, adjusted R2 = {}, predicted R2 = {}, PRESS = {}, s = {}\n", cell(fit.r2, 5),
                     cell(fit.adj_r2, 5), cell(fit.pred_r2, 5), cell(fit.press, 5), cell(fit.s, 5));
  if (fit.curvature) {
    const auto& c = *fit.curvature;
    out += fmt::format("  curvature: mean of factorial points {}, of centre points {}, SS {}, F {}, p {}\n",
                       cell(c.mean_factorial), cell(c.mean_center), cell(c.ss), cell(c.f, 5), p_cell(c.p));
  }
  if (!a.effects.empty()) {
    out += "\neffects (largest first)\n";
    std::vector<Effect> sorted = a.effects;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const Effect& x, const Effect& y) { return std::abs(x.effect) > std::abs(y.effect); });
    TextTable t({"term", "effect", "coefficient", "SS", "% contribution", a.lenth ? "effect/PSE" : "t", "p", ""});
    for (const auto& e : sorted) {
      t.row({e.term, cell(e.effect), cell(e.coefficient), cell(e.ss), fmt::format("{:.2f}", e.percent),
             cell(e.standardized, 4), p_cell(e.p), e.significant ? "*" : ""});
    }
    out += t.str();
    if (a.lenth) {
      const auto& l = *a.lenth;
      out +=
          fmt::format("  Lenth: PSE = {}, df = {}, ME = {} (t = {}), SME = {} (t = {}), alpha = {}\n", cell(l.pse, 5),
                      cell(l.df, 4), cell(l.me, 5), cell(l.t, 4), cell(l.sme, 5), cell(l.t_simultaneous, 4), l.alpha);
    }
  } else if (!a.contributions.empty()) {
    out += "\npercent contributions\n";
    TextTable t({"source", "SS", "%"});
    for (const auto& c : a.contributions) t.row({c.source, cell(c.ss), fmt::format("{:.2f}", c.percent)});
    out += t.str();
  }
  if (a.taguchi) {
    const auto& tg = *a.taguchi;
    out += fmt::format("\nTaguchi S/N ({}{}), grand mean S/N {} dB\n", to_string(tg.kind),
                       tg.kind == SnKind::nominal_target ? fmt::format(", y0 = {}", cell(tg.target)) : "",
                       cell(tg.grand_sn, 5));
    std::size_t max_levels = 0;
    for (const auto& lt : tg.tables) max_levels = std::max(max_levels, lt.levels.size());
    for (const bool sn : {true, false}) {
      out += sn ? "response table of mean S/N (dB)\n" : "response table of means\n";
      std::vector<std::string> header{"level"};
      for (const auto& lt : tg.tables) header.push_back(lt.factor);
      TextTable t(header);
      for (std::size_t l = 0; l < max_levels; ++l) {
        std::vector<std::string> row{std::to_string(l + 1)};
        for (const auto& lt : tg.tables)
          row.push_back(l < lt.levels.size() ? cell(sn ? lt.mean_sn[l] : lt.mean_response[l], 5) : "");
        t.row(row);
      }
      std::vector<std::string> delta{"delta"}, rank{"rank"};
      for (const auto& lt : tg.tables) {
        delta.push_back(cell(sn ? lt.delta_sn : lt.delta_mean, 4));
        rank.push_back(std::to_string(sn ? lt.rank_sn : lt.rank_mean));
      }
      t.row(delta).row(rank);
      out += t.str();
    }
    std::string optimum;
    for (std::size_t j = 0; j < tg.tables.size(); ++j) {
      optimum += fmt::format("{}{} = {} (level {})", j ? ", " : "", tg.tables[j].factor, cell(tg.optimum[j]),
                             tg.tables[j].best_level + 1);
    }
    out += fmt::format("  optimum (largest S/N): {}\n  predicted S/N at the optimum {} dB, predicted mean {}\n",
                       optimum, cell(tg.predicted_sn, 5), cell(tg.predicted_mean, 5));
    out += "ANOVA on S/N\n" + anova_text(tg.anova, &tg.percent);
  }
  if (a.glm) {
    const auto& g = *a.glm;
    out += fmt::format("\ngeneral linear model, categorical factors (main effects, {} observations)\n", g.n_obs);
    out += anova_text(g.anova);
    out += fmt::format("  R2 = {}, adjusted R2 = {}, s = {}\n", cell(g.r2, 5), cell(g.adj_r2, 5), cell(g.s, 5));
    TextTable t({"factor", "level", "n", "fitted mean", "effect"});
    for (const auto& f : g.factors) {
      for (std::size_t l = 0; l < f.levels.size(); ++l) {
        t.row({l == 0 ? f.name : "", cell(f.levels[l]), std::to_string(f.counts[l]), cell(f.fitted_means[l], 5),
               cell(f.effects[l], 5)});
      }
    }
    out += "least-squares level means\n" + t.str();
  }
  return out;
}

}  // namespace bfsi::doe
