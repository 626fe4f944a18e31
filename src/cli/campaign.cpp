// DOE campaigns: design -> parallel, resumable runs -> results.csv -> analysis -> report.
#include "cli/campaign.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cli/batch.hpp"
#include "cli/campaign_sensitivity.hpp"
#include "cli/file_kind.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "doe/analysis.hpp"
#include "doe/design_builder.hpp"
#include "io/files.hpp"
#include "report/doe_charts.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::cli {
namespace {

struct FactorKey {
  doe::Factor factor;
  std::string key;
};

std::vector<FactorKey> factors_of(const io::Case& campaign, const io::Schema& case_schema) {
  std::vector<FactorKey> factors;
  for (const auto& table : campaign.tables("campaign.factor")) {
    FactorKey f{doe::factor_from_table(table), table.string("key")};
    if (case_schema.find(f.key) == nullptr) throw core::InputError(table.describe("key", "not a key of a case file"));
    if (!f.factor.has_range()) throw core::InputError(table.describe("name", "needs low and high, or levels"));
    factors.push_back(std::move(f));
  }
  return factors;
}

std::vector<std::string> overrides_at(const std::vector<std::string>& common, const std::vector<FactorKey>& factors,
                                      const std::vector<double>& natural) {
  std::vector<std::string> sets = common;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    sets.push_back(fmt::format("{}={}", factors[k].key, core::format_number(natural[k])));
  }
  return sets;
}

double response_of(const BatchResult& result, const std::string& name) {
  const auto responses = result.summary.value("responses", nlohmann::json::object());
  if (!result.ok || !responses.contains(name) || !responses[name].is_number()) return std::nan("");
  return responses[name].get<double>();
}

/// The design of the campaign (deterministic: a random design draws from campaign.seed).
doe::Design design_of(const io::Case& campaign, const std::vector<FactorKey>& factors) {
  doe::DesignSpec spec;
  spec.type = campaign.string("campaign.design");
  for (const auto& f : factors) spec.factors.push_back(f.factor);
  spec.options.replicates = static_cast<int>(campaign.integer("campaign.replicates"));
  spec.options.center_points = static_cast<int>(campaign.integer("campaign.center_points"));
  spec.options.randomize = campaign.boolean("campaign.randomize");
  spec.options.seed = static_cast<std::uint64_t>(campaign.integer("campaign.seed"));
  spec.array = campaign.string("campaign.array");
  spec.runs = static_cast<std::size_t>(campaign.integer("campaign.runs"));
  spec.fraction = static_cast<std::size_t>(campaign.integer("campaign.fraction"));
  set_sensitivity_spec(campaign, spec);
  return doe::build_design(spec);
}

double number_or_nan(const std::string& text) {
  return text.empty() ? std::nan("") : std::stod(text);
}

}  // namespace

io::Schema campaign_schema() {
  io::Schema schema;
  schema.section("campaign", "A DOE campaign: a base case, factors on case keys, a design, responses.");
  schema.add_string("campaign.name", "").doc("Name in reports; empty: the campaign file's name");
  schema.add_string("campaign.base", "").required().doc("Base case file, relative to the campaign file");
  schema.add_string("campaign.design", doe::design_types().name(doe::DesignType::full_factorial))
      .choices(doe::design_types())
      .doc("Design type");
  schema.add_integer("campaign.replicates", 1).range(1, 100).doc("Replicates of the design");
  schema.add_integer("campaign.center_points", 0).range(0, 100).doc("Centre points");
  schema.add_bool("campaign.randomize", false).doc("Randomise the run order");
  schema.add_integer("campaign.seed", 1).min(0).doc("Seed of randomised and random designs");
  schema.add_string("campaign.array", "").doc("Taguchi array, e.g. L8");
  schema.add_integer("campaign.runs", 0).range(0, 100000).doc("Runs of Plackett-Burman, LHS, Sobol, Halton designs");
  schema.add_integer("campaign.fraction", 0).range(0, 10).doc("p of a 2^(k-p) fractional factorial");
  schema.add_strings("campaign.set", {}).doc("Overrides (key=value) applied to every run");
  schema.add_strings("campaign.responses", {"theta_max_deg"}).min_size(1).doc("summary.json responses analysed");
  schema.add_string("campaign.model", "2fi").doc("Model fitted to each response (linear, 2fi, quadratic, full, terms)");
  schema.add_bool("campaign.nominal", true)
      .doc("One more run at the centre of the factor ranges, checked against the model");
  io::Schema factor = doe::factor_schema();
  add_sensitivity_keys(schema, factor);
  factor.add_string("key", "").required().doc("Case key the factor sets (e.g. strip.length)");
  schema.add_table_array("campaign.factor", factor).min_size(1).doc("The factors");
  io::Schema check;
  check.add_reals("values", {}).min_size(1).doc("Natural value of each factor, in the order of the factors");
  schema.add_table_array("campaign.check", check).doc("Check points: simulated and compared with the model");
  return schema;
}

