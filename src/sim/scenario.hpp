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
  /// Builds the scenario's models from the case and throws what `run` would throw for bad input,
  /// without writing anything: `bfsi run` calls it before it creates the run folder.
  std::function<void(const io::Case& config)> validate;
  /// The section of its end_time and time_step keys if the scenario writes checkpoints and can be
  /// continued from one (`bfsi run --restart`); empty if not.
  std::string steps_section = {};
};

/// Every scenario bfsi knows, in the order the reference lists them.
const std::vector<Scenario>& scenarios();

/// The scenario named `name`; throws core::InputError with a "did you mean" when there is none.
const Scenario& find_scenario(const std::string& name);

/// The most time steps a run may take: beyond, history.csv alone would exceed gigabytes and the run
/// hours; such a count is a unit slip in end_time or time_step.
inline constexpr double kMaxSteps = 1e7;

/// The number of steps round(end_time / time_step) of the keys `end_key` and `time_step_key`; throws
/// core::InputError naming both values if it is below 1 or above kMaxSteps (or not a number).
long step_count(const io::Case& config, const std::string& end_key, const std::string& time_step_key);

/// Adds the step_count check of these two keys to a schema, so that `bfsi check` reports it too.
void declare_step_count_check(io::Schema& schema, const std::string& end_key, const std::string& time_step_key);

/// Throws core::RuntimeError with a diagnosis if `value` is not finite: the divergence watchdog
/// of every time loop ("diverged at step 120, t = 0.06 s: pitch angle is nan").
void check_finite(double value, const char* what, long step, double time);

}  // namespace bfsi::sim
