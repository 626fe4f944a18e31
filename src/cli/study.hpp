// One-factor studies: a base case swept over the values of one key, run in parallel, with the
// runs' histories overlaid (the analogues of the paper's Figs. 18-21).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/schema.hpp"

namespace bfsi::cli {

/// The schema of a study file ([study]).
io::Schema study_schema();

/// Runs a study file; returns the exit code.
int run_study(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs);

/// Writes the report of the study folder `root` (report.md and plots/, the runs' histories overlaid)
/// from what the study stored: study.resolved.toml, results.csv and runs/*/history.csv. `bfsi study`
/// and `bfsi report` both call it. Returns the path of report.md; throws core::InputError naming a
/// file that is missing or unreadable.
std::filesystem::path write_study_report(const std::filesystem::path& root);

}  // namespace bfsi::cli
