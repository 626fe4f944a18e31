// The capsule scenario: a body pitching about its CG in a free stream, with or without a strip,
// coupled to a fluid model (the paper's Sections 4.2-4.5).
#pragma once

#include "io/schema.hpp"
#include "sim/scenario.hpp"

namespace bfsi::sim {

/// Declares [simulation] (the time loop) and [capsule].
void declare_capsule_schema(io::Schema& schema);

/// The scenario "capsule".
Scenario capsule_scenario();

}  // namespace bfsi::sim
