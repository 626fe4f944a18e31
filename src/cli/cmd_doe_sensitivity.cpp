// bfsi doe sensitivity | uncertainty: Sobol' indices and Morris screening of runs or of a polynomial surrogate,
// and the propagation of factor distributions to a response with the probability that a limit is exceeded.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/campaign.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "doe/analysis.hpp"
#include "doe/polynomial_sobol.hpp"
#include "doe/sensitivity_analysis.hpp"
#include "doe/sensitivity_design.hpp"
#include "doe/surrogate.hpp"
#include "io/files.hpp"
#include "report/sensitivity_charts.hpp"

namespace bfsi::cli {
namespace {

// Where the runs or the surrogate come from, shared by both commands.
struct Source {
  std::string data;
  std::vector<std::string> responses;
  std::string model;
  std::string surrogate;
  std::vector<std::string> factors;
  std::string factors_file;
  double confidence = 0.95;
  std::size_t bootstrap = 1000;
  std::uint64_t seed = 1;
  std::size_t samples = 4096;
  std::string json, plots;
};

void add_source_options(CLI::App* command, Source& s) {
  command->add_option("DATA", s.data, "CSV of runs with NAME and NAME_coded columns (a campaign's results.csv)");
  command->add_option("-r,--response", s.responses, "Response column(s)")->delimiter(',');
  command->add_option("-m,--model", s.model,
                      "Fit this model to DATA and use it as the surrogate (linear, 2fi, quadratic, ...)");
  command->add_option("-f,--factors", s.factors,
                      "Factor columns of DATA for --model: NAME or NAME=LOW:HIGH (default: NAME_coded columns)");
  command->add_option("--factors-file", s.factors_file, "TOML file of [[factor]] tables for --model");
  command->add_option("--surrogate", s.surrogate, "Polynomial surrogate file ([[factor]] and [surrogate] tables)");
  command
      ->add_option("--samples", s.samples, "Base points N of a sampled surrogate (Saltelli) or samples (uncertainty)")
      ->capture_default_str()
      ->check(CLI::Range(2, 10'000'000));
  command->add_option("--confidence", s.confidence, "Level of the intervals")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 0.9999));
  command->add_option("--seed", s.seed, "Seed of the samples and of the bootstrap")->capture_default_str();
  command->add_option("--json", s.json, "Also write the results as JSON to this file");
  command->add_option("--plots", s.plots,
                      "Write the charts (PNG and SVG) into this folder (one subfolder per response)");
}

bool uses_surrogate(const Source& s) {
  return !s.surrogate.empty() || !s.model.empty();
}

std::vector<doe::Surrogate> surrogates_of(const Source& s) {
  if (!s.surrogate.empty()) {
    if (!s.data.empty())
      throw core::InputError("give either DATA (with --model to fit one) or --surrogate FILE, not both");
    return {doe::load_surrogate(s.surrogate)};
  }
  if (s.data.empty()) throw core::InputError("--model needs DATA.csv to fit");
  if (s.responses.empty()) throw core::InputError("name the response column (--response NAME)");
  const io::CsvTable table = io::CsvTable::read(s.data);
  std::vector<doe::Surrogate> out;
  for (const auto& response : s.responses) {
    doe::AnalysisOptions options;
    options.response = response;
    options.model = s.model;
    options.fit_summary = false;
    if (!s.factors_file.empty()) options.factors = doe::load_factors(s.factors_file);
    for (auto& f : doe::parse_factors(s.factors)) options.factors.push_back(std::move(f));
    out.push_back(doe::make_surrogate(doe::analyze(table, options).fit, response));
  }
  return out;
}

void print(const std::string& text) {
  std::fputs(text.c_str(), stdout);
}

doe::SobolOptions sobol_options(const Source& s) {
  return {s.bootstrap, s.confidence, s.seed};
}

void write_outputs(const Source& s, const nlohmann::json& doc) {
  if (!s.json.empty()) io::write_json(s.json, doc);
}

