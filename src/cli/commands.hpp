// The subcommands of the bfsi command, each registered on the CLI11 application by its own file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace bfsi::cli {

/// What a subcommand leaves for main() to run once parsing has succeeded. It returns the exit code.
using Action = std::function<int()>;

/// Options shared by every subcommand.
struct Globals {
  std::vector<std::string> overrides;  ///< --set key=value
  std::string out;                     ///< --out DIR
};

void add_check_command(CLI::App& app, Globals& globals, Action& action);
void add_mesh_command(CLI::App& app, Globals& globals, Action& action);
void add_flow_command(CLI::App& app, Globals& globals, Action& action);
void add_doc_command(CLI::App& app, Globals& globals, Action& action);
void add_doe_command(CLI::App& app, Globals& globals, Action& action);
void add_run_command(CLI::App& app, Globals& globals, Action& action);
void add_study_command(CLI::App& app, Globals& globals, Action& action);
void add_modes_command(CLI::App& app, Globals& globals, Action& action);

}  // namespace bfsi::cli
