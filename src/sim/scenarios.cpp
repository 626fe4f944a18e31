// The list of scenarios: each scenario file provides one function returning its Scenario.
#include "sim/scenarios.hpp"

namespace bfsi::sim {

std::vector<Scenario> all_scenarios() {
  std::vector<Scenario> list;
  return list;
}

}  // namespace bfsi::sim
