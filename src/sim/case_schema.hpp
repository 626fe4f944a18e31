// The schema of a simulation case file, composed from the keys each part of bfsi declares.
#pragma once

#include "io/schema.hpp"

namespace bfsi::sim {

/// Every key a simulation case may set: [case] here, and the sections of each model's part.
const io::Schema& case_schema();

}  // namespace bfsi::sim
