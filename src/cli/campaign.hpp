// DOE campaigns: a base case, factors mapped onto case keys and a design; every design point run in
// parallel in its own folder (resumable), the results gathered, analysed and reported, and the
// fitted model checked against extra simulations (the paper's Section 5).
#pragma once

#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/schema.hpp"

namespace bfsi::cli {

/// The schema of a campaign file ([campaign], [[campaign.factor]], [[campaign.check]]).
io::Schema campaign_schema();

/// Runs a campaign file; returns the exit code (0: every run and the analysis succeeded).
int run_campaign(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs);

/// Registers `bfsi doe run CAMPAIGN.toml` under the doe command.
void add_doe_run_command(CLI::App* doe, Globals& globals, Action& action);

/// Registers `bfsi doe sensitivity` and `bfsi doe uncertainty` (cmd_doe_sensitivity.cpp) under the doe command.
void add_doe_sensitivity_commands(CLI::App* doe, Action& action);

}  // namespace bfsi::cli
