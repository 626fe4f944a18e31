// bfsi run CASE: one simulation, into its run folder (case.resolved.toml, log.txt, history.csv,
// summary.json, plots/). A failed run still leaves its summary with the diagnosis.
#include <fmt/format.h>

#include <chrono>

#include "cli/commands.hpp"
#include "cli/file_kind.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "io/files.hpp"
#include "io/run_folder.hpp"
#include "report/run_report.hpp"
#include "sim/case_schema.hpp"
#include "sim/scenario.hpp"
#include "version.hpp"

namespace bfsi::cli {

int run_case(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  require_file_kind(file, "case", "bfsi run");
  const io::Case config = sim::case_schema().load_file(file, overrides);
  if (!config.contains("case.scenario")) throw core::InputError(file + ": this build of bfsi has no scenario to run");
  const sim::Scenario& scenario = sim::find_scenario(config.string("case.scenario"));
  // Everything is checked before the run folder is made: a bad case leaves no folder behind and an
  // earlier run's folder untouched.
  const auto root = io::default_run_folder(file, out);
  io::check_run_folder(root);
  if (scenario.validate) scenario.validate(config);
  const io::RunFolder folder(root, config);
  auto log = core::logger("run");
  log->info("{}: scenario {} -> {}", file, scenario.name, folder.root().string());

  nlohmann::json summary;
  summary["case"] =
      config.string("case.name").empty() ? std::filesystem::path(file).stem().string() : config.string("case.name");
  summary["scenario"] = scenario.name;
  summary["bfsi_version"] = bfsi::kVersion;
  summary["case_file"] = file;
  summary["overrides"] = overrides;
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  core::install_interrupt_handlers();
  try {
    summary["responses"] = scenario.run(config, folder);
    summary["status"] = "ok";
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["wall_time_s"] = wall();
    io::write_json(folder.file("summary.json"), summary);
    log->error("{}", e.what());
    throw;
  }
  summary["wall_time_s"] = wall();
  if (const int signal = core::interrupt_signal(); signal != 0) {
    // Stopped by SIGINT / SIGTERM after a whole step: the summary says so, its responses cover the
    // steps done, and the exit code is the shell's 128 + signal.
    summary["status"] = "interrupted";
    summary["signal"] = signal;
    io::write_json(folder.file("summary.json"), summary);
    report::write_run_report(folder.root());
    log->warn("interrupted by signal {} after {} s; summary.json is marked interrupted", signal, wall());
    return 128 + signal;
  }
  io::write_json(folder.file("summary.json"), summary);
  const auto report = report::write_run_report(folder.root());
  log->info("done in {:.3f} s: {}", wall(), report.string());
  return 0;
}

void add_run_command(CLI::App& app, Globals& globals, Action& action) {
  add_case_command(app, globals, action, "run", "Run one simulation case into its run folder (out/<case>/ or --out)",
                   "Case file (TOML)", "strip.length=0.5", &run_case);
}

}  // namespace bfsi::cli
