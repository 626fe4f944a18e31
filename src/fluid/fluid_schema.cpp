// Case-file keys of the fluid models ([fluid] and its subsections).
#include "fluid/fluid_schema.hpp"

#include "fluid/fv/fv_fluid_model.hpp"
#include "fluid/quasi_steady/quasi_steady.hpp"

namespace bfsi::fluid {

const io::EnumRegistry<FluidModelKind>& fluid_model_kinds() {
  static const io::EnumRegistry<FluidModelKind> registry(
      "fluid.model",
      {{FluidModelKind::quasi_steady, "quasi_steady", "tables + strip resistive forces"},
       {FluidModelKind::fv, "fv",
        "the finite-volume solver of [fluid.fv] on the mesh of [mesh], moving with the body and deforming around its "
        "strips"},
       {FluidModelKind::none, "none", "vacuum"}});
  return registry;
}

FluidModelKind fluid_model_kind(const io::Case& config) {
  return fluid_model_kinds().parse(config, "fluid.model");
}

void declare_schema(io::Schema& schema) {
  schema.section("fluid", "The fluid model and the free stream.");
  schema.add_string("fluid.model", fluid_model_kinds().name(FluidModelKind::quasi_steady))
      .choices(fluid_model_kinds())
      .doc("Fluid model");
  quasi_steady::declare_schema(schema);
}

std::unique_ptr<FluidModel> make_fluid_model(const io::Case& config, double cg_from_nose, std::size_t n_strips) {
  const FluidModelKind model = fluid_model_kind(config);
  if (model == FluidModelKind::none) return std::make_unique<NoFluid>();
  if (model == FluidModelKind::fv) return fv::fv_fluid_model_from_case(config, n_strips);
  return std::make_unique<quasi_steady::QuasiSteady>(quasi_steady::config_from_case(config, cg_from_nose));
}

FluidLoads NoFluid::solve(double, double, const BodyState& body, const std::vector<StripState>& strips) {
  FluidLoads loads;
  loads.incidence = body.pitch;
  for (const auto& strip : strips) loads.strips.emplace_back(strip.stations.size(), Vector2::Zero());
  return loads;
}

}  // namespace bfsi::fluid