int run_sensitivity(const Source& s, const std::string& method_name, bool second_order) {
  nlohmann::json doc = {{"results", nlohmann::json::array()}};
  if (uses_surrogate(s)) {
    for (const auto& surrogate : surrogates_of(s)) {
      const auto exact = doe::polynomial_sobol_indices(surrogate.model, surrogate.beta);
      const auto sampled =
          doe::sampled_polynomial_indices(surrogate.model, surrogate.beta, s.samples, second_order, sobol_options(s));
      print(fmt::format("== {} (surrogate {}) ==\n", surrogate.response, surrogate.model.spec()));
      print(doe::comparison_text(exact, sampled));
      doc["results"].push_back({{"response", surrogate.response},
                                {"surrogate", surrogate.model.spec()},
                                {"comparison", doe::comparison_json(exact, sampled)}});
      if (!s.plots.empty()) {
        doe::SensitivityResult result;
        result.response = surrogate.response;
        result.sobol = sampled;
        report::write_sensitivity_charts(result, {}, std::filesystem::path(s.plots) / surrogate.response);
        const auto folder = std::filesystem::path(s.plots) / surrogate.response;
        report::sobol_chart(exact, surrogate.response + " (analytic)").save_png_svg(folder / "sobol_analytic");
      }
    }
    write_outputs(s, doc);
    return 0;
  }
  if (s.data.empty())
    throw core::InputError("give DATA.csv with --response, or --surrogate FILE.toml (or DATA with --model)");
  if (s.responses.empty()) throw core::InputError("name the response column (--response NAME)");
  const io::CsvTable table = doe::design_runs(io::CsvTable::read(s.data));
  const doe::RunTable runs = doe::read_run_table(table);
  const auto method = doe::parse_sensitivity_method(method_name);
  for (const auto& response : s.responses) {
    const auto result = doe::analyze_sensitivity(runs.coded, doe::response_column(table, response), runs.factors,
                                                 response, method, sobol_options(s), {});
    print(doe::to_text(result));
    doc["results"].push_back(doe::to_json(result));
    if (!s.plots.empty()) report::write_sensitivity_charts(result, {}, std::filesystem::path(s.plots) / response);
  }
  write_outputs(s, doc);
  return 0;
}

int run_uncertainty(const Source& s, const std::vector<std::string>& dist_specs, const std::string& sampling,
                    const std::vector<std::string>& limit_specs) {
  std::vector<doe::Limit> limits;
  for (const auto& l : limit_specs) limits.push_back(doe::parse_limit(l));
  nlohmann::json doc = {{"results", nlohmann::json::array()}};
  auto finish = [&](const std::string& response, const std::vector<double>& values, nlohmann::json extra) {
    doe::SensitivityResult result;
    result.response = response;
    result.values = values;
    result.uncertainty = doe::summarize(response, values, limits, s.confidence);
    print(doe::to_text(*result.uncertainty));
    auto entry = doe::to_json(*result.uncertainty);
    entry["response"] = response;
    entry.update(extra);
    doc["results"].push_back(entry);
    if (!s.plots.empty()) report::write_sensitivity_charts(result, limits, std::filesystem::path(s.plots) / response);
  };
  if (!uses_surrogate(s)) {
    if (!dist_specs.empty())
      throw core::InputError("--dist needs a surrogate to sample (--surrogate, or DATA with --model)");
    if (s.data.empty())
      throw core::InputError("give DATA.csv with --response, or --surrogate FILE.toml (or DATA with --model)");
    if (s.responses.empty()) throw core::InputError("name the response column (--response NAME)");
    const io::CsvTable table = doe::design_runs(io::CsvTable::read(s.data));
    for (const auto& response : s.responses) {
      const Vector y = doe::response_column(table, response);
      finish(response, std::vector<double>(y.data(), y.data() + y.size()), {{"source", s.data}});
    }
    write_outputs(s, doc);
    return 0;
  }
  const auto method = doe::parse_sampling_method(sampling);
  for (const auto& surrogate : surrogates_of(s)) {
    std::vector<doe::Distribution> distributions;
    for (const auto& f : surrogate.factors) distributions.push_back(doe::uniform_over(f));
    std::vector<bool> given(surrogate.factors.size(), false);
    for (const auto& spec : dist_specs) {
      const auto [name, distribution] = doe::parse_distribution(spec);
      const std::size_t j = surrogate.factor_index(name);
      if (given[j]) throw core::InputError(fmt::format("--dist: factor '{}' is given twice", name));
      given[j] = true;
      distributions[j] = distribution;
    }
    const Matrix natural =
        doe::to_natural(doe::unit_sample(s.samples, surrogate.factors.size(), method, s.seed), distributions);
    Matrix coded(natural.rows(), natural.cols());
    std::size_t outside = 0;
    for (Eigen::Index i = 0; i < natural.rows(); ++i) {
      bool out = false;
      for (Eigen::Index j = 0; j < natural.cols(); ++j) {
        coded(i, j) = surrogate.factors[static_cast<std::size_t>(j)].to_coded(natural(i, j));
        out = out || std::abs(coded(i, j)) > 1.0 + 1e-9;
      }
      outside += out ? 1 : 0;
    }
    if (outside > 0) {
      core::logger("doe")->warn("{} of {} samples lie outside the surrogate's factor ranges: it extrapolates there",
                                outside, natural.rows());
    }
    const Vector y = surrogate.model.matrix(coded) * surrogate.beta;
    nlohmann::json inputs = nlohmann::json::array();
    for (std::size_t j = 0; j < distributions.size(); ++j)
      inputs.push_back({{"factor", surrogate.factors[j].name}, {"distribution", distributions[j].describe()}});
    print(fmt::format("== {} (surrogate {}, {} {} samples) ==\n", surrogate.response, surrogate.model.spec(), s.samples,
                      doe::to_string(method)));
    for (const auto& input : inputs)
      print(fmt::format("  {}: {}\n", input["factor"].get<std::string>(), input["distribution"].get<std::string>()));
    finish(surrogate.response, std::vector<double>(y.data(), y.data() + y.size()),
           {{"surrogate", surrogate.model.spec()},
            {"sampling", doe::to_string(method)},
            {"factors", inputs},
            {"outside_ranges", outside}});
  }
  write_outputs(s, doc);
  return 0;
}

}  // namespace

