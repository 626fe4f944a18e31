// Strip settings: section properties along the strip and the names used in case files.
#include "structure/strip_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::structure {

const io::EnumRegistry<StripModelKind>& strip_model_kinds() {
  static const io::EnumRegistry<StripModelKind> registry(
      "strip.model", {{StripModelKind::modal, "modal", "analytic Euler-Bernoulli modes (uniform strip)"},
                      {StripModelKind::fe_modal, "fe_modal", "Hermite FE modes"},
                      {StripModelKind::nonlinear, "nonlinear", "geometrically exact beam for large deflections"}});
  return registry;
}

const io::EnumRegistry<StripIntegrator>& strip_integrators() {
  static const io::EnumRegistry<StripIntegrator> registry(
      "strip.integrator",
      {{StripIntegrator::automatic, "auto", "exact for the modal models, newmark for nonlinear"},
       {StripIntegrator::exact, "exact", "exact for loads linear over a step (modal models)"},
       {StripIntegrator::generalized_alpha, "generalized_alpha", "generalized-alpha (strip.rho_inf)"},
       {StripIntegrator::newmark, "newmark", "Newmark average acceleration"}});
  return registry;
}

std::string to_string(StripModelKind kind) {
  return strip_model_kinds().name(kind);
}

std::string to_string(StripIntegrator integrator) {
  return strip_integrators().name(integrator);
}

StripModelKind parse_strip_model(const std::string& name) {
  return strip_model_kinds().parse(name);
}

StripIntegrator parse_strip_integrator(const std::string& name) {
  return strip_integrators().parse(name);
}

double StripConfig::width_factor(double s) const {
  return 1.0 + (tip_width_ratio - 1.0) * s / length;
}
double StripConfig::thickness_factor(double s) const {
  return 1.0 + (tip_thickness_ratio - 1.0) * s / length;
}

double StripConfig::EI(double s) const {
  const double h = thickness_factor(s);
  return bending_stiffness * width_factor(s) * h * h * h;
}
double StripConfig::rhoA(double s) const {
  return mass_per_length * width_factor(s) * thickness_factor(s);
}
double StripConfig::EA(double s) const {
  return axial_stiffness * width_factor(s) * thickness_factor(s);
}
double StripConfig::GA(double s) const {
  return shear_stiffness * width_factor(s) * thickness_factor(s);
}

double StripConfig::damping_ratio(int i) const {
  if (damping_ratios.empty()) return 0.0;
  const auto last = static_cast<int>(damping_ratios.size()) - 1;
  return damping_ratios[static_cast<std::size_t>(std::min(i, last))];
}

std::vector<double> StripConfig::stations() const {
  std::vector<double> s(static_cast<std::size_t>(n_segments) + 1);
  for (std::size_t j = 0; j < s.size(); ++j) s[j] = length * static_cast<double>(j) / n_segments;
  s.back() = length;
  return s;
}

void StripConfig::validate() const {
  const auto require_positive = [](double value, const char* what) {
    BFSI_REQUIRE(std::isfinite(value) && value > 0.0,
                 core::InputError(fmt::format("strip: {} = {} must be positive", what, value)));
  };
  require_positive(length, "length");
  require_positive(bending_stiffness, "EI");
  require_positive(mass_per_length, "rhoA");
  require_positive(tip_width_ratio, "tip_width_ratio");
  require_positive(tip_thickness_ratio, "tip_thickness_ratio");
  BFSI_REQUIRE(n_segments >= 1, core::InputError(fmt::format("strip.segments = {} must be >= 1", n_segments)));
  BFSI_REQUIRE(n_modes >= 1, core::InputError(fmt::format("strip.modes = {} must be >= 1", n_modes)));
  for (double zeta : damping_ratios) {
    BFSI_REQUIRE(zeta >= 0.0 && zeta < 1.0,
                 core::InputError(fmt::format("strip.damping: ratio {} must be in [0, 1)", zeta)));
  }
  BFSI_REQUIRE(rho_infinity >= 0.0 && rho_infinity <= 1.0,
               core::InputError(fmt::format("strip.rho_inf = {} must be in [0, 1]", rho_infinity)));
  if (model == StripModelKind::modal) {
    BFSI_REQUIRE(uniform(), core::InputError("strip.model = \"modal\" uses the analytic modes of a uniform strip; "
                                             "for a tapered strip use model = \"fe_modal\""));
  }
  if (model == StripModelKind::fe_modal) {
    BFSI_REQUIRE(2 * n_segments >= n_modes,
                 core::InputError(fmt::format("strip.modes = {} needs at least {} segments (FE elements), not {}",
                                              n_modes, (n_modes + 1) / 2, n_segments)));
  }
  if (model == StripModelKind::nonlinear) {
    require_positive(axial_stiffness, "EA");
    require_positive(shear_stiffness, "GA");
    BFSI_REQUIRE(integrator != StripIntegrator::exact,
                 core::InputError("strip.integrator = \"exact\" is for the modal models; the nonlinear model uses "
                                  "generalized_alpha or newmark"));
  }
}

}  // namespace bfsi::structure
