// The list of scenarios: each scenario file provides one function returning its Scenario.
#include "sim/scenarios.hpp"

#include "sim/scenario_capsule.hpp"

namespace bfsi::sim {


std::vector<Scenario> all_scenarios() {
  std::vector<Scenario> list;
  list.push_back(capsule_scenario());
  return list;
}

}  // namespace bfsi::sim
