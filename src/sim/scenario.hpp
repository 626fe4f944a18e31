// Scenarios: the kinds of simulation a case file can ask for with `case.scenario`.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "io/run_folder.hpp"
#include "io/schema.hpp"

namespace bfsi::sim {

/// One kind of simulation. `run` reads its keys from the validated case, writes history.csv and
/// plots into the run folder, and returns the responses that go into summary.json.
struct Scenario {
  std::string name;  ///< the value of case.scenario
  std::string doc;   ///< one line for the reference
  std::function<nlohmann::json(const io::Case& config, const io::RunFolder& folder)> run;
};

/// Every scenario bfsi knows, in the order the reference lists them.
const std::vector<Scenario>& scenarios();

/// The scenario named `name`; throws core::InputError with a "did you mean" when there is none.
const Scenario& find_scenario(const std::string& name);

/// Throws core::RuntimeError with a diagnosis if `value` is not finite: the divergence watchdog
/// of every time loop ("diverged at step 120, t = 0.06 s: pitch angle is nan").
void check_finite(double value, const char* what, long step, double time);

}  // namespace bfsi::sim
