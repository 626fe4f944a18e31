// Names of the turbulence models.
#include "fluid/fv/turbulence.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

const io::EnumRegistry<TurbulenceModel>& turbulence_models() {
  static const io::EnumRegistry<TurbulenceModel> registry(
      "turbulence model",
      {{TurbulenceModel::none, "none", "laminar"},
       {TurbulenceModel::sst, "sst", "Menter k-omega SST (2003), integrated to the wall (first cell at y+ ~ 1)"},
       {TurbulenceModel::k_epsilon, "k_epsilon",
        "standard k-epsilon (Launder-Spalding 1974) with standard wall functions (first cell centre at y+ ~ "
        "30-100)"}});
  return registry;
}

std::string to_string(TurbulenceModel model) {
  return turbulence_models().name(model);
}

TurbulenceModel parse_turbulence_model(const std::string& name) {
  return turbulence_models().parse(name);
}

}  // namespace bfsi::fluid::fv
