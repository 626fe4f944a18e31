// The subcommands of the bfsi command, each registered on the CLI11 application by its own file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/run_folder.hpp"

namespace bfsi::cli {

/// What a subcommand leaves for main() to run once parsing has succeeded. It returns the exit code.
using Action = std::function<int()>;

/// Options shared by every subcommand.
struct Globals {
  std::vector<std::string> overrides;  ///< --set key=value
  std::string out;                     ///< --out DIR
  bool force = false;                  ///< --force: replace the earlier run in the run folder
};

/// Runs one case file (with --set overrides) into a run folder (--out, or the default); returns the
/// exit code.
using CaseRunner = int (*)(const std::string& file, const std::vector<std::string>& overrides, const std::string& out);

/// Registers a subcommand `name CASE [--set key=value]... [--out DIR]` that runs `runner`; `case_help`
/// describes the CASE argument and `set_example` is a key=value shown in the help of --set.
inline CLI::App* add_case_command(CLI::App& app, Globals& globals, Action& action, const std::string& name,
                                  const std::string& description, const std::string& case_help,
                                  const std::string& set_example, CaseRunner runner) {
  auto* command = app.add_subcommand(name, description);
  auto file = std::make_shared<std::string>();
  command->add_option("CASE", *file, case_help)->required();
  command->add_option("--set", globals.overrides, "Override a key: --set " + set_example + " (repeatable)");
  command->add_option("--out", globals.out, "Run folder (default out/<case file name>)");
  command->add_flag("--force", globals.force, "Replace the results of an earlier run in the run folder");
  command->callback([&globals, &action, file, runner] {
    action = [&globals, file, runner] {
      io::set_existing_run_policy(globals.force ? io::ExistingRun::replace : io::ExistingRun::refuse);
      return runner(*file, globals.overrides, globals.out);
    };
  });
  return command;
}

void add_check_command(CLI::App& app, Globals& globals, Action& action);
void add_mesh_command(CLI::App& app, Globals& globals, Action& action);
void add_flow_command(CLI::App& app, Globals& globals, Action& action);
void add_doc_command(CLI::App& app, Globals& globals, Action& action);
void add_doe_command(CLI::App& app, Globals& globals, Action& action);
void add_run_command(CLI::App& app, Globals& globals, Action& action);
void add_study_command(CLI::App& app, Globals& globals, Action& action);
void add_modes_command(CLI::App& app, Globals& globals, Action& action);
void add_report_command(CLI::App& app, Globals& globals, Action& action);

}  // namespace bfsi::cli