void add_doe_sensitivity_commands(CLI::App* doe_app, Action& action) {
  {
    auto* command = doe_app->add_subcommand(
        "sensitivity",
        "Sobol' indices (Saltelli sample) or Morris screening of runs; analytic and sampled indices of a surrogate");
    auto s = std::make_shared<Source>();
    auto method = std::make_shared<std::string>("auto");
    auto second = std::make_shared<bool>(false);
    add_source_options(command, *s);
    command->add_option("--method", *method, "auto | sobol | morris (auto: from the layout of the runs)")
        ->capture_default_str();
    command->add_option("--bootstrap", s->bootstrap, "Bootstrap resamples of the intervals")->capture_default_str();
    command->add_flag("--second-order", *second, "Sampled surrogate: also the second-order indices");
    command->callback([&action, s, method, second] {
      action = [s, method, second] { return run_sensitivity(*s, *method, *second); };
    });
  }
  {
    auto* command = doe_app->add_subcommand(
        "uncertainty",
        "Propagate factor distributions through a surrogate (or summarise sampled runs): mean, sd, "
        "quantiles, P(limit exceeded)");
    auto s = std::make_shared<Source>();
    auto dists = std::make_shared<std::vector<std::string>>();
    auto limits = std::make_shared<std::vector<std::string>>();
    auto sampling = std::make_shared<std::string>("qmc");
    s->samples = 100000;
    add_source_options(command, *s);
    command->add_option("--dist", *dists,
                        "NAME=normal:MEAN:SD, uniform:LOW:HIGH, lognormal:MEAN:SD, truncated_normal:MEAN:SD:LOW:HIGH "
                        "(repeatable; other factors uniform over their range)");
    command->add_option("--sampling", *sampling, "qmc (scrambled Sobol') or mc (Monte Carlo)")->capture_default_str();
    command->add_option("--limit", *limits,
                        "RESPONSE>VALUE or RESPONSE<VALUE: probability of exceeding it (repeatable)");
    command->callback([&action, s, dists, sampling, limits] {
      action = [s, dists, sampling, limits] { return run_uncertainty(*s, *dists, *sampling, *limits); };
    });
  }
}

}  // namespace bfsi::cli
