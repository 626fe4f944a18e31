// Numerical fluxes of the Euler equations (Roe, HLLC, AUSM+-up, Rusanov) and the viscous flux.
#pragma once

#include <string>

#include "fluid/fv/gas.hpp"
#include "io/enum_registry.hpp"

namespace bfsi::fluid::fv {

enum class FluxScheme { roe, hllc, ausm_up, rusanov };

/// The spellings of the flux schemes (fluid.fv.flux).
const io::EnumRegistry<FluxScheme>& flux_schemes();
std::string to_string(FluxScheme scheme);
/// Parses a spelling of flux_schemes(); throws core::InputError otherwise.
FluxScheme parse_flux_scheme(const std::string& name);

/// Parameters of the flux functions.
struct FluxOptions {
  double entropy_fix = 0.1;          ///< Roe: Harten's delta of the acoustic waves / Roe-averaged sound speed
  double entropy_fix_linear = 0.05;  ///< Roe: the same for the entropy and shear waves (0: exact contacts)
  /// Roe: Rieper's low-Mach fix (J. Comput. Phys. 230, 2011): the normal-velocity jump in the acoustic wave
  /// strengths is scaled by z = min(1, M_local), so that the pressure fluctuations scale with M^2.
  bool low_mach_fix = false;
  /// Roe: > 0 gives the Weiss-Smith preconditioned dissipation P |P^-1 A| dU, consistent with the low-Mach
  /// preconditioner of the pseudo-time term, with reference velocity Ur = min(c, max(|u|, this speed)).
  double preconditioning_floor = 0.0;
  double mach_ref = 0.3;  ///< AUSM+-up: reference (free-stream) Mach number of the low-speed scaling
};

// Every flux below is per unit face area through the unit normal n, in the frame of a face moving
// with normal speed grid_speed (ALE): F = (rho q, rho u q + p n, rho E q + p u.n) with q = u.n - grid_speed.

/// The exact (physical) flux of one state.
State euler_flux(const Primitive& w, const Vector3& n, double grid_speed, const IdealGas& gas);

/// Roe's approximate Riemann solver with Harten's entropy fix on the acoustic waves (Blazek, Computational Fluid
/// Dynamics, 2nd ed., Sec. 4.3.3), optionally with Rieper's low-Mach fix (FluxOptions::low_mach_fix).
State roe_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed, const IdealGas& gas,
               const FluxOptions& options);

/// The Weiss-Smith preconditioned Roe dissipation D = P |P^-1 A| dU through unit normal n (the flux is
/// 1/2 (F_L + F_R - D)), with P the pseudo-time preconditioner of preconditioning.hpp at reference velocity ur.
/// On the acoustic subspace spanned by e = (1, u, H) and m = (0, n, U) the matrix P^-1 A acts as
/// K = [[b U, b], [c^2, U]] (b = Ur^2/c^2, eigenvalues u' +- c'), so |K| = a0 I + a1 K with
/// a1 = (|l+| - |l-|)/(l+ - l-), a0 = (l+ |l-| - l- |l+|)/(l+ - l-); the entropy and shear parts keep |U|.
/// Reduces to Roe's dissipation for ur = c.
State preconditioned_roe_dissipation(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                                     double ur_floor, const IdealGas& gas, const FluxOptions& options);

/// HLLC (Toro, Spruce and Speares 1994) with Einfeldt/Roe wave-speed estimates (Batten et al. 1997).
State hllc_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed, const IdealGas& gas,
                const FluxOptions& options);

/// AUSM+-up for all speeds (Liou, J. Comput. Phys. 214 (2006) 137-170), K_p = 0.25, K_u = 0.75, sigma = 1.
State ausm_up_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                   const IdealGas& gas, const FluxOptions& options);

/// Rusanov (local Lax-Friedrichs): the most dissipative, for robustness and tests.
State rusanov_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                   const IdealGas& gas, const FluxOptions& options);

/// Dispatches to one of the fluxes above.
State convective_flux(FluxScheme scheme, const Primitive& left, const Primitive& right, const Vector3& n,
                      double grid_speed, const IdealGas& gas, const FluxOptions& options);

/// Viscous flux through an area vector `area` (not unit): (0, tau.S, (tau u + k grad T).S) with
/// tau = mu (grad u + grad u^T) - 2/3 mu (div u) I; grad_u(i, j) = d u_i / d x_j.
State viscous_flux(const Vector3& u, const Matrix3& grad_u, const Vector3& grad_t, double mu, double k,
                   const Vector3& area);

}  // namespace bfsi::fluid::fv
