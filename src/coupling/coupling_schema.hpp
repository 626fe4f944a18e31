// The [coupling] section (scheme, acceleration, convergence, predictor) and [added_mass] (the
// coupling model problem) of a case file.
#pragma once

#include "coupling/added_mass.hpp"
#include "coupling/coupling_scheme.hpp"
#include "io/schema.hpp"

namespace bfsi::coupling {

/// Declares [coupling], [[coupling.convergence]] and [added_mass].
void declare_schema(io::Schema& schema);

/// The coupling settings of a case.
CouplingSettings settings_from_case(const io::Case& config);

/// The added-mass model problem of a case.
AddedMassProblem added_mass_problem_from_case(const io::Case& config);

}  // namespace bfsi::coupling
