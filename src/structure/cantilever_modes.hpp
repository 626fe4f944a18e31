// Natural modes of a clamped-free Euler-Bernoulli strip (Eq. 10): analytic for a uniform strip,
// Hermite-cubic finite elements for EI(s), rhoA(s) that vary; with the integrals the modal model uses.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "structure/strip_config.hpp"

namespace bfsi::structure {

/// The i-th root (1-based) of cos(bL) cosh(bL) = -1, the clamped-free frequency equation:
/// 1.8751041, 4.6940911, 7.8547574, ... (Newton's method to round-off).
double cantilever_beta_l(int i);

/// Circular frequency (rad/s) of mode i (1-based) of a uniform clamped-free strip.
double cantilever_omega(int i, double length, double EI, double rhoA);

/// Value and slope of the analytic mode i (1-based) of a uniform cantilever of length L at s, in the
/// classical form cosh bs - cos bs - sigma (sinh bs - sin bs) (tip value +-2), evaluated without the
/// cancellation of large cosh and sinh.
double cantilever_shape(int i, double length, double s);

/// Modes W_i normalised to unit modal mass (integral of rhoA W_i W_j = delta_ij), with the tip value
/// positive, and every integral of them that the modal model needs, for loads given at `stations`
/// per unit length and linear between them.
struct ModeSet {
  std::string source;  ///< "analytic" or "fe-hermite (N elements)"
  double length = 0.0;
  std::vector<double> stations;   ///< s_j (m)
  Vector omega;                   ///< natural circular frequencies (rad/s), ascending
  Matrix shape;                   ///< W_i(s_j): n_stations x n_modes (1/sqrt(kg))
  Vector tip_shape;               ///< W_i(L)
  Matrix load;                    ///< Q = load * f: integral of W_i N_j ds (n_modes x n_stations)
  Vector participation;           ///< L_i = integral of rhoA W_i ds (sqrt(kg))
  Vector rotation_participation;  ///< M_i = integral of rhoA s W_i ds (sqrt(kg) m)
  double mass = 0.0;              ///< integral of rhoA ds
  double first_moment = 0.0;      ///< integral of rhoA s ds
  double second_moment = 0.0;     ///< integral of rhoA s^2 ds
  /// Value of all modes at any s in [0, L] (the mode shapes between stations).
  std::function<Vector(double)> evaluate;

  int n_modes() const { return static_cast<int>(omega.size()); }
  int n_stations() const { return static_cast<int>(stations.size()); }
};

/// The first config.n_modes analytic modes of a uniform strip (config.uniform() must hold).
ModeSet analytic_modes(const StripConfig& config);

/// The first config.n_modes modes of config.n_segments Hermite-cubic elements (generalised symmetric
/// eigenproblem K phi = omega^2 M phi, consistent mass, Gauss quadrature of EI(s) and rhoA(s)).
ModeSet fe_modes(const StripConfig& config);

/// Analytic modes for model = modal, FE modes otherwise (the linearised modes of the nonlinear model).
ModeSet compute_modes(const StripConfig& config);

}  // namespace bfsi::structure
