// RANS turbulence: the model choice and its case-file settings, and the point kernels of Menter's k-omega
// SST model in its 2003 form (Menter, Kuntz and Langtry, Turbulence Heat and Mass Transfer 4, 2003;
// NASA TMR "SST-2003"): blending functions, eddy viscosity, sources, the wall value of omega and the
// free-stream values from intensity and viscosity ratio; and of the standard k-epsilon model with
// standard wall functions (Launder and Spalding, Comput. Methods Appl. Mech. Eng. 3, 1974). Free
// functions on plain values, tested alone.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/enum_registry.hpp"

namespace bfsi::fluid::fv {

enum class TurbulenceModel {
  none,       ///< laminar (or inviscid) flow: no extra variables
  sst,        ///< Menter k-omega SST (2003), integrated to the wall (y+ ~ 1)
  k_epsilon,  ///< standard k-epsilon (Launder-Spalding 1974) with standard wall functions (y+ ~ 30-100)
};
/// The spellings of the turbulence models (fluid.fv.turbulence.model).
const io::EnumRegistry<TurbulenceModel>& turbulence_models();
std::string to_string(TurbulenceModel model);
/// Parses a spelling of turbulence_models(); throws core::InputError with the list otherwise.
TurbulenceModel parse_turbulence_model(const std::string& name);

/// [fluid.fv.turbulence]
struct TurbulenceSettings {
  TurbulenceModel model = TurbulenceModel::none;
  double intensity = 0.001;       ///< free-stream turbulence intensity I: k = 3/2 (I |u|)^2
  double viscosity_ratio = 0.01;  ///< free-stream mu_t / mu: omega = rho k / (ratio mu), epsilon = C_mu k omega
  double prandtl = 0.9;           ///< turbulent Prandtl number Pr_t of the turbulent heat flux
  int sweeps = 2;                 ///< symmetric Gauss-Seidel sweeps of the implicit turbulence update
  /// Convection of k and omega / epsilon: 1 upwind; 2 limited linear reconstruction from the upwind cell
  /// (deferred correction, taken only while the flow itself runs at second order).
  int order = 1;
  bool enabled() const { return model != TurbulenceModel::none; }
  int n_vars() const { return enabled() ? 2 : 0; }
};

/// The constants of SST-2003; phi = F1 phi_1 + (1 - F1) phi_2 blends the inner (k-omega) and outer
/// (k-epsilon) sets.
struct SstConstants {
  double sigma_k1 = 0.85, sigma_omega1 = 0.5, beta1 = 0.075, gamma1 = 5.0 / 9.0;
  double sigma_k2 = 1.0, sigma_omega2 = 0.856, beta2 = 0.0828, gamma2 = 0.44;
  double beta_star = 0.09, a1 = 0.31;
  double production_limit = 10.0;  ///< P_k <= 10 beta* rho k omega (2003; 20 in 1994)
  double cd_floor = 1e-10;         ///< CD_komega >= 1e-10 (2003)
};
inline constexpr SstConstants kSst{};

inline double blend(double f1, double inner, double outer) {
  return f1 * inner + (1.0 - f1) * outer;
}

/// F1, F2 and CD_komega at one point: rho, k, omega, laminar mu, wall distance d and grad k . grad omega.
///   CD = max(2 rho sigma_w2 / omega grad k . grad omega, 1e-10)
///   arg1 = min(max(sqrt(k) / (beta* omega d), 500 nu / (d^2 omega)), 4 rho sigma_w2 k / (CD d^2)), F1 = tanh(arg1^4)
///   arg2 = max(2 sqrt(k) / (beta* omega d), 500 nu / (d^2 omega)), F2 = tanh(arg2^2)
struct SstBlending {
  double f1 = 1.0, f2 = 1.0, cd = 0.0;
};
inline SstBlending sst_blending(double rho, double k, double omega, double mu, double d, double dk_dot_domega) {
  const SstConstants& c = kSst;
  SstBlending b;
  b.cd = std::max(2.0 * rho * c.sigma_omega2 / omega * dk_dot_domega, c.cd_floor);
  const double nu = mu / rho;
  const double sqrt_k = std::sqrt(std::max(k, 0.0));
  const double turbulent = sqrt_k / (c.beta_star * omega * d);
  const double viscous = 500.0 * nu / (d * d * omega);
  const double arg1 = std::min(std::max(turbulent, viscous), 4.0 * rho * c.sigma_omega2 * k / (b.cd * d * d));
  const double arg2 = std::max(2.0 * turbulent, viscous);
  b.f1 = std::tanh(arg1 * arg1 * arg1 * arg1);
  b.f2 = std::tanh(arg2 * arg2);
  return b;
}

/// mu_t = rho a1 k / max(a1 omega, S F2), S = sqrt(2 S_ij S_ij) the strain-rate magnitude (SST-2003).
inline double sst_eddy_viscosity(double rho, double k, double omega, double strain, double f2) {
  return rho * kSst.a1 * std::max(k, 0.0) / std::max(kSst.a1 * omega, strain * f2);
}

/// Volume sources of the two equations at one point, split for a positivity-preserving implicit update:
/// explicit parts that are never negative, and destruction rates r >= 0 (1/s) taken implicitly as
/// -r (rho phi). With shear = 2 S^d_ij S^d_ij (the deviatoric strain, so P = mu_t shear = tau_ij du_i/dx_j
/// without the 2/3 rho k part of the stress, which is dropped as in TMR's standard form):
///   k:     P_k = min(mu_t shear, 10 beta* rho k omega),  destruction beta* rho omega k
///   omega: gamma rho shear (= gamma/nu_t P unlimited), destruction beta rho omega^2,
///          cross diffusion CD = 2 (1 - F1) rho sigma_w2 / omega grad k . grad omega (its negative part implicit)
struct SstSources {
  double production_k = 0.0;       ///< kg/(m s^3)
  double destruction_k = 0.0;      ///< 1/s, times rho k
  double production_omega = 0.0;   ///< kg/(m^3 s^2), cross diffusion's positive part included
  double destruction_omega = 0.0;  ///< 1/s, times rho omega (cross diffusion's negative part included)
  double cross_diffusion = 0.0;    ///< CD, signed (for output and tests)
};
inline SstSources sst_sources(double rho, double k, double omega, double mu_t, double shear, double f1,
                              double dk_dot_domega) {
  const SstConstants& c = kSst;
  SstSources s;
  const double k_pos = std::max(k, 0.0);
  s.production_k = std::min(mu_t * shear, c.production_limit * c.beta_star * rho * k_pos * omega);
  s.destruction_k = c.beta_star * omega;
  const double gamma = blend(f1, c.gamma1, c.gamma2), beta = blend(f1, c.beta1, c.beta2);
  s.cross_diffusion = 2.0 * (1.0 - f1) * rho * c.sigma_omega2 / omega * dk_dot_domega;
  s.production_omega = gamma * rho * shear + std::max(s.cross_diffusion, 0.0);
  s.destruction_omega = beta * omega + std::max(-s.cross_diffusion, 0.0) / (rho * omega);
  return s;
}

/// Menter's wall value omega_w = 10 * 6 nu / (beta1 d1^2), d1 the distance of the first cell centre.
inline double sst_wall_omega(double mu, double rho, double d1) {
  return 60.0 * mu / (rho * kSst.beta1 * d1 * d1);
}

/// Free-stream k and omega from the intensity I and viscosity ratio r: k = 3/2 (I |u|)^2, omega = rho k / (r mu).
struct FreestreamTurbulence {
  double k = 0.0, omega = 0.0;
};
inline FreestreamTurbulence freestream_turbulence(double rho, double speed, double mu, double intensity,
                                                  double viscosity_ratio) {
  FreestreamTurbulence t;
  t.k = 1.5 * (intensity * speed) * (intensity * speed);
  t.omega = rho * t.k / (viscosity_ratio * mu);
  return t;
}

// ---- Standard k-epsilon (Launder and Spalding 1974) ----

/// The constants of the standard model (Launder and Spalding 1974).
struct KEpsilonConstants {
  double c_mu = 0.09, c_e1 = 1.44, c_e2 = 1.92, sigma_k = 1.0, sigma_e = 1.3;
  double production_limit = 10.0;  ///< P_k <= 10 rho epsilon (the SST limiter written with epsilon = beta* k omega)
};
inline constexpr KEpsilonConstants kKEpsilon{};

/// A floor on k (m^2/s^2) only where k divides (the rates eps / k); k itself is never clipped.
inline constexpr double kKFloor = 1e-20;

/// mu_t = C_mu rho k^2 / epsilon.
inline double ke_eddy_viscosity(double rho, double k, double epsilon) {
  const double k_pos = std::max(k, 0.0);
  return kKEpsilon.c_mu * rho * k_pos * k_pos / epsilon;
}

/// Volume sources of the k and epsilon equations at one point, split like SstSources: explicit parts
/// >= 0 and destruction rates r >= 0 (1/s) taken implicitly as -r (rho phi). With shear = 2 S^d_ij S^d_ij:
///   k:       P_k = min(mu_t shear, 10 rho eps),   destruction rho eps = (eps / k) rho k
///   epsilon: C_e1 (eps / k) P_k,                  destruction C_e2 rho eps^2 / k = (C_e2 eps / k) rho eps
/// With mu_t = C_mu rho k^2 / eps the epsilon production is C_e1 min(C_mu rho k shear, 10 rho eps^2 / k),
/// which stays finite as k -> 0.
struct KEpsilonSources {
  double production_k = 0.0;         ///< kg/(m s^3)
  double destruction_k = 0.0;        ///< 1/s, times rho k
  double production_epsilon = 0.0;   ///< kg/(m s^4)
  double destruction_epsilon = 0.0;  ///< 1/s, times rho epsilon
};
inline KEpsilonSources ke_sources(double rho, double k, double epsilon, double mu_t, double shear) {
  const KEpsilonConstants& c = kKEpsilon;
  KEpsilonSources s;
  const double k_pos = std::max(k, 0.0), k_div = std::max(k, kKFloor);
  s.production_k = std::min(mu_t * shear, c.production_limit * rho * epsilon);
  s.destruction_k = epsilon / k_div;
  s.production_epsilon =
      c.c_e1 * std::min(c.c_mu * rho * k_pos * shear, c.production_limit * rho * epsilon * epsilon / k_div);
  s.destruction_epsilon = c.c_e2 * epsilon / k_div;
  return s;
}

/// The log law u+ = ln(E y+) / kappa and the viscous sublayer u+ = y+ of the standard wall functions.
struct WallFunctionConstants {
  double kappa = 0.41,
         e = 9.8;  ///< E = exp(kappa B): B = 5.57 (the other common pair, kappa 0.4187 and E 9.793: B 5.45)
};
inline constexpr WallFunctionConstants kWallFunction{};

/// The switch y*_s between the sublayer and the log law: where y+ = ln(E y+) / kappa, so that the wall
/// stress is continuous. 11.53 for kappa 0.41 and E 9.8 (the often quoted 11.225 is the same point for
/// kappa 0.4187, E 9.793). Fixed-point iteration y <- ln(E y) / kappa, a contraction (factor 1 / (kappa y)
/// ~ 0.2) near the root.
inline double log_law_switch(const WallFunctionConstants& c = kWallFunction) {
  double y = 11.0;
  for (int it = 0; it < 100; ++it) {
    const double next = std::log(c.e * y) / c.kappa;
    if (std::abs(next - y) < 1e-14 * y) return next;
    y = next;
  }
  return y;
}

/// u+ of the two-layer law at y+: y+ below the switch, ln(E y+) / kappa above it.
inline double wall_law_u_plus(double y_plus, const WallFunctionConstants& c = kWallFunction) {
  return y_plus <= log_law_switch(c) ? y_plus : std::log(c.e * y_plus) / c.kappa;
}

/// The friction velocity u_tau for which the two-layer law passes through speed u at wall distance y
/// (kinematic viscosity nu): u / u_tau = f(y u_tau / nu). In the sublayer u_tau = sqrt(nu u / y); in
/// the log layer Newton's method on g(u_tau) = kappa u / u_tau - ln(E y u_tau / nu), which is convex and
/// decreasing, so Newton from the sublayer value (below the root) converges monotonically.
inline double log_law_friction_velocity(double u, double y, double nu, const WallFunctionConstants& c = kWallFunction) {
  const double speed = std::abs(u);
  if (speed == 0.0) return 0.0;
  double u_tau = std::sqrt(nu * speed / y);
  if (y * u_tau / nu <= log_law_switch(c)) return u_tau;
  u_tau = std::min(u_tau, speed * c.kappa / std::log(c.e * log_law_switch(c)));
  for (int it = 0; it < 50; ++it) {
    const double g = c.kappa * speed / u_tau - std::log(c.e * y * u_tau / nu);
    const double dg = -c.kappa * speed / (u_tau * u_tau) - 1.0 / u_tau;
    const double step = g / dg;
    u_tau -= step;
    if (std::abs(step) < 1e-14 * u_tau) break;
  }
  return u_tau;
}

/// The standard wall function in the wall-adjacent cell (Launder and Spalding 1974), with
/// the velocity scale of k, u_k = C_mu^(1/4) k^(1/2), and y* = rho u_k y / mu at the cell centre:
///   y* > y*_s: tau_w = rho u_k kappa U / ln(E y*)      (log law)
///   y* <= y*_s: tau_w = mu U / y                       (viscous sublayer)
///   production P_k = tau_w u_k / (kappa y)             (tau_w dU/dy with the log-law gradient)
///   epsilon = C_mu^(3/4) k^(3/2) / (kappa y)           (equilibrium length scale kappa y / C_mu^(3/4))
/// U is the speed tangential to the wall, y the normal distance of the cell centre. wall_viscosity is
/// tau_w y / U: the viscosity that gives tau_w in the two-point wall gradient of the momentum equation.
struct WallFunction {
  double y_star = 0.0;
  double tau_w = 0.0;           ///< Pa, opposing the tangential velocity
  double wall_viscosity = 0.0;  ///< Pa s
  double production_k = 0.0;    ///< kg/(m s^3)
  double epsilon = 0.0;         ///< m^2/s^3
};
inline WallFunction wall_function(double rho, double mu, double k, double u, double y,
                                  const WallFunctionConstants& c = kWallFunction) {
  WallFunction w;
  const double k_pos = std::max(k, 0.0);
  const double u_k = std::pow(kKEpsilon.c_mu, 0.25) * std::sqrt(k_pos);
  w.y_star = rho * u_k * y / mu;
  const double speed = std::abs(u);
  w.wall_viscosity = w.y_star > log_law_switch(c) ? rho * u_k * c.kappa * y / std::log(c.e * w.y_star) : mu;
  w.tau_w = w.wall_viscosity * speed / y;
  w.production_k = w.tau_w * u_k / (c.kappa * y);
  w.epsilon = std::pow(kKEpsilon.c_mu, 0.75) * std::pow(k_pos, 1.5) / (c.kappa * y);
  return w;
}

/// Free-stream epsilon from the free-stream k and omega of freestream_turbulence(): mu_t = ratio mu
/// = C_mu rho k^2 / epsilon, so epsilon = C_mu k omega.
inline double freestream_epsilon(const FreestreamTurbulence& t) {
  return kKEpsilon.c_mu * t.k * t.omega;
}

}  // namespace bfsi::fluid::fv
