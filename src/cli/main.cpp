// The bfsi command: parses the command line, runs one subcommand and turns errors into exit codes
// (0 success, 2 bad input with one "error:" line on stderr, 1 run-time failure).
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "version.hpp"

namespace {

int fail(int code, const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "error: %s\n", line.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bfsi;
  try {
    CLI::App app{"bfsi: body-fluid-structure interaction of flexible strip stabilizers, and design of experiments"};
    app.set_version_flag("--version", std::string("bfsi ") + bfsi::kVersion);
    app.require_subcommand(1);
    bool quiet = false;
    bool verbose = false;
    app.add_flag("-q,--quiet", quiet, "Only warnings and errors on the terminal, no progress display");
    app.add_flag("-v,--verbose", verbose, "Debug messages on the terminal");

    cli::Globals globals;
    cli::Action action;
    cli::add_check_command(app, globals, action);
    cli::add_mesh_command(app, globals, action);
    cli::add_flow_command(app, globals, action);
    cli::add_doc_command(app, globals, action);
    cli::add_doe_command(app, globals, action);
    cli::add_run_command(app, globals, action);
    cli::add_study_command(app, globals, action);
    cli::add_modes_command(app, globals, action);
    cli::add_report_command(app, globals, action);

    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      return fail(2, fmt::format("{} (see bfsi --help)", e.what()));
    }
    core::set_verbosity(quiet ? core::Verbosity::quiet : verbose ? core::Verbosity::verbose : core::Verbosity::normal);
    core::Progress::set_enabled(!quiet);
    if (!action) return fail(2, "no subcommand given (see bfsi --help)");
    return action();
  } catch (const core::InputError& e) {
    return fail(2, e.what());
  } catch (const core::RuntimeError& e) {
    return fail(1, e.what());
  } catch (const std::bad_alloc&) {
    return fail(1, "out of memory");
  } catch (const std::exception& e) {
    return fail(1, fmt::format("internal error: {}", e.what()));
  } catch (...) {
    return fail(1, "internal error: unknown exception");
  }
}
