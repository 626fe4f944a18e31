// Exact solution of the one-dimensional Riemann problem of the Euler equations (Toro, Ch. 4).
#pragma once

namespace bfsi::fluid::fv {

/// One side of a Riemann problem (density, velocity, pressure), or the solution at one point.
struct Riemann1D {
  double rho = 1.0, u = 0.0, p = 1.0;
};

/// Pressure and velocity of the star region. Throws core::InputError if vacuum forms.
Riemann1D riemann_star(const Riemann1D& left, const Riemann1D& right, double gamma);

/// The self-similar solution at s = (x - x0) / t.
Riemann1D exact_riemann(const Riemann1D& left, const Riemann1D& right, double gamma, double s);

}  // namespace bfsi::fluid::fv
