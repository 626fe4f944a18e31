// Boundary states of the finite-volume solver.
#include "fluid/fv/boundary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::fluid::fv {

const io::EnumRegistry<BoundaryType>& boundary_types() {
  static const io::EnumRegistry<BoundaryType> registry(
      "boundary type",
      {{BoundaryType::farfield, "farfield", "characteristic far field with the free stream"},
       {BoundaryType::inflow_total, "inflow_total", "subsonic inflow: total pressure, total temperature, direction"},
       {BoundaryType::inflow_velocity, "inflow_velocity", "subsonic inflow: velocity (profile) and temperature"},
       {BoundaryType::outflow_pressure, "outflow_pressure", "subsonic outflow: static pressure"},
       {BoundaryType::slip_wall, "slip_wall", "inviscid wall"},
       {BoundaryType::symmetry, "symmetry", "symmetry plane"},
       {BoundaryType::wall_adiabatic, "wall_adiabatic", "no-slip wall, no heat flux"},
       {BoundaryType::wall_isothermal, "wall_isothermal", "no-slip wall at temperature"},
       {BoundaryType::dirichlet, "dirichlet", "prescribed state (verification programs only)"}});
  return registry;
}

std::string to_string(BoundaryType type) {
  return boundary_types().name(type);
}

BoundaryType parse_boundary_type(const std::string& name) {
  return boundary_types().parse(name);
}

Primitive farfield_state(const Primitive& interior, const Primitive& freestream, const Vector3& n, double grid_speed,
                         const IdealGas& gas) {
  const double g = gas.gamma;
  const Vector3 ui = velocity(interior), uf = velocity(freestream);
  const double ci = sound_speed(interior, gas), cf = sound_speed(freestream, gas);
  const double qi = ui.dot(n) - grid_speed, qf = uf.dot(n) - grid_speed;
  // Supersonic: everything from the upwind side.
  if (qf <= -cf) return freestream;
  if (qi >= ci) return interior;
  const double r_out = qi + 2.0 * ci / (g - 1.0);
  const double r_in = qf - 2.0 * cf / (g - 1.0);
  const double qb = 0.5 * (r_out + r_in);
  const double cb = 0.25 * (g - 1.0) * (r_out - r_in);
  const Primitive& upwind = qb > 0.0 ? interior : freestream;
  const Vector3 uu = velocity(upwind);
  const double entropy = upwind[4] / std::pow(upwind[0], g);
  const double rho = std::pow(cb * cb / (g * entropy), 1.0 / (g - 1.0));
  const Vector3 ub = uu + (qb - (uu.dot(n) - grid_speed)) * n;
  Primitive w;
  w << rho, ub.x(), ub.y(), ub.z(), rho * cb * cb / g;
  return w;
}

Primitive farfield_vortex_state(const Primitive& freestream, const Vector3& r, double circulation, double alpha_rad,
                                const IdealGas& gas) {
  const double g = gas.gamma;
  const Vector3 u_inf = velocity(freestream);
  const double c2_inf = g * freestream[4] / freestream[0];
  const double mach2 = u_inf.squaredNorm() / c2_inf;
  const double radius = std::hypot(r.x(), r.y());
  const double theta = std::atan2(r.y(), r.x());
  const double s = std::sin(theta - alpha_rad);
  const double k =
      circulation * std::sqrt(std::max(1.0 - mach2, 0.0)) / (2.0 * std::numbers::pi * radius * (1.0 - mach2 * s * s));
  const Vector3 u(u_inf.x() + k * std::sin(theta), u_inf.y() - k * std::cos(theta), u_inf.z());
  const double ratio = 1.0 + 0.5 * (g - 1.0) * (u_inf.squaredNorm() - u.squaredNorm()) / c2_inf;  // (c / c_inf)^2
  Primitive w;
  w << freestream[0] * std::pow(ratio, 1.0 / (g - 1.0)), u.x(), u.y(), u.z(),
      freestream[4] * std::pow(ratio, g / (g - 1.0));
  return w;
}

Primitive inflow_total_state(const Primitive& interior, double p0, double t0, const Vector3& direction,
                             const IdealGas& gas) {
  const double g = gas.gamma;
  const double p = std::min(interior[4], p0);
  const double m2 = 2.0 / (g - 1.0) * (std::pow(p0 / p, (g - 1.0) / g) - 1.0);
  const double t = t0 / (1.0 + 0.5 * (g - 1.0) * m2);
  const double rho = p / (gas.gas_constant * t);
  const double speed = std::sqrt(std::max(m2, 0.0) * g * gas.gas_constant * t);
  const Vector3 u = speed * direction.normalized();
  Primitive w;
  w << rho, u.x(), u.y(), u.z(), p;
  return w;
}

Primitive inflow_velocity_state(const Primitive& interior, const Vector3& u, double t, const IdealGas& gas) {
  Primitive w;
  w << interior[4] / (gas.gas_constant * t), u.x(), u.y(), u.z(), interior[4];
  return w;
}

Primitive outflow_pressure_state(const Primitive& interior, double p, const Vector3& n, const IdealGas& gas) {
  if (velocity(interior).dot(n) >= sound_speed(interior, gas)) return interior;
  Primitive w = interior;
  w[4] = p;
  return w;
}

Primitive mirror_state(const Primitive& interior, const Vector3& n, double grid_speed) {
  const Vector3 u = velocity(interior);
  const Vector3 ub = u - 2.0 * (u.dot(n) - grid_speed) * n;
  Primitive w = interior;
  w[1] = ub.x();
  w[2] = ub.y();
  w[3] = ub.z();
  return w;
}

Primitive no_slip_state(const Primitive& interior, const Vector3& wall_velocity, double t_wall, const IdealGas& gas) {
  const Vector3 ub = 2.0 * wall_velocity - velocity(interior);
  Primitive w = interior;
  w[1] = ub.x();
  w[2] = ub.y();
  w[3] = ub.z();
  if (t_wall > 0.0) {
    const double ti = temperature(interior, gas);
    const double tg = std::max(2.0 * t_wall - ti, 0.5 * t_wall);
    w[0] = interior[4] / (gas.gas_constant * tg);
  }
  return w;
}

}  // namespace bfsi::fluid::fv
