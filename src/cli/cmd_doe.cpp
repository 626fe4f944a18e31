// bfsi doe design | analyze | predict | solve | optimize: the design-of-experiments commands over the doe library.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "cli/campaign.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "doe/analysis.hpp"
#include "doe/design_builder.hpp"
#include "doe/inverse_design.hpp"
#include "doe/optimizer.hpp"
#include "doe/surrogate.hpp"
#include "doe/text_table.hpp"
#include "io/files.hpp"
#include "report/doe_charts.hpp"

namespace bfsi::cli {
namespace {

using doe::cell;

std::vector<doe::Factor> gather_factors(const std::vector<std::string>& specs, const std::string& file) {
  std::vector<doe::Factor> factors;
  if (!file.empty()) factors = doe::load_factors(file);
  for (auto& f : doe::parse_factors(specs)) {
    for (const auto& g : factors) {
      if (g.name == f.name)
        throw core::InputError(fmt::format("factor '{}' is given in {} and on the command line", f.name, file));
    }
    factors.push_back(std::move(f));
  }
  return factors;
}

void print(const std::string& text) {
  std::fputs(text.c_str(), stdout);
}

// ---- shared model input of analyze / predict / solve / optimize --------------------------------
struct ModelInput {
  std::string data;
  std::vector<std::string> responses;
  std::vector<std::string> repeats;
  std::vector<std::string> pool;
  std::vector<std::string> categorical;
  std::string model = "2fi";
  std::vector<std::string> factors;
  std::string factors_file;
  bool coded = false;
  bool backward = false;
  double alpha = 0.05;
  double alpha_out = 0.10;
  std::string surrogate;
  std::string json;
};

void add_model_options(CLI::App* command, ModelInput& in, bool data_required) {
  auto* data = command->add_option("DATA", in.data, "CSV of runs: factor columns and response columns");
  if (data_required) data->required();
  command->add_option("-r,--response", in.responses, "Response column(s)")->delimiter(',');
  command->add_option("-m,--model", in.model, "linear | 2fi | quadratic | cubic | full | terms such as \"L+W+L:W\"")
      ->capture_default_str();
  command->add_option("-f,--factors,--factor", in.factors,
                      "Factor columns: NAME, NAME=LOW:HIGH, NAME=LOW:HIGH:log or NAME=V1,V2,... (unit: NAME[m]=...)");
  command->add_option("--factors-file", in.factors_file,
                      "TOML file of [[factor]] tables (name, unit, low, high, levels, coding)");
  command->add_flag("--coded", in.coded, "The factor columns of DATA hold coded values");
  command
      ->add_option("--categorical", in.categorical,
                   "Factors taken as categorical (or 'all'): a general linear model of their level means")
      ->delimiter(',');
  command->add_flag("--backward", in.backward, "Hierarchical backward elimination of the model terms");
  command->add_option("--alpha", in.alpha, "Significance level")->capture_default_str();
  command->add_option("--alpha-out", in.alpha_out, "p-value above which --backward removes a term")
      ->capture_default_str();
  command->add_option("--json", in.json, "Also write the results as JSON to this file");
}

doe::AnalysisOptions analysis_options(const ModelInput& in, const std::string& response) {
  doe::AnalysisOptions options;
  options.response = response;
  options.repeats = in.repeats;
  options.pool = in.pool;
  options.categorical = in.categorical;
  options.model = in.model;
  options.factors = gather_factors(in.factors, in.factors_file);
  options.coded_input = in.coded;
  options.alpha = in.alpha;
  options.backward = in.backward;
  options.alpha_out = in.alpha_out;
  return options;
}

// The surrogate of each response: from --surrogate FILE, or fitted to DATA.
std::vector<doe::Surrogate> load_surrogates(const ModelInput& in) {
  if (!in.surrogate.empty()) {
    if (!in.data.empty()) throw core::InputError("give either DATA (to fit a model) or --surrogate FILE, not both");
    return {doe::load_surrogate(in.surrogate)};
  }
  if (in.data.empty()) throw core::InputError("give DATA.csv with --response, or --surrogate FILE.toml");
  if (in.responses.empty()) throw core::InputError("name the response column (--response NAME)");
  const io::CsvTable table = io::CsvTable::read(in.data);
  std::vector<doe::Surrogate> out;
  for (const auto& response : in.responses) {
    doe::AnalysisOptions options = analysis_options(in, response);
    options.fit_summary = false;
    const doe::Analysis analysis = doe::analyze(table, options);
    out.push_back(doe::make_surrogate(analysis.fit, response));
  }
  return out;
}

void warn_outside(const doe::Surrogate& s, const Vector& coded) {
  for (Eigen::Index j = 0; j < coded.size(); ++j) {
    if (std::isfinite(coded(j)) && std::abs(coded(j)) > 1.0 + 1e-9) {
      core::logger("doe")->warn("{} = {} is outside its range [{}, {}] (coded {:.4g}): the model extrapolates",
                                s.factors[static_cast<std::size_t>(j)].name,
                                cell(s.factors[static_cast<std::size_t>(j)].to_natural(coded(j))),
                                cell(s.factors[static_cast<std::size_t>(j)].low),
                                cell(s.factors[static_cast<std::size_t>(j)].high), coded(j));
    }
  }
}

// ---- design ---------------------------------------------------------------------------------------
void add_design(CLI::App* doe_app, Action& action) {
  auto* command = doe_app->add_subcommand("design", "Build a design and print it (and write it as CSV)");
  struct Options {
    doe::DesignSpec spec;
    std::vector<std::string> factors;
    std::string factors_file, csv, json;
    std::size_t k = 0;
  };
  auto o = std::make_shared<Options>();
  command->add_option("-t,--type", o->spec.type, fmt::format("Design type: {}", doe::design_types().choices().joined()))
      ->required();
  command->add_option("-f,--factors,--factor", o->factors,
                      "Factors: NAME=LOW:HIGH, NAME=LOW:HIGH:log, NAME=V1,V2,... (unit: NAME[m]=...)");
  command->add_option("--factors-file", o->factors_file, "TOML file of [[factor]] tables");
  command->add_option("-k,--n-factors", o->k, "Without --factors: this many coded factors A, B, C, ...");
  command->add_option("--replicates", o->spec.options.replicates, "Copies of the base runs")->capture_default_str();
  command->add_option("--center", o->spec.options.center_points, "Centre points (CCD, Box-Behnken: its centre runs)");
  command->add_flag("--randomize", o->spec.options.randomize, "Randomise the run order");
  command->add_option("--seed", o->spec.options.seed, "Seed of the run order and of random designs")
      ->capture_default_str();
  command->add_option("--generators", o->spec.generators, "Fractional: generators such as D=ABC E=-ABD");
  command->add_option("-p,--fraction", o->spec.fraction,
                      "Fractional: p of 2^(k-p) (default generators); CCD: of its cube");
  command->add_option("--array", o->spec.array, "Taguchi array: L4, L8, L9, L12, L16, L16(4^5), L18, L25, L27, L32");
  command->add_option("--columns", o->spec.columns, "Taguchi: column (1-based) of each factor")->delimiter(',');
  command->add_option("--runs", o->spec.runs, "Runs of plackett_burman, lhs, lhs_maximin, sobol, halton");
  command->add_option("--ccd", o->spec.ccd_variant, "CCD variant: circumscribed, inscribed, face")
      ->capture_default_str();
  command->add_option("--axial", o->spec.alpha, "CCD axial distance alpha (default: rotatable)");
  command->add_option("--csv", o->csv, "Write the design to this CSV file");
  command->add_option("--json", o->json, "Write the design and its fraction information as JSON");
  command->callback([&action, o] {
    action = [o] {
      doe::DesignSpec spec = o->spec;
      spec.factors = gather_factors(o->factors, o->factors_file);
      if (spec.factors.empty()) {
        if (o->k == 0) throw core::InputError("give the factors (--factors L=0.36:0.54 ...) or their number (-k 3)");
        if (o->k > 25) throw core::InputError(fmt::format("-k {}: at most 25 coded factors", o->k));
        for (std::size_t j = 0; j < o->k; ++j) spec.factors.push_back(doe::coded_factor(doe::factor_letter(j)));
      }
      const doe::Design design = doe::build_design(spec);
      print(design.to_text());
      if (!o->csv.empty()) {
        io::write_atomic(o->csv, design.to_table().to_csv());
        std::printf("wrote %s\n", o->csv.c_str());
      }
      if (!o->json.empty()) io::write_json(o->json, doe::to_json(design));
      return 0;
    };
  });
}

// ---- analyze --------------------------------------------------------------------------------------
void add_analyze(CLI::App* doe_app, Action& action) {
  auto* command =
      doe_app->add_subcommand("analyze", "Fit a model; effects, ANOVA, R^2, Lenth, S/N; tables, JSON, plots");
  struct Options {
    ModelInput in;
    std::string sn, plots;
    double sn_target = std::numeric_limits<double>::quiet_NaN();
    bool no_summary = false;
  };
  auto o = std::make_shared<Options>();
  add_model_options(command, o->in, true);
  command->add_option("--repeats", o->in.repeats, "More columns holding repeats of the response (Taguchi S/N)")
      ->delimiter(',');
  command->add_option("--sn", o->sn,
                      "Taguchi S/N analysis: smaller, larger, nominal, nominal-variance, nominal-target");
  command->add_option("--sn-target", o->sn_target, "Nominal value y0 of --sn nominal-target (Eq. 22)");
  command->add_option("--pool", o->in.pool, "Factors pooled into the error of the ANOVA on S/N")->delimiter(',');
  command->add_flag("--no-summary", o->no_summary, "Skip the fit summary (mean, linear, 2FI, quadratic, cubic)");
  command->add_option("--plots", o->plots, "Write the charts (PNG and SVG) into this folder");
  command->callback([&action, o] {
    action = [o] {
      if (o->in.responses.size() != 1) throw core::InputError("analyze takes one --response (repeats go in --repeats)");
      doe::AnalysisOptions options = analysis_options(o->in, o->in.responses.front());
      options.fit_summary = !o->no_summary;
      if (!o->sn.empty()) {
        options.sn = doe::parse_sn_kind(o->sn);
        if (*options.sn == doe::SnKind::nominal_target) {
          if (!std::isfinite(o->sn_target)) throw core::InputError("--sn nominal-target needs --sn-target y0");
          options.sn_target = o->sn_target;
        }
      }
      const io::CsvTable table = io::CsvTable::read(o->in.data);
      const doe::Analysis analysis = doe::analyze(table, options);
      print(doe::to_text(analysis));
      if (!o->in.json.empty()) io::write_json(o->in.json, doe::to_json(analysis));
      if (!o->plots.empty()) {
        const auto written = report::write_doe_charts(analysis, o->plots);
        std::printf("wrote %zu charts (PNG and SVG) to %s\n", written.size(), o->plots.c_str());
      }
      return 0;
    };
  });
}

// ---- predict --------------------------------------------------------------------------------------
void add_predict(CLI::App* doe_app, Action& action) {
  auto* command =
      doe_app->add_subcommand("predict", "The response at given points, with confidence and prediction intervals");
  struct Options {
    ModelInput in;
    std::vector<std::string> at;
    bool at_coded = false;
    double confidence = 0.95;
  };
  auto o = std::make_shared<Options>();
  add_model_options(command, o->in, false);
  command->add_option("--surrogate", o->in.surrogate, "Use the polynomial of this TOML file instead of fitting DATA");
  command->add_option("--at", o->at, "A point: \"L=0.4,W=0.022,CG=0.1\" (repeatable)")->required();
  command->add_flag("--at-coded", o->at_coded, "The values of --at are coded");
  command->add_option("--confidence", o->confidence, "Level of the intervals")->capture_default_str();
  command->callback([&action, o] {
    action = [o] {
      if (!(o->confidence > 0 && o->confidence < 1))
        throw core::InputError(fmt::format("--confidence {}: must be in (0, 1)", o->confidence));
      const auto surrogates = load_surrogates(o->in);
      nlohmann::json doc = nlohmann::json::array();
      for (const auto& s : surrogates) {
        std::vector<std::string> header{"point"};
        for (const auto& f : s.factors) header.push_back(f.name);
        for (const char* h : {"prediction", "se fit", "CI low", "CI high", "PI low", "PI high"}) header.push_back(h);
        doe::TextTable table(header);
        for (std::size_t i = 0; i < o->at.size(); ++i) {
          const Vector x = doe::parse_point(o->at[i], s.factors, o->at_coded);
          for (Eigen::Index j = 0; j < x.size(); ++j) {
            if (!std::isfinite(x(j))) {
              throw core::InputError(fmt::format("--at {}: give a value for factor '{}'", o->at[i],
                                                 s.factors[static_cast<std::size_t>(j)].name));
            }
          }
          warn_outside(s, x);
          doe::Prediction p;
          if (s.fit) {
            p = doe::predict(*s.fit, x, o->confidence);
          } else {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            p = {s.value(x), nan, nan, nan, nan, nan};
          }
          std::vector<std::string> row{std::to_string(i + 1)};
          nlohmann::json natural = nlohmann::json::object(), coded = nlohmann::json::object();
          for (std::size_t j = 0; j < s.factors.size(); ++j) {
            const double v = s.factors[j].to_natural(x(static_cast<Eigen::Index>(j)));
            row.push_back(cell(v));
            natural[s.factors[j].name] = v;
            coded[s.factors[j].name] = x(static_cast<Eigen::Index>(j));
          }
          for (double v : {p.value, p.se_fit, p.ci_low, p.ci_high, p.pi_low, p.pi_high}) row.push_back(cell(v));
          table.row(row);
          doc.push_back({{"response", s.response},
                         {"natural", natural},
                         {"coded", coded},
                         {"prediction", p.value},
                         {"se_fit", p.se_fit},
                         {"ci", {p.ci_low, p.ci_high}},
                         {"pi", {p.pi_low, p.pi_high}},
                         {"confidence", o->confidence}});
        }
        print(fmt::format("{} (model {})\n", s.response, s.model.spec()) + table.str());
      }
      if (!o->in.json.empty()) io::write_json(o->in.json, {{"predictions", doc}});
      return 0;
    };
  });
}

// ---- solve ----------------------------------------------------------------------------------------
void add_solve(CLI::App* doe_app, Action& action) {
  auto* command =
      doe_app->add_subcommand("solve", "Inverse design: every value of one factor giving a target response");
  struct Options {
    ModelInput in;
    std::string factor, at, range;
    double target = 0;
    double extrapolate = 1.0;
    bool at_coded = false;
  };
  auto o = std::make_shared<Options>();
  add_model_options(command, o->in, false);
  command->add_option("--surrogate", o->in.surrogate, "Use the polynomial of this TOML file instead of fitting DATA");
  command->add_option("--for", o->factor, "The factor to solve for")->required();
  command->add_option("--target", o->target, "The response value to reach")->required();
  command->add_option("--at", o->at, "Values of the other factors: \"W=0.02,CG=0.14\"");
  command->add_flag("--at-coded", o->at_coded, "The values of --at are coded");
  command->add_option("--range", o->range,
                      "Search range of the factor in natural units, LOW:HIGH (default: its range)");
  command->add_option("--extrapolate", o->extrapolate, "Search coded [-X, X] (X > 1 extrapolates beyond the design)")
      ->capture_default_str();
  command->callback([&action, o] {
    action = [o] {
      auto surrogates = load_surrogates(o->in);
      if (surrogates.size() != 1) throw core::InputError("solve takes one --response");
      const doe::Surrogate& s = surrogates.front();
      if (!std::isfinite(o->target)) throw core::InputError("--target must be a finite number");
      const std::size_t j = s.factor_index(o->factor);
      Vector x = doe::parse_point(o->at, s.factors, o->at_coded);
      if (std::isfinite(x(static_cast<Eigen::Index>(j)))) {
        throw core::InputError(fmt::format("--at gives '{}', the factor solved for", o->factor));
      }
      warn_outside(s, x);
      if (!(o->extrapolate > 0) || !std::isfinite(o->extrapolate)) throw core::InputError("--extrapolate must be > 0");
      double lo = -o->extrapolate, hi = o->extrapolate;
      if (!o->range.empty()) {
        const auto parts = core::split(o->range, ':');
        if (parts.size() != 2) throw core::InputError(fmt::format("--range '{}': expected LOW:HIGH", o->range));
        const doe::Factor& f = s.factors[j];
        const double a = core::parse_finite(parts[0], "--range"), b = core::parse_finite(parts[1], "--range");
        if (f.coding == doe::Coding::log && !(a > 0 && b > 0))
          throw core::InputError("--range of a log-coded factor must be > 0");
        lo = std::min(f.to_coded(a), f.to_coded(b));
        hi = std::max(f.to_coded(a), f.to_coded(b));
      }
      const auto roots = doe::solve_for_factor(s, j, o->target, x, lo, hi);
      const doe::Factor& f = s.factors[j];
      print(fmt::format("solve {} = {} for {} in [{}, {}] (coded [{:.4g}, {:.4g}]), model {}\n", s.response,
                        cell(o->target), f.name, cell(f.to_natural(lo)), cell(f.to_natural(hi)), lo, hi,
                        s.model.spec()));
      doe::TextTable table(
          {"solution", f.name + (f.unit.empty() ? "" : " [" + f.unit + "]"), "coded", "slope (per coded unit)", ""});
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t r = 0; r < roots.size(); ++r) {
        table.row({std::to_string(r + 1), cell(roots[r].natural), cell(roots[r].coded, 5), cell(roots[r].slope, 5),
                   roots[r].extrapolated ? "extrapolated" : ""});
        list.push_back({{"natural", roots[r].natural},
                        {"coded", roots[r].coded},
                        {"slope", roots[r].slope},
                        {"extrapolated", roots[r].extrapolated}});
      }
      if (roots.empty()) {
        print("no solution in the range (widen it with --range or --extrapolate)\n");
      } else {
        print(table.str());
      }
      if (!o->in.json.empty()) {
        nlohmann::json fixed = nlohmann::json::object();
        for (std::size_t i = 0; i < s.factors.size(); ++i) {
          if (i != j) fixed[s.factors[i].name] = s.factors[i].to_natural(x(static_cast<Eigen::Index>(i)));
        }
        io::write_json(o->in.json, {{"response", s.response},
                                    {"target", o->target},
                                    {"factor", f.name},
                                    {"fixed", fixed},
                                    {"coded_range", {lo, hi}},
                                    {"solutions", list}});
      }
      return 0;
    };
  });
}

// ---- optimize -------------------------------------------------------------------------------------
void add_optimize(CLI::App* doe_app, Action& action) {
  auto* command = doe_app->add_subcommand("optimize", "Minimise, maximise or hit a target within bounds; desirability");
  struct Options {
    ModelInput in;
    std::vector<std::string> goals, bounds;
    std::string fix;
    std::size_t starts = 16;
  };
  auto o = std::make_shared<Options>();
  add_model_options(command, o->in, false);
  command->add_option("--surrogate", o->in.surrogate, "Use the polynomial of this TOML file instead of fitting DATA");
  command
      ->add_option(
          "--goal", o->goals,
          "min | max | target:T, or per response NAME:min[:LOW:HIGH[:WEIGHT]], NAME:target:T[:LOW:HIGH[:WEIGHT]]")
      ->required();
  command->add_option("--bounds", o->bounds,
                      "Search bounds in natural units: NAME=LOW:HIGH (default: the factor ranges)");
  command->add_option("--fix", o->fix, "Fixed factors: \"W=0.02,CG=0.1\"");
  command->add_option("--starts", o->starts, "Local searches from quasi-random starts")->capture_default_str();
  command->callback([&action, o] {
    action = [o] {
      const auto surrogates = load_surrogates(o->in);
      std::vector<doe::Objective> objectives;
      for (const auto& goal : o->goals) objectives.push_back(doe::parse_objective(goal, surrogates));
      const auto& factors = surrogates.front().factors;
      doe::OptimizeOptions options;
      options.starts = o->starts;
      options.coded_low = Vector::Constant(static_cast<Eigen::Index>(factors.size()), -1.0);
      options.coded_high = Vector::Constant(static_cast<Eigen::Index>(factors.size()), 1.0);
      for (const auto& b : o->bounds) {
        const doe::Factor spec = doe::parse_factor(b);
        if (!spec.has_range() || !spec.levels.empty())
          throw core::InputError(fmt::format("--bounds {}: expected NAME=LOW:HIGH", b));
        const std::size_t j = surrogates.front().factor_index(spec.name);
        const double a = factors[j].to_coded(spec.low), c = factors[j].to_coded(spec.high);
        options.coded_low(static_cast<Eigen::Index>(j)) = std::min(a, c);
        options.coded_high(static_cast<Eigen::Index>(j)) = std::max(a, c);
      }
      options.fixed = doe::parse_point(o->fix, factors, false);
      const doe::OptimizeResult r = doe::optimize(objectives, options);
      warn_outside(surrogates.front(), r.coded);
      doe::TextTable table({"factor", "natural", "coded"});
      nlohmann::json point = nlohmann::json::object();
      for (std::size_t j = 0; j < factors.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        table.row({factors[j].name + (factors[j].unit.empty() ? "" : " [" + factors[j].unit + "]"), cell(r.natural(jj)),
                   cell(r.coded(jj), 5)});
        point[factors[j].name] = r.natural(jj);
      }
      doe::TextTable responses({"response", "goal", "value", "desirability"});
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < objectives.size(); ++i) {
        const auto& obj = objectives[i];
        const std::string goal =
            doe::to_string(obj.goal) + (obj.goal == doe::Goal::target ? " " + cell(obj.target) : "");
        responses.row({obj.surrogate.response, goal, cell(r.responses[i]), cell(r.desirabilities[i], 4)});
        list.push_back({{"response", obj.surrogate.response},
                        {"goal", doe::to_string(obj.goal)},
                        {"target", obj.target},
                        {"value", r.responses[i]},
                        {"desirability", r.desirabilities[i]}});
      }
      print(fmt::format("optimum ({}; {} evaluations)\n", r.method, r.evaluations) + table.str() + responses.str());
      if (objectives.size() > 1) print(fmt::format("composite desirability {}\n", cell(r.desirability, 4)));
      if (!o->in.json.empty()) {
        io::write_json(o->in.json, {{"optimum", point},
                                    {"responses", list},
                                    {"desirability", r.desirability},
                                    {"evaluations", r.evaluations},
                                    {"method", r.method}});
      }
      return 0;
    };
  });
}

}  // namespace

void add_doe_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("doe", "Design of experiments: design, analyze, predict, solve, optimize");
  command->require_subcommand(1);
  add_design(command, action);
  add_analyze(command, action);
  add_predict(command, action);
  add_solve(command, action);
  add_optimize(command, action);
  add_doe_run_command(command, globals, action);
  add_doe_sensitivity_commands(command, action);
}

}  // namespace bfsi::cli
