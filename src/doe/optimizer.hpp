// Optimisation of fitted responses within bounds (NLopt): minimise, maximise, hit a target, composite desirability.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "doe/surrogate.hpp"

namespace bfsi::doe {

enum class Goal { minimize, maximize, target };

/// "min", "max", "target".
std::string to_string(Goal goal);
Goal parse_goal(const std::string& text);

/// What one response should do. For desirability, `low` and `high` bound the acceptable range
/// (NaN: the range of the response over the data, or over the design box).
struct Objective {
  Surrogate surrogate;
  Goal goal = Goal::minimize;
  double target = std::numeric_limits<double>::quiet_NaN();
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
  double weight = 1.0;  ///< shape exponent of the desirability ramp
};

/// One objective from its command-line form (`bfsi doe optimize --goal`): "min", "max" or "target:T" for the
/// only response of `surrogates`, or per response "NAME:min[:LOW:HIGH[:WEIGHT]]",
/// "NAME:max[:LOW:HIGH[:WEIGHT]]", "NAME:target:T[:LOW:HIGH[:WEIGHT]]" (LOW, HIGH: the desirability range;
/// WEIGHT > 0: its shape exponent). Throws core::InputError naming the goal and the reason.
Objective parse_objective(const std::string& goal, const std::vector<Surrogate>& surrogates);

/// Derringer & Suich (1980) desirability of a response value, in [0, 1].
double desirability(const Objective& objective, double y);

/// Where to search.
struct OptimizeOptions {
  Vector coded_low, coded_high;  ///< bounds of each factor (empty: [-1, 1])
  Vector fixed;                  ///< coded values of fixed factors, NaN for free ones (empty: all free)
  std::size_t starts = 16;       ///< local searches from quasi-random starts, besides the global DIRECT-L search
  std::size_t max_evaluations = 20000;
};

struct OptimizeResult {
  Vector coded, natural;
  std::vector<double> responses;       ///< each objective's response at the optimum
  std::vector<double> desirabilities;  ///< each objective's desirability (multi-response)
  double desirability = 0;             ///< composite (geometric mean); 1 objective: its own
  double objective_value = 0;          ///< the minimised quantity
  std::size_t evaluations = 0;
  std::string method;
};

/// One objective: minimises y, maximises y or minimises (y - target)^2. Several: maximises the
/// geometric mean of the desirabilities. Global search (NLopt GN_DIRECT_L) followed by local
/// polishing (LN_SBPLX) from it and from Sobol' starts. Throws core::InputError for bad bounds.
OptimizeResult optimize(std::vector<Objective> objectives, const OptimizeOptions& options);

}  // namespace bfsi::doe
