// One-factor studies: a base case swept over the values of one key, run in parallel, with the
// runs' histories overlaid (the analogues of the paper's Figs. 18-21).
#pragma once

#include <string>
#include <vector>

#include "io/schema.hpp"

namespace bfsi::cli {

/// The schema of a study file ([study]).
io::Schema study_schema();

/// Runs a study file; returns the exit code.
int run_study(const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int jobs);

}  // namespace bfsi::cli
