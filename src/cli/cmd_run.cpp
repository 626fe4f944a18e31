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
#include "sim/run_checkpoint.hpp"
#include "sim/scenario.hpp"
#include "version.hpp"

namespace bfsi::cli {

namespace {

int run_case(const std::string& file, const std::vector<std::string>& overrides, const std::string& out,
             const std::string& restart) {
  require_file_kind(file, "case", "bfsi run");
  const io::Case config = sim::case_schema().load_file(file, overrides);
  if (!config.contains("case.scenario")) throw core::InputError(file + ": this build of bfsi has no scenario to run");
  const sim::Scenario& scenario = sim::find_scenario(config.string("case.scenario"));
  // Everything is checked before the run folder is made: a bad case leaves no folder behind and an
  // earlier run's folder untouched. A restart continues in its folder, whose checkpoint must be of this case.
  const std::filesystem::path root =
      restart.empty() ? io::default_run_folder(file, out) : std::filesystem::path(restart);
  if (!restart.empty()) {
    if (!out.empty() && std::filesystem::weakly_canonical(out) != std::filesystem::weakly_canonical(restart)) {
      throw core::InputError(
          fmt::format("--restart {} continues the run in its folder; --out {} names another one", restart, out));
    }
    if (const std::string refusal = sim::restart_refusal(config, root); !refusal.empty()) {
      throw core::InputError("--restart: " + refusal);
    }
  }
  const io::ExistingRun policy = restart.empty() ? io::existing_run_policy() : io::ExistingRun::resume;
  io::check_run_folder(root, policy);
  if (scenario.validate) scenario.validate(config);
  const io::RunFolder folder(root, config, policy);
  auto log = core::logger("run");
  log->info("{}: scenario {} -> {}", file, scenario.name, folder.root().string());

  nlohmann::json summary;
  summary["case"] =
      config.string("case.name").empty() ? std::filesystem::path(file).stem().string() : config.string("case.name");
  summary["scenario"] = scenario.name;
  summary["bfsi_version"] = bfsi::kVersion;
  summary["case_file"] = file;
  summary["overrides"] = overrides;
  if (!restart.empty()) summary["restarted"] = true;  // from the checkpoint: wall_time_s is this part's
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

}  // namespace

void add_run_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("run", "Run one simulation case into its run folder (out/<case>/ or --out)");
  auto file = std::make_shared<std::string>();
  auto restart = std::make_shared<std::string>();
  command->add_option("CASE", *file, "Case file (TOML)")->required();
  command->add_option("--set", globals.overrides, "Override a key: --set strip.length=0.5 (repeatable)");
  command->add_option("--out", globals.out, "Run folder (default out/<case file name>)");
  command->add_flag("--force", globals.force, "Replace the results of an earlier run in the run folder");
  command->add_option("--restart", *restart,
                      "Continue the run in DIR from its checkpoint.bin (the same case; raise simulation.end_time to "
                      "go further)");
  command->callback([&globals, &action, file, restart] {
    action = [&globals, file, restart] {
      io::set_existing_run_policy(globals.force ? io::ExistingRun::replace : io::ExistingRun::refuse);
      return run_case(*file, globals.overrides, globals.out, *restart);
    };
  });
}

}  // namespace bfsi::cli
