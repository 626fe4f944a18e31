// DOE campaigns: a base case, factors mapped onto case keys and a design; every design point run in
// parallel in its own folder (resumable), the results gathered, analysed and reported, and the
// fitted model checked against extra simulations (the paper's Section 5).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/schema.hpp"

namespace bfsi::cli {

/// The schema of a campaign file ([campaign], [[campaign.factor]], [[campaign.check]]).
io::Schema campaign_schema();

/// Runs a campaign file; returns the exit code (0: every run and the analysis succeeded).
int run_campaign(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs);

/// Writes the analysis and report of the campaign folder `root` from what the campaign stored
/// (campaign.resolved.toml, results.csv): analysis/ and sensitivity/ with their charts, checks.csv,
/// summary.json and report.md. `bfsi doe run` and `bfsi report` both call it. Returns the path of
/// report.md; throws core::InputError naming a file that is missing or unreadable.
std::filesystem::path write_campaign_report(const std::filesystem::path& root);

/// Registers `bfsi doe run CAMPAIGN.toml` under the doe command.
void add_doe_run_command(CLI::App* doe, Globals& globals, Action& action);

/// Registers `bfsi doe sensitivity` and `bfsi doe uncertainty` (cmd_doe_sensitivity.cpp) under the doe command.
void add_doe_sensitivity_commands(CLI::App* doe, Action& action);

}  // namespace bfsi::cli
