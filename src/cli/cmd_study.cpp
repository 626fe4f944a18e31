// bfsi study FILE: a one-factor sweep of a base case, run in parallel, histories overlaid.
#include "cli/commands.hpp"
#include "cli/study.hpp"

namespace bfsi::cli {

void add_study_command(CLI::App& app, Globals& globals, Action& action) {
  auto* command = app.add_subcommand("study", "Sweep one key of a base case (parallel runs, overlaid plots)");
  auto file = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  command->add_option("FILE", *file, "Study file (TOML with a [study] section)")->required();
  command->add_option("--set", globals.overrides, "Override a key of the study file (repeatable)");
  command->add_option("--out", globals.out, "Study folder (default out/<study file name>)");
  command->add_option("-j,--jobs", *jobs, "Runs at a time (default: one per core)")->check(CLI::NonNegativeNumber);
  command->callback([&globals, &action, file, jobs] {
    action = [&globals, file, jobs] { return run_study(*file, globals.overrides, globals.out, *jobs); };
  });
}

}  // namespace bfsi::cli
