// The settings of a strip model: section properties along the strip, discretisation, integrator.
#pragma once

#include <string>
#include <vector>

#include "io/enum_registry.hpp"

namespace bfsi::structure {

/// Which strip model runs (the value of strip.model).
enum class StripModelKind {
  modal,     ///< Euler-Bernoulli, analytic modes of a uniform strip (the paper's model)
  fe_modal,  ///< Euler-Bernoulli, Hermite-cubic FE modes (EI and rhoA may vary along the strip)
  nonlinear  ///< geometrically exact planar beam (large deflection), FE in the root frame
};

/// How a model advances in time (the value of strip.integrator).
enum class StripIntegrator {
  automatic,          ///< exact for the modal models, Newmark for the nonlinear one
  exact,              ///< modal equations integrated exactly for loads linear over a step (Eq. 15)
  generalized_alpha,  ///< Chung-Hulbert generalized-alpha with spectral radius rho_infinity
  newmark             ///< Newmark average acceleration (trapezoidal rule, no numerical damping)
};

/// The spellings of strip.model and strip.integrator.
const io::EnumRegistry<StripModelKind>& strip_model_kinds();
const io::EnumRegistry<StripIntegrator>& strip_integrators();
std::string to_string(StripModelKind kind);
std::string to_string(StripIntegrator integrator);
/// Parse the case-file strings; throw core::InputError listing the allowed values.
StripModelKind parse_strip_model(const std::string& name);
StripIntegrator parse_strip_integrator(const std::string& name);

/// Everything a strip model needs. Section properties are given at the root; the width and the
/// thickness may vary linearly to the tip (ratios), so that EI(s) = EI_root b(s) h(s)^3 and
/// rhoA(s) = rhoA_root b(s) h(s), with b and h the width and thickness relative to the root.
struct StripConfig {
  StripModelKind model = StripModelKind::modal;
  StripIntegrator integrator = StripIntegrator::automatic;
  double length = 0.45;                        ///< m
  double bending_stiffness = 0.0;              ///< EI at the root (N m^2)
  double mass_per_length = 0.0;                ///< rhoA at the root (kg/m)
  double axial_stiffness = 0.0;                ///< EA at the root (N); nonlinear model
  double shear_stiffness = 0.0;                ///< kappa G A at the root (N); nonlinear model
  double tip_width_ratio = 1.0;                ///< width at the tip / width at the root
  double tip_thickness_ratio = 1.0;            ///< thickness at the tip / thickness at the root
  int n_modes = 4;                             ///< modal models
  std::vector<double> damping_ratios = {0.0};  ///< per mode; the last value applies to the rest
  int n_segments = 40;                         ///< equal segments: n_segments + 1 stations; FE elements
  double rho_infinity = 0.9;                   ///< generalized-alpha spectral radius at infinite frequency
  double newton_tolerance = 1e-10;             ///< nonlinear: relative residual and increment tolerance
  int max_newton_iterations = 30;              ///< nonlinear

  /// Width and thickness factors relative to the root at arc length s.
  double width_factor(double s) const;
  double thickness_factor(double s) const;
  double EI(double s) const;
  double rhoA(double s) const;
  double EA(double s) const;
  double GA(double s) const;
  bool uniform() const { return tip_width_ratio == 1.0 && tip_thickness_ratio == 1.0; }
  /// Damping ratio of mode `i` (0-based).
  double damping_ratio(int i) const;
  /// Arc lengths of the stations: n_segments + 1 equally spaced points from 0 to length.
  std::vector<double> stations() const;
  /// Throws core::InputError if a value is out of its range (for configs built in code).
  void validate() const;
};

}  // namespace bfsi::structure
