// Shared settings of the strip tests: the flap of the flap-behind-square benchmark (per metre of span).
#pragma once

#include "structure/strip_config.hpp"

namespace bfsi::structure::testing {

/// Wall & Ramm flap: L = 0.04 m, h = 6e-4 m, E = 2.5e5 Pa, rho = 100 kg/m^3, unit width
/// (EI = 4.5e-6 N m^2, rhoA = 0.06 kg/m, f1 = 3.03 Hz).
inline StripConfig flap_config(StripModelKind model = StripModelKind::modal, int n_modes = 4, int n_segments = 40) {
  StripConfig config;
  config.model = model;
  config.length = 0.04;
  const double h = 6e-4, E = 2.5e5, rho = 100.0, nu = 0.35;
  config.bending_stiffness = E * h * h * h / 12.0;
  config.mass_per_length = rho * h;
  config.axial_stiffness = E * h;
  config.shear_stiffness = E * h * (5.0 / 6.0) / (2.0 * (1.0 + nu));
  config.n_modes = n_modes;
  config.n_segments = n_segments;
  return config;
}

}  // namespace bfsi::structure::testing
