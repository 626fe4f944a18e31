// Case-file keys of the fluid models ([fluid] and its subsections).
#pragma once

#include "io/schema.hpp"

namespace bfsi::fluid {

/// Declares [fluid] (the model choice and the free stream) and each model's subsections.
void declare_schema(io::Schema& schema);

}  // namespace bfsi::fluid