int run_campaign(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs) {
  auto log = core::logger("campaign");
  require_file_kind(file, "campaign", "bfsi doe run");
  const io::Case campaign = campaign_schema().load_file(file, overrides);
  const io::Schema case_schema = sim::case_schema();
  const auto dir = std::filesystem::path(file).parent_path();
  const std::string base = (dir / campaign.string("campaign.base")).lexically_normal().string();
  const auto factors = factors_of(campaign, case_schema);
  const auto& common = campaign.strings("campaign.set");
  case_schema.load_file(base, common);  // the base case must be valid before anything runs

  const doe::Design design = design_of(campaign, factors);

  const std::filesystem::path root =
      out.empty() ? std::filesystem::path("out") / std::filesystem::path(file).stem() : std::filesystem::path(out);
  io::write_atomic(root / "campaign.resolved.toml",
                   resolved_for_folder(campaign, file, "campaign.name", "campaign.base", root));
  io::write_atomic(root / "design.csv", design.to_table().to_csv());

  // The design runs, then the nominal point and the check points.
  std::vector<BatchJob> batch;
  std::vector<std::vector<double>> points;
  std::vector<std::string> kinds;
  for (std::size_t r = 0; r < design.n_runs(); ++r) {
    std::vector<double> natural(factors.size());
    for (std::size_t k = 0; k < factors.size(); ++k)
      natural[k] = design.natural(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k));
    const auto sets = overrides_at(common, factors, natural);
    case_schema.load_file(base, sets);
    batch.push_back({base, sets, root / "runs" / fmt::format("run_{:03d}", r + 1)});
    points.push_back(natural);
    kinds.emplace_back("design");
  }
  std::vector<std::vector<double>> extra;
  if (campaign.boolean("campaign.nominal")) {
    std::vector<double> centre;
    for (const auto& f : factors) centre.push_back(f.factor.to_natural(0.0));
    extra.push_back(centre);
  }
  for (const auto& check : campaign.tables("campaign.check")) {
    if (check.reals("values").size() != factors.size()) {
      throw core::InputError(check.describe("values", fmt::format("needs {} values, one per factor", factors.size())));
    }
    extra.push_back(check.reals("values"));
  }
  for (std::size_t c = 0; c < extra.size(); ++c) {
    const auto sets = overrides_at(common, factors, extra[c]);
    case_schema.load_file(base, sets);
    const bool nominal = campaign.boolean("campaign.nominal") && c == 0;
    batch.push_back({base, sets, root / "runs" / (nominal ? std::string("nominal") : fmt::format("check_{:02d}", c))});
    points.push_back(extra[c]);
    kinds.emplace_back(nominal ? "nominal" : "check");
  }

  log->info("{}: {} design runs + {} checks of {} -> {}", file, design.n_runs(), extra.size(), base, root.string());
  const auto results = run_batch(batch, jobs, "campaign");

  // results.csv: the design table, each run's status and responses.
  const auto& responses = campaign.strings("campaign.responses");
  std::vector<std::string> header = {"run", "kind", "status"};
  for (const auto& f : factors) header.push_back(f.factor.name);
  for (const auto& f : factors) header.push_back(f.factor.name + "_coded");
  header.insert(header.end(), responses.begin(), responses.end());
  std::vector<std::vector<std::string>> rows;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    std::vector<std::string> row = {batch[i].folder.filename().string(), kinds[i],
                                    results[i].ok ? "ok" : "failed: " + results[i].error};
    failed += results[i].ok ? 0 : 1;
    for (double v : points[i]) row.push_back(core::format_number(v));
    for (std::size_t k = 0; k < factors.size(); ++k)
      row.push_back(core::format_number(factors[k].factor.to_coded(points[i][k])));
    for (const auto& name : responses) {
      const double v = response_of(results[i], name);
      row.push_back(std::isfinite(v) ? core::format_number(v) : "");
    }
    rows.push_back(std::move(row));
  }
  io::write_atomic(root / "results.csv", io::CsvTable(header, rows).to_csv());

  write_campaign_report(root);
  log->info("campaign: {} runs, {} failed; report {}", batch.size(), failed, (root / "report.md").string());
  return failed == 0 ? 0 : 1;
}

