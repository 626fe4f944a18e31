// Low-Mach (all-speed) preconditioning of the pseudo-time derivative: Weiss & Smith (AIAA J. 33, 1995)
// written in conservative variables, with the reference velocity of Venkateswaran & Merkle (1999)
// for dual time stepping.
#pragma once

#include <algorithm>
#include <cmath>

#include "fluid/fv/block_system.hpp"
#include "fluid/fv/gas.hpp"

namespace bfsi::fluid::fv {

/// Settings of the preconditioner.
struct PreconditioningOptions {
  bool enabled = false;
  /// Ur >= cutoff |u_inf|: keeps the preconditioner regular at stagnation points.
  double cutoff = 1.0;
  /// Dual time: Ur >= length / (pi dt), the unsteady limit (Venkateswaran & Merkle); 0: the
  /// reference length of the loads.
  double unsteady_length = 0.0;
};

/// Weiss-Smith reference velocity Ur = min(c, max(|u|, floor)); `floor` gathers the cut-off, the
/// viscous (nu / h) and the unsteady (L / (pi dt)) limits.
inline double reference_velocity(double speed, double sound, double floor) {
  return std::min(sound, std::max(speed, floor));
}

/// Spectral radius |u'| + c' of the preconditioned system P^-1 dF/dU through a face with relative normal
/// velocity q: u' = q (1 - alpha), c' = sqrt(alpha^2 q^2 + Ur^2), alpha = (1 - Ur^2 / c^2) / 2.
/// Equals |q| + c for Ur = c.
inline double preconditioned_radius(double q, double sound, double ur) {
  const double alpha = 0.5 * (1.0 - ur * ur / (sound * sound));
  return std::abs(q * (1.0 - alpha)) + std::sqrt(alpha * alpha * q * q + ur * ur);
}

/// The pseudo-time matrix in conservative variables, P = Gamma (dU/dQ)^-1 with Q = (p, u, v, w, T):
/// Gamma differs from dU/dQ only in its pressure column (theta = 1/Ur^2 - rho_T/(rho c_p) instead of
/// rho_p), so P = I + (1/Ur^2 - 1/c^2) e (dp/dU)^T with e = (1, u, v, w, H) and
/// dp/dU = (gamma - 1) (|u|^2/2, -u, -v, -w, 1). Its one non-unit eigenvalue is c^2/Ur^2.
inline Block preconditioning_matrix(const Primitive& w, double ur, const IdealGas& gas) {
  const double c2 = gas.gamma * w[4] / w[0];
  const double factor = 1.0 / (ur * ur) - 1.0 / c2;
  Eigen::Matrix<double, kNumVars, 1> e, dp;
  const double q2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
  e << 1.0, w[1], w[2], w[3], total_enthalpy(w, gas);
  dp << 0.5 * q2, -w[1], -w[2], -w[3], 1.0;
  dp *= gas.gamma - 1.0;
  return Block::Identity() + factor * e * dp.transpose();
}

}  // namespace bfsi::fluid::fv
