// Scenarios: the kinds of simulation a case file can ask for with `case.scenario`.
#include "sim/scenario.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "sim/scenarios.hpp"

namespace bfsi::sim {

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all = all_scenarios();
  return all;
}

const Scenario& find_scenario(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& scenario : scenarios()) {
    if (scenario.name == name) return scenario;
    names.push_back(scenario.name);
  }
  const auto guess = core::closest_match(name, names);
  throw core::InputError(fmt::format("case.scenario = \"{}\": unknown scenario{}", name, core::did_you_mean(guess)));
}

long step_count(const io::Case& config, const std::string& end_key, const std::string& time_step_key) {
  const double end_time = config.real(end_key);
  const double dt = config.real(time_step_key);
  const double steps = std::round(end_time / dt);
  // The ratio is tested as a double before any cast: a cast of 1e20 to an integer is undefined.
  if (!(steps >= 1.0) || !(steps <= kMaxSteps)) {
    throw core::InputError(
        fmt::format("{}: {} = {} s with {} = {} s gives {} steps; allowed: 1 to {} steps: change {} or {}",
                    config.source(), end_key, core::format_number(end_time), time_step_key, core::format_number(dt),
                    core::format_number(steps), core::format_number(kMaxSteps), end_key, time_step_key));
  }
  return static_cast<long>(steps);
}

void declare_step_count_check(io::Schema& schema, const std::string& end_key, const std::string& time_step_key) {
  schema.add_check([end_key, time_step_key](const io::Case& config) { step_count(config, end_key, time_step_key); });
}

void check_finite(double value, const char* what, long step, double time) {
  if (std::isfinite(value)) return;
  throw core::RuntimeError(fmt::format("diverged at step {}, t = {} s: {} is {}; history.csv keeps every step before",
                                       step, core::format_number(time), what, core::format_number(value)));
}

}  // namespace bfsi::sim