std::filesystem::path write_campaign_report(const std::filesystem::path& root) {
  auto log = core::logger("campaign");
  const std::string resolved = (root / "campaign.resolved.toml").string();
  const io::Case campaign = campaign_schema().load_file(resolved);
  const auto factors = factors_of(campaign, sim::case_schema());
  const doe::Design design = design_of(campaign, factors);
  const io::CsvTable results = io::CsvTable::read(root / "results.csv");
  const auto& responses = campaign.strings("campaign.responses");
  const std::size_t run_column = results.column("run"), kind_column = results.column("kind"),
                    status_column = results.column("status");
  std::vector<std::size_t> factor_columns;
  for (const auto& f : factors) factor_columns.push_back(results.column(f.factor.name));
  std::vector<std::vector<std::string>> design_rows;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < results.n_rows(); ++i) {
    failed += results.cell(i, status_column) == "ok" ? 0 : 1;
    if (results.cell(i, kind_column) != "design") continue;
    std::vector<std::string> row;
    for (std::size_t c = 0; c < results.n_columns(); ++c) row.push_back(results.cell(i, c));
    design_rows.push_back(std::move(row));
  }
  const std::size_t n_runs = results.n_rows();

  // Analysis of each response on the design runs; the model predicts the nominal and check points.
  const io::CsvTable design_table(results.header(), design_rows, results.source());
  std::string page = fmt::format("# DOE campaign: {}\n\nBase case `{}`, design `{}` ({} runs), model `{}`.\n\n",
                                 campaign.string("campaign.name"), campaign.string("campaign.base"), design.type,
                                 design.n_runs(), campaign.string("campaign.model"));
  page +=
      fmt::format("Runs: {} ok, {} failed. Results: `results.csv`; each run in `runs/`.\n\n", n_runs - failed, failed);
  std::vector<std::vector<std::string>> check_rows;
  nlohmann::json summary = {{"runs", n_runs}, {"failed", failed}, {"responses", nlohmann::json::object()}};
  for (const auto& name : responses) {
    doe::AnalysisOptions options;
    options.response = name;
    options.model = campaign.string("campaign.model");
    for (const auto& f : factors) options.factors.push_back(f.factor);
    doe::Analysis analysis;
    try {
      analysis = doe::analyze(design_table, options);
    } catch (const core::InputError& e) {
      log->warn("{}: cannot analyse {}: {}", resolved, name, e.what());
      page += fmt::format("## {}\n\nNot analysed: {}\n\n", name, e.what());
      continue;
    }
    const auto folder = root / "analysis" / name;
    io::write_atomic(folder / "analysis.txt", doe::to_text(analysis));
    io::write_json(folder / "analysis.json", doe::to_json(analysis));
    const auto charts = report::write_doe_charts(analysis, folder);
    // A saturated model (as many terms as runs) leaves no residual degree of freedom: no adjusted R^2.
    const std::string adjusted =
        analysis.fit.df_residual > 0 ? core::format_significant(analysis.fit.adj_r2, 4) : "n/a (saturated model)";
    page += fmt::format("## {}\n\nR^2 = {}, adjusted R^2 = {}. Full analysis: `analysis/{}/analysis.txt`.\n\n", name,
                        core::format_significant(analysis.fit.r2, 4), adjusted, name);
    page += "| term | coefficient (coded) |\n|---|---|\n";
    for (const auto& c : analysis.fit.coefficients) {
      page += fmt::format("| {} | {} |\n", c.term, core::format_significant(c.estimate, 4));
    }
    page += "\n";
    for (const auto& chart : charts) {
      if (chart.extension() == ".png") {
        page += fmt::format("![{}]({})\n\n", chart.stem().string(), std::filesystem::relative(chart, root).string());
      }
    }
    nlohmann::json checks = nlohmann::json::array();
    const std::size_t response_column = results.column(name);
    for (std::size_t i = 0; i < n_runs; ++i) {
      if (results.cell(i, kind_column) == "design") continue;
      Vector coded(static_cast<Eigen::Index>(factors.size()));
      for (std::size_t k = 0; k < factors.size(); ++k) {
        coded[static_cast<Eigen::Index>(k)] =
            factors[k].factor.to_coded(number_or_nan(results.cell(i, factor_columns[k])));
      }
      const double predicted = doe::predict(analysis.fit, coded).value;
      const double simulated =
          results.cell(i, status_column) == "ok" ? number_or_nan(results.cell(i, response_column)) : std::nan("");
      const double error =
          std::isfinite(simulated) && simulated != 0 ? 100.0 * (predicted - simulated) / simulated : std::nan("");
      const std::string& run = results.cell(i, run_column);
      check_rows.push_back({run, name, core::format_number(simulated), core::format_number(predicted),
                            std::isfinite(error) ? core::format_number(error) : ""});
      checks.push_back({{"run", run}, {"simulated", simulated}, {"predicted", predicted}, {"error_percent", error}});
    }
    summary["responses"][name] = {{"r2", analysis.fit.r2}, {"adj_r2", analysis.fit.adj_r2}, {"checks", checks}};
  }
  page += sensitivity_section(campaign, design, design_table, root, summary);
  if (!check_rows.empty()) {
    io::write_atomic(root / "checks.csv",
                     io::CsvTable({"run", "response", "simulated", "predicted", "error_percent"}, check_rows).to_csv());
    page += "## Model against simulation\n\n| run | response | simulated | model | error % |\n|---|---|---|---|---|\n";
    for (const auto& r : check_rows) {
      const auto number = [](const std::string& text) {
        return text.empty() ? std::string("n/a") : core::format_significant(std::stod(text), 4);
      };
      page += fmt::format("| {} | {} | {} | {} | {} |\n", r[0], r[1], number(r[2]), number(r[3]),
                          r[4].empty() ? std::string("n/a") : fmt::format("{:+.2f}", std::stod(r[4])));
    }
  }
  io::write_json(root / "summary.json", summary);
  const auto path = root / "report.md";
  io::write_atomic(path, page);
  return path;
}

void add_doe_run_command(CLI::App* doe, Globals& globals, Action& action) {
  auto* command = doe->add_subcommand("run", "Run a DOE campaign: design, parallel resumable runs, analysis, report");
  auto file = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  command->add_option("CAMPAIGN", *file, "Campaign file (TOML with a [campaign] section)")->required();
  command->add_option("--set", globals.overrides, "Override a key of the campaign file (repeatable)");
  command->add_option("--out", globals.out, "Campaign folder (default out/<campaign file name>)");
  command->add_option("-j,--jobs", *jobs, "Runs at a time (default: one per core)")->check(CLI::NonNegativeNumber);
  command->callback([&globals, &action, file, jobs] {
    action = [&globals, file, jobs] { return run_campaign(*file, globals.overrides, globals.out, *jobs); };
  });
}

}  // namespace bfsi::cli
