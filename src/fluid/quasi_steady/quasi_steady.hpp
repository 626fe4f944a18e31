// Quasi-steady aerodynamics: the body from tabulated C_N, C_A, C_m with pitch damping; each strip
// segment from crossflow pressure drag and tangential friction and flutter drag on its velocity
// relative to the local (wake-reduced) flow. Equations and sources: docs/quasi-steady.md.
#pragma once

#include "fluid/fluid_model.hpp"
#include "fluid/quasi_steady/coefficient_table.hpp"
#include "io/schema.hpp"

namespace bfsi::fluid::quasi_steady {

/// The free stream: ideal gas at rest, the body flying at Mach `mach`.
struct FlowConfig {
  double mach = 0.4;
  double density = 1.16;        ///< kg/m^3
  double temperature = 288.15;  ///< K
  double gamma = 1.4;
  double gas_constant = 287.05;  ///< J/(kg K)

  double speed_of_sound() const;
  double speed() const { return mach * speed_of_sound(); }
  double dynamic_pressure() const { return 0.5 * density * speed() * speed(); }
  /// Sutherland's law for air (Pa s).
  double viscosity() const;
};

struct BodyAeroConfig {
  double reference_area = 7.853981633974483e-3;  ///< m^2
  double reference_length = 0.1;                 ///< m
  double moment_reference = 0.1;                 ///< m aft of the nose, where the C_m table is taken
  double cg = 0.1;                               ///< m aft of the nose
  CoefficientTable cn, ca, cm;
  double cmq = -1.0;            ///< (C_mq + C_m_alphadot), per rad of q l / (2 V)
  bool prandtl_glauert = true;  ///< scale C_N, C_m of a one-Mach table to the flight Mach
};

struct StripAeroConfig {
  double cd_normal = 2.0;      ///< crossflow drag coefficient of the strip section
  double friction = 0.0;       ///< skin friction per face; 0: turbulent flat plate from the Reynolds number
  double flutter_drag = 0.34;  ///< mean flutter drag per planform area, along the strip
  double wake_deficit = 0.3;   ///< velocity deficit behind the base at the root (fraction)
  double wake_length = 0.2;    ///< e-folding length of the deficit along the strip (m)
};

struct QuasiSteadyConfig {
  FlowConfig flow;
  BodyAeroConfig body;
  StripAeroConfig strip;
};

/// Declares [fluid], [fluid.body] and [fluid.strip].
void declare_schema(io::Schema& schema);
/// Reads the configuration; the body's CG (m aft of the nose) comes from the body's own section.
QuasiSteadyConfig config_from_case(const io::Case& config, double cg_from_nose);

class QuasiSteady final : public FluidModel {
 public:
  explicit QuasiSteady(QuasiSteadyConfig config);

  std::string name() const override { return "quasi_steady"; }
  FluidLoads solve(double time, double dt, const BodyState& body, const std::vector<StripState>& strips) override;
  void accept() override {}
  double flight_speed() const override { return speed_; }
  double dynamic_pressure() const override { return config_.flow.dynamic_pressure(); }

  /// Coefficients of the body alone at incidence `alpha` (rad), pitch rate zero: {C_A, C_N, C_m(CG)}.
  Vector3 body_coefficients(double alpha) const;
  /// Loads per unit length on one strip at its stations, inertial frame (N/m).
  std::vector<Vector2> strip_loads(const StripState& strip) const;
  /// Skin-friction coefficient per face used for a strip of length `length`.
  double friction_coefficient(double length) const;
  const QuasiSteadyConfig& config() const { return config_; }

 private:
  QuasiSteadyConfig config_;
  double speed_;
  double compressibility_;  ///< Prandtl-Glauert factor beta_table / beta_flight, or 1
};

}  // namespace bfsi::fluid::quasi_steady
