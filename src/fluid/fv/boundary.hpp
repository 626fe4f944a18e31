// Boundary conditions of the finite-volume solver: the boundary state a face's Riemann flux sees.
#pragma once

#include <string>

#include "fluid/fv/gas.hpp"
#include "io/enum_registry.hpp"

namespace bfsi::fluid::fv {

enum class BoundaryType {
  farfield,          ///< characteristic (Riemann invariant) far field with the free stream
  inflow_total,      ///< subsonic inflow: total pressure, total temperature, flow direction
  inflow_velocity,   ///< subsonic inflow: velocity (uniform or a parabolic channel profile) and temperature
  outflow_pressure,  ///< subsonic outflow: static pressure (supersonic: everything extrapolated)
  slip_wall,         ///< inviscid wall: no normal velocity
  symmetry,          ///< symmetry plane: no normal velocity, no shear, no heat flux
  wall_adiabatic,    ///< no-slip wall (moving with wall_velocity), no heat flux
  wall_isothermal,   ///< no-slip wall at temperature
  dirichlet,         ///< prescribed state from a function of position and time (verification)
};

/// The spellings of the boundary types ([[fluid.fv.boundary]] type).
const io::EnumRegistry<BoundaryType>& boundary_types();
std::string to_string(BoundaryType type);
/// Parses the case-file names above; throws core::InputError with the list otherwise.
BoundaryType parse_boundary_type(const std::string& name);
/// True for the no-slip walls (viscous traction is reported on them).
inline bool is_no_slip(BoundaryType t) {
  return t == BoundaryType::wall_adiabatic || t == BoundaryType::wall_isothermal;
}
/// True for every kind of wall (loads are integrated on them).
inline bool is_wall(BoundaryType t) {
  return is_no_slip(t) || t == BoundaryType::slip_wall;
}

/// Characteristic far field (Blazek, Sec. 8.4): from the outgoing Riemann invariant of the interior
/// state and the incoming one of the free stream, entropy and tangential velocity from the upwind side.
/// `n` is the outward unit normal.
Primitive farfield_state(const Primitive& interior, const Primitive& freestream, const Vector3& n, double grid_speed,
                         const IdealGas& gas);

/// Far-field reference state of a lifting 2D body: the free stream plus the compressible point vortex
/// of circulation `circulation` (positive for positive lift, Gamma = C_L V A_ref / 2) seen from `r`,
/// the position relative to the vortex centre (Usab and Murman 1983; Thomas and Salas 1986):
/// u' = Gamma beta / (2 pi |r|) / (1 - M^2 sin^2(theta - alpha)) (sin theta, -cos theta), beta^2 = 1 - M^2;
/// pressure and density from constant total enthalpy and entropy.
Primitive farfield_vortex_state(const Primitive& freestream, const Vector3& r, double circulation, double alpha_rad,
                                const IdealGas& gas);

/// Subsonic inflow with total pressure p0, total temperature t0 and inflow direction (unit, into the
/// domain): static pressure from the interior, isentropic relations for the rest.
Primitive inflow_total_state(const Primitive& interior, double p0, double t0, const Vector3& direction,
                             const IdealGas& gas);

/// Subsonic inflow with prescribed velocity u and static temperature t: pressure from the interior.
Primitive inflow_velocity_state(const Primitive& interior, const Vector3& u, double t, const IdealGas& gas);

/// Outflow at static pressure p (subsonic); a supersonic outflow keeps the interior state.
Primitive outflow_pressure_state(const Primitive& interior, double p, const Vector3& n, const IdealGas& gas);

/// The mirror image of the interior state in a wall moving with normal speed grid_speed: equal
/// density and pressure, normal relative velocity reversed.
Primitive mirror_state(const Primitive& interior, const Vector3& n, double grid_speed);

/// No-slip ghost: velocity 2 u_wall - u, pressure kept; temperature kept (adiabatic) or reflected
/// about t_wall (isothermal, t_wall > 0).
Primitive no_slip_state(const Primitive& interior, const Vector3& wall_velocity, double t_wall, const IdealGas& gas);

}  // namespace bfsi::fluid::fv
