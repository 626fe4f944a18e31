// Ideal gas with Sutherland viscosity: conversions between conservative and primitive variables.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "core/types.hpp"

namespace bfsi::fluid::fv {

/// Number of flow variables: density, three momentum components, total energy (w = 0 in 2D).
inline constexpr int kNumVars = 5;

/// Conservative variables U = (rho, rho u, rho v, rho w, rho E).
using State = Eigen::Matrix<double, kNumVars, 1>;
/// Primitive variables W = (rho, u, v, w, p).
using Primitive = Eigen::Matrix<double, kNumVars, 1>;

/// Calorically perfect gas; viscosity by Sutherland's law mu = mu_ref (T/T_ref)^1.5 (T_ref + S)/(T + S).
struct IdealGas {
  double gamma = 1.4;
  double gas_constant = 287.058;  ///< J/(kg K)
  double prandtl = 0.72;
  double mu_ref = 1.716e-5;         ///< Pa s at t_ref
  double t_ref = 273.15;            ///< K
  double sutherland = 110.4;        ///< K
  bool constant_viscosity = false;  ///< mu = mu_ref everywhere (manufactured solutions, incompressible benchmarks)

  double cp() const { return gamma * gas_constant / (gamma - 1.0); }
};

inline Vector3 velocity(const Primitive& w) {
  return Vector3(w[1], w[2], w[3]);
}

inline State to_conservative(const Primitive& w, const IdealGas& gas) {
  const double kinetic = 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  State u;
  u << w[0], w[0] * w[1], w[0] * w[2], w[0] * w[3], w[4] / (gas.gamma - 1.0) + w[0] * kinetic;
  return u;
}

inline Primitive to_primitive(const State& u, const IdealGas& gas) {
  const double rho = u[0];
  const double vx = u[1] / rho, vy = u[2] / rho, vz = u[3] / rho;
  Primitive w;
  w << rho, vx, vy, vz, (gas.gamma - 1.0) * (u[4] - 0.5 * rho * (vx * vx + vy * vy + vz * vz));
  return w;
}

inline double sound_speed(const Primitive& w, const IdealGas& gas) {
  return std::sqrt(gas.gamma * w[4] / w[0]);
}
inline double temperature(const Primitive& w, const IdealGas& gas) {
  return w[4] / (w[0] * gas.gas_constant);
}
/// Total enthalpy per unit mass, H = gamma/(gamma-1) p/rho + |u|^2/2.
inline double total_enthalpy(const Primitive& w, const IdealGas& gas) {
  return gas.gamma / (gas.gamma - 1.0) * w[4] / w[0] + 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
}

/// Dynamic viscosity at temperature t (Sutherland's law).
inline double viscosity(double t, const IdealGas& gas) {
  if (gas.constant_viscosity) return gas.mu_ref;
  return gas.mu_ref * std::pow(t / gas.t_ref, 1.5) * (gas.t_ref + gas.sutherland) / (t + gas.sutherland);
}

/// Heat conductivity k = mu cp / Pr.
inline double conductivity(double mu, const IdealGas& gas) {
  return mu * gas.cp() / gas.prandtl;
}

}  // namespace bfsi::fluid::fv
