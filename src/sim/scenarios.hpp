// The list of scenarios: each scenario file provides one function returning its Scenario.
#pragma once

#include <vector>

#include "sim/scenario.hpp"

namespace bfsi::sim {

/// Builds the list of every scenario (called once by scenarios()). Add a scenario here.
std::vector<Scenario> all_scenarios();

}  // namespace bfsi::sim
