// The [strip] section of a case file and the factory of strip models.
#pragma once

#include <memory>

#include "io/schema.hpp"
#include "structure/strip_config.hpp"
#include "structure/strip_model.hpp"

namespace bfsi::structure {

/// Declares the [strip] keys.
void declare_schema(io::Schema& schema);

/// The strip settings of a validated case (section properties from E, width, thickness and
/// density unless strip.EI / strip.rhoA / strip.EA are set). Throws core::InputError.
StripConfig strip_config_from_case(const io::Case& config);

/// The model strip.model names: ModalStrip (modal, fe_modal) or NonlinearStrip (nonlinear).
std::unique_ptr<StripModel> make_strip_model(const StripConfig& config);

}  // namespace bfsi::structure
