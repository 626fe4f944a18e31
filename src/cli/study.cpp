// One-factor studies: a base case swept over the values of one key, run in parallel.
#include "cli/study.hpp"

#include <fmt/format.h>

#include "cli/batch.hpp"
#include "cli/file_kind.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "io/files.hpp"
#include "report/run_report.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::cli {

io::Schema study_schema() {
  io::Schema schema;
  schema.section("study", "A one-factor study: the base case run once per value of one key.");
  schema.add_string("study.name", "").doc("Name in reports; empty: the study file's name");
  schema.add_string("study.base", "").required().doc("Base case file, relative to the study file");
  schema.add_string("study.key", "").required().doc("The case key swept, e.g. body.cg_from_nose");
  schema.add_reals("study.values", {}).min_size(1).doc("Values of the key, one run each");
  schema.add_strings("study.labels", {}).doc("Legend of each value; empty: key = value");
  schema.add_strings("study.set", {}).doc("Overrides (key=value) applied to every run");
  schema.add_strings("study.plots", {"pitch_deg"}).doc("history.csv columns overlaid, one plot each");
  schema
      .add_strings("study.responses",
                   {"theta_max_deg", "theta_amplitude_deg", "frequency_hz", "max_angular_acceleration_rad_s2"})
      .doc("summary.json responses tabulated in results.csv");
  return schema;
}

int run_study(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs) {
  auto log = core::logger("study");
  require_file_kind(file, "study", "bfsi study");
  const io::Case study = study_schema().load_file(file, overrides);
  const auto study_dir = std::filesystem::path(file).parent_path();
  const std::string base = (study_dir / study.string("study.base")).lexically_normal().string();
  const std::string& key = study.string("study.key");
  // Validate the base case with every value before running anything.
  const io::Schema case_schema = sim::case_schema();
  if (case_schema.find(key) == nullptr) throw core::InputError(study.describe("study.key", "not a key of a case file"));
  const auto& values = study.reals("study.values");
  const auto& labels = study.strings("study.labels");
  if (!labels.empty() && labels.size() != values.size()) {
    throw core::InputError(study.describe("study.labels", "needs one label per value"));
  }
  const std::filesystem::path root =
      out.empty() ? std::filesystem::path("out") / std::filesystem::path(file).stem() : std::filesystem::path(out);
  std::vector<BatchJob> batch;
  std::vector<std::string> legend;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::vector<std::string> sets = study.strings("study.set");
    sets.push_back(fmt::format("{}={}", key, core::format_number(values[i])));
    case_schema.load_file(base, sets);
    batch.push_back({base, sets, root / "runs" / fmt::format("{:02d}_{}", i, core::format_number(values[i]))});
    legend.push_back(labels.empty() ? fmt::format("{} = {}", key, core::format_number(values[i])) : labels[i]);
  }
  io::write_atomic(root / "study.resolved.toml", study.to_toml());
  const auto results = run_batch(batch, jobs, "study");

  const auto& responses = study.strings("study.responses");
  std::vector<std::string> header = {key, "status"};
  header.insert(header.end(), responses.begin(), responses.end());
  std::vector<std::vector<std::string>> rows;
  std::vector<std::filesystem::path> folders;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    std::vector<std::string> row = {core::format_number(values[i]),
                                    results[i].ok ? "ok" : "failed: " + results[i].error};
    for (const auto& name : responses) {
      const auto& r = results[i].summary.value("responses", nlohmann::json::object());
      row.push_back(r.contains(name) && r[name].is_number() ? core::format_number(r[name].get<double>()) : "");
    }
    rows.push_back(std::move(row));
    folders.push_back(batch[i].folder);
  }
  const io::CsvTable table(header, rows);
  io::write_atomic(root / "results.csv", table.to_csv());
  std::string page = fmt::format("# Study: {}\n\nBase case `{}`, key `{}`.\n\n",
                                 std::filesystem::path(file).stem().string(), base, key);
  page += "| " + fmt::format("{}", fmt::join(header, " | ")) + " |\n|" + std::string();
  for (std::size_t i = 0; i < header.size(); ++i) page += "---|";
  page += "\n";
  for (const auto& row : rows) {
    // The page shows 4 significant digits; results.csv keeps every digit.
    std::vector<std::string> shown = row;
    for (std::size_t c = 2; c < shown.size(); ++c) {
      if (!shown[c].empty()) shown[c] = core::format_significant(std::stod(shown[c]), 4);
    }
    page += "| " + fmt::format("{}", fmt::join(shown, " | ")) + " |\n";
  }
  for (const auto& column : study.strings("study.plots")) {
    report::write_overlay(folders, legend, column, fmt::format("{} for each {}", column, key),
                          root / "plots" / (column + "_overlay"));
    page += fmt::format("\n![{0}](plots/{0}_overlay.png)\n", column);
  }
  io::write_atomic(root / "report.md", page);
  std::size_t failed = 0;
  for (const auto& r : results) failed += r.ok ? 0 : 1;
  log->info("study: {} runs, {} failed; {}", results.size(), failed, (root / "report.md").string());
  return failed == 0 ? 0 : 1;
}

}  // namespace bfsi::cli
