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

namespace {

/// The folder of the study's run `index` at `value`.
std::filesystem::path study_run_folder(const std::filesystem::path& root, std::size_t index, double value) {
  return root / "runs" / fmt::format("{:02d}_{}", index, core::format_number(value));
}

}  // namespace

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
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::vector<std::string> sets = study.strings("study.set");
    sets.push_back(fmt::format("{}={}", key, core::format_number(values[i])));
    case_schema.load_file(base, sets);
    batch.push_back({base, sets, study_run_folder(root, i, values[i])});
  }
  io::write_atomic(root / "study.resolved.toml", resolved_for_folder(study, file, "study.name", "study.base", root));
  const auto results = run_batch(batch, jobs, "study");

  const auto& responses = study.strings("study.responses");
  std::vector<std::string> header = {key, "status"};
  header.insert(header.end(), responses.begin(), responses.end());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    std::vector<std::string> row = {core::format_number(values[i]),
                                    results[i].ok ? "ok" : "failed: " + results[i].error};
    for (const auto& name : responses) {
      const auto& r = results[i].summary.value("responses", nlohmann::json::object());
      row.push_back(r.contains(name) && r[name].is_number() ? core::format_number(r[name].get<double>()) : "");
    }
    rows.push_back(std::move(row));
  }
  io::write_atomic(root / "results.csv", io::CsvTable(header, rows).to_csv());
  const auto page = write_study_report(root);
  std::size_t failed = 0;
  for (const auto& r : results) failed += r.ok ? 0 : 1;
  log->info("study: {} runs, {} failed; {}", results.size(), failed, page.string());
  return failed == 0 ? 0 : 1;
}

std::filesystem::path write_study_report(const std::filesystem::path& root) {
  const io::Case study = study_schema().load_file(root / "study.resolved.toml");
  const io::CsvTable table = io::CsvTable::read(root / "results.csv");
  const std::string& key = study.string("study.key");
  const auto& values = study.reals("study.values");
  const auto& labels = study.strings("study.labels");
  std::vector<std::filesystem::path> folders;
  std::vector<std::string> legend;
  for (std::size_t i = 0; i < values.size(); ++i) {
    folders.push_back(study_run_folder(root, i, values[i]));
    legend.push_back(i < labels.size() ? labels[i] : fmt::format("{} = {}", key, core::format_number(values[i])));
  }
  const auto& header = table.header();
  std::string page = fmt::format("# Study: {}\n\nBase case `{}`, key `{}`.\n\n", study.string("study.name"),
                                 study.string("study.base"), key);
  page += "| " + fmt::format("{}", fmt::join(header, " | ")) + " |\n|";
  for (std::size_t i = 0; i < header.size(); ++i) page += "---|";
  page += "\n";
  for (std::size_t r = 0; r < table.n_rows(); ++r) {
    // The page shows 4 significant digits; results.csv keeps every digit.
    std::vector<std::string> shown;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& cell = table.cell(r, c);
      shown.push_back(c >= 2 && !cell.empty() ? core::format_significant(std::stod(cell), 4) : cell);
    }
    page += "| " + fmt::format("{}", fmt::join(shown, " | ")) + " |\n";
  }
  for (const auto& column : study.strings("study.plots")) {
    report::write_overlay(folders, legend, column, fmt::format("{} for each {}", column, key),
                          root / "plots" / (column + "_overlay"));
    page += fmt::format("\n![{0}](plots/{0}_overlay.png)\n", column);
  }
  const auto path = root / "report.md";
  io::write_atomic(path, page);
  return path;
}

}  // namespace bfsi::cli
