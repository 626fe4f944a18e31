// Case-file keys of the fluid models ([fluid] and its subsections).
#pragma once

#include <memory>

#include "fluid/fluid_model.hpp"
#include "io/schema.hpp"

namespace bfsi::fluid {

/// The fluid models fluid.model names.
enum class FluidModelKind { quasi_steady, fv, none };
const io::EnumRegistry<FluidModelKind>& fluid_model_kinds();
/// The fluid model of a case.
FluidModelKind fluid_model_kind(const io::Case& config);

/// Declares [fluid] (the model choice and the free stream) and each model's subsections.
void declare_schema(io::Schema& schema);

/// The fluid model fluid.model names; `cg_from_nose` (m) is the body's CG, where moments are taken;
/// `n_strips` strips will be coupled to it.
std::unique_ptr<FluidModel> make_fluid_model(const io::Case& config, double cg_from_nose, std::size_t n_strips);

/// No fluid (fluid.model = none): zero loads, for bodies in vacuum.
class NoFluid final : public FluidModel {
 public:
  std::string name() const override { return "none"; }
  FluidLoads solve(double time, double dt, const BodyState& body, const std::vector<StripState>& strips) override;
  void accept() override {}
  double flight_speed() const override { return 0.0; }
  double dynamic_pressure() const override { return 0.0; }
};

}  // namespace bfsi::fluid
