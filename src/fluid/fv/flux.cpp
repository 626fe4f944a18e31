// Numerical fluxes of the Euler equations and the viscous flux.
#include "fluid/fv/flux.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

const io::EnumRegistry<FluxScheme>& flux_schemes() {
  static const io::EnumRegistry<FluxScheme> registry(
      "flux scheme", {{FluxScheme::roe, "roe", "Roe's approximate Riemann solver (Harten's entropy fix)"},
                      {FluxScheme::hllc, "hllc", "HLLC"},
                      {FluxScheme::ausm_up, "ausm_up", "AUSM+-up (Liou 2006), all speeds"},
                      {FluxScheme::rusanov, "rusanov", "Rusanov (local Lax-Friedrichs)"}});
  return registry;
}

std::string to_string(FluxScheme scheme) {
  return flux_schemes().name(scheme);
}

FluxScheme parse_flux_scheme(const std::string& name) {
  return flux_schemes().parse(name);
}

State euler_flux(const Primitive& w, const Vector3& n, double grid_speed, const IdealGas& gas) {
  const double vn = w[1] * n.x() + w[2] * n.y() + w[3] * n.z();
  const double q = vn - grid_speed;
  const double rho_e = w[4] / (gas.gamma - 1.0) + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  State f;
  f << w[0] * q, w[0] * w[1] * q + w[4] * n.x(), w[0] * w[2] * q + w[4] * n.y(), w[0] * w[3] * q + w[4] * n.z(),
      rho_e * q + w[4] * vn;
  return f;
}

namespace {

struct RoeAverage {
  double rho, u, v, w, h, c, vn;
};

RoeAverage roe_average(const Primitive& l, const Primitive& r, const Vector3& n, const IdealGas& gas) {
  const double sl = std::sqrt(l[0]), sr = std::sqrt(r[0]);
  const double inv = 1.0 / (sl + sr);
  RoeAverage a{};
  a.rho = sl * sr;
  a.u = (sl * l[1] + sr * r[1]) * inv;
  a.v = (sl * l[2] + sr * r[2]) * inv;
  a.w = (sl * l[3] + sr * r[3]) * inv;
  a.h = (sl * total_enthalpy(l, gas) + sr * total_enthalpy(r, gas)) * inv;
  const double q2 = a.u * a.u + a.v * a.v + a.w * a.w;
  a.c = std::sqrt(std::max((gas.gamma - 1.0) * (a.h - 0.5 * q2), 1e-300));
  a.vn = a.u * n.x() + a.v * n.y() + a.w * n.z();
  return a;
}

/// Harten's entropy fix: |lambda| smoothed to (lambda^2 + delta^2) / (2 delta) below delta.
double harten(double lambda, double delta) {
  const double a = std::abs(lambda);
  return a >= delta ? a : 0.5 * (lambda * lambda + delta * delta) / delta;
}

}  // namespace

State preconditioned_roe_dissipation(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                                     double ur_floor, const IdealGas& gas, const FluxOptions& options) {
  const RoeAverage a = roe_average(left, right, n, gas);
  const double q = a.vn - grid_speed;
  const double c2 = a.c * a.c;
  const double speed = std::sqrt(a.u * a.u + a.v * a.v + a.w * a.w);
  const double ur = std::min(a.c, std::max(speed, ur_floor));
  const double b = ur * ur / c2;
  // Entropy and shear waves: |U| with the linear-wave entropy fix at a width that scales with Ur.
  const double delta_linear = options.entropy_fix_linear * ur;
  const double s = delta_linear > 0.0 ? harten(q, delta_linear) : std::abs(q);
  // Preconditioned acoustic speeds u' +- c' and the coefficients of |K| = a0 I + a1 K.
  const double alpha = 0.5 * (1.0 - b);
  const double cp = std::sqrt(alpha * alpha * q * q + ur * ur);
  const double lp = q * (1.0 - alpha) + cp, lm = q * (1.0 - alpha) - cp;
  const double delta = std::max(options.entropy_fix * cp, 1e-300);
  const double alp = harten(lp, delta), alm = harten(lm, delta);
  const double a1 = (alp - alm) / (lp - lm), a0 = (lp * alm - lm * alp) / (lp - lm);

  const Primitive dw = right - left;
  const double dvn = dw[1] * n.x() + dw[2] * n.y() + dw[3] * n.z();
  const State du = to_conservative(right, gas) - to_conservative(left, gas);
  // Acoustic coordinates of dU in the basis (e, m): dp / c^2 and rho dU_n.
  const double ea = dw[4] / c2, ma = a.rho * dvn;
  const double ea2 = a0 * ea + a1 * (b * q * ea + b * ma);
  const double ma2 = a0 * ma + a1 * (c2 * ea + q * ma);
  State e, m;
  e << 1.0, a.u, a.v, a.w, a.h;
  m << 0.0, n.x(), n.y(), n.z(), a.vn;
  return s * (du - ea * e - ma * m) + (ea2 / b) * e + ma2 * m;
}

State roe_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed, const IdealGas& gas,
               const FluxOptions& options) {
  if (options.preconditioning_floor > 0.0) {
    return 0.5 *
           (euler_flux(left, n, grid_speed, gas) + euler_flux(right, n, grid_speed, gas) -
            preconditioned_roe_dissipation(left, right, n, grid_speed, options.preconditioning_floor, gas, options));
  }
  const RoeAverage a = roe_average(left, right, n, gas);
  const double delta = std::max(options.entropy_fix * a.c, 1e-300);
  const double q = a.vn - grid_speed;
  // The acoustic (genuinely nonlinear) waves get the full fix; the linear waves a separate width
  // (zero keeps a stationary contact exact, a small one makes |lambda| smooth at stagnation points,
  // which steady implicit solves need).
  // Rieper's fix: z dvn in the acoustic strengths, z = min(1, max(M_left, M_right)) (1 without the fix).
  // The width of the linear waves' entropy fix scales with z too: a width of a fraction of c would
  // swamp the entropy and shear waves, whose speed is |u| ~ M c.
  double z = 1.0;
  if (options.low_mach_fix) {
    const double ml = velocity(left).norm() / sound_speed(left, gas),
                 mr = velocity(right).norm() / sound_speed(right, gas);
    z = std::min(1.0, std::max(ml, mr));
  }
  const double l1 = harten(q - a.c, delta), l4 = harten(q + a.c, delta);
  const double delta_linear = options.entropy_fix_linear * z * a.c;
  const double l2 = delta_linear > 0.0 ? harten(q, delta_linear) : std::abs(q);

  const double drho = right[0] - left[0];
  const double dp = right[4] - left[4];
  const double du = right[1] - left[1], dv = right[2] - left[2], dw = right[3] - left[3];
  const double dvn = du * n.x() + dv * n.y() + dw * n.z();
  const double c2 = a.c * a.c;

  // Wave strengths and right eigenvectors (acoustic waves 1 and 4, entropy and shear waves 2-3).
  const double s1 = l1 * (dp - a.rho * a.c * z * dvn) / (2.0 * c2);
  const double s4 = l4 * (dp + a.rho * a.c * z * dvn) / (2.0 * c2);
  const double s2 = l2 * (drho - dp / c2);
  const double s3 = l2 * a.rho;
  State diss;
  diss[0] = s1 + s4 + s2;
  diss[1] = s1 * (a.u - a.c * n.x()) + s4 * (a.u + a.c * n.x()) + s2 * a.u + s3 * (du - dvn * n.x());
  diss[2] = s1 * (a.v - a.c * n.y()) + s4 * (a.v + a.c * n.y()) + s2 * a.v + s3 * (dv - dvn * n.y());
  diss[3] = s1 * (a.w - a.c * n.z()) + s4 * (a.w + a.c * n.z()) + s2 * a.w + s3 * (dw - dvn * n.z());
  diss[4] = s1 * (a.h - a.c * a.vn) + s4 * (a.h + a.c * a.vn) + s2 * 0.5 * (a.u * a.u + a.v * a.v + a.w * a.w) +
            s3 * (a.u * du + a.v * dv + a.w * dw - a.vn * dvn);
  return 0.5 * (euler_flux(left, n, grid_speed, gas) + euler_flux(right, n, grid_speed, gas) - diss);
}

State hllc_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed, const IdealGas& gas,
                const FluxOptions&) {
  const RoeAverage a = roe_average(left, right, n, gas);
  const double cl = sound_speed(left, gas), cr = sound_speed(right, gas);
  const double vl = left[1] * n.x() + left[2] * n.y() + left[3] * n.z();
  const double vr = right[1] * n.x() + right[2] * n.y() + right[3] * n.z();
  const double ql = vl - grid_speed, qr = vr - grid_speed, qa = a.vn - grid_speed;
  const double sl = std::min(ql - cl, qa - a.c);
  const double sr = std::max(qr + cr, qa + a.c);
  if (sl >= 0.0) return euler_flux(left, n, grid_speed, gas);
  if (sr <= 0.0) return euler_flux(right, n, grid_speed, gas);
  const double ml = left[0] * (sl - ql), mr = right[0] * (sr - qr);
  const double sm = (mr * qr - ml * ql + left[4] - right[4]) / (mr - ml);
  const double p_star = left[4] + ml * (sm - ql);

  // Star state of one side: Rankine-Hugoniot across its wave, contact moving at sm + grid_speed.
  auto star = [&](const Primitive& w, double s, double qk, double vk) {
    const State u = to_conservative(w, gas);
    const double factor = 1.0 / (s - sm);
    State us;
    us[0] = w[0] * (s - qk) * factor;
    us[1] = ((s - qk) * u[1] + (p_star - w[4]) * n.x()) * factor;
    us[2] = ((s - qk) * u[2] + (p_star - w[4]) * n.y()) * factor;
    us[3] = ((s - qk) * u[3] + (p_star - w[4]) * n.z()) * factor;
    us[4] = ((s - qk) * u[4] - w[4] * vk + p_star * (sm + grid_speed)) * factor;
    return us;
  };
  if (sm >= 0.0) {
    return euler_flux(left, n, grid_speed, gas) + sl * (star(left, sl, ql, vl) - to_conservative(left, gas));
  }
  return euler_flux(right, n, grid_speed, gas) + sr * (star(right, sr, qr, vr) - to_conservative(right, gas));
}

State ausm_up_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                   const IdealGas& gas, const FluxOptions& options) {
  constexpr double kp = 0.25, ku = 0.75, sigma = 1.0, beta = 1.0 / 8.0;
  const double g = gas.gamma;
  const double vl = left[1] * n.x() + left[2] * n.y() + left[3] * n.z();
  const double vr = right[1] * n.x() + right[2] * n.y() + right[3] * n.z();
  const double ql = vl - grid_speed, qr = vr - grid_speed;
  const double hl = total_enthalpy(left, gas), hr = total_enthalpy(right, gas);
  // Interface speed of sound from the critical speeds (Liou 2006, Eq. 30).
  const double csl = std::sqrt(2.0 * (g - 1.0) / (g + 1.0) * hl);
  const double csr = std::sqrt(2.0 * (g - 1.0) / (g + 1.0) * hr);
  const double a = std::min(csl * csl / std::max(csl, ql), csr * csr / std::max(csr, -qr));
  const double ml = ql / a, mr = qr / a;
  const double mbar2 = 0.5 * (ml * ml + mr * mr);
  const double mo2 = std::min(1.0, std::max(mbar2, options.mach_ref * options.mach_ref));
  const double mo = std::sqrt(mo2);
  const double fa = mo * (2.0 - mo);
  const double alpha = 3.0 / 16.0 * (-4.0 + 5.0 * fa * fa);

  auto m1 = [](double m, double s) { return 0.5 * (m + s * std::abs(m)); };
  auto m2 = [](double m, double s) { return s * 0.25 * (m + s) * (m + s); };
  auto m4 = [&](double m, double s) {
    return std::abs(m) >= 1.0 ? m1(m, s) : m2(m, s) * (1.0 - s * 16.0 * beta * m2(m, -s));
  };
  auto p5 = [&](double m, double s) {
    return std::abs(m) >= 1.0 ? m1(m, s) / m : m2(m, s) * ((s * 2.0 - m) - s * 16.0 * alpha * m * m2(m, -s));
  };
  const double rho_half = 0.5 * (left[0] + right[0]);
  const double m_half = m4(ml, 1.0) + m4(mr, -1.0) -
                        kp / fa * std::max(1.0 - sigma * mbar2, 0.0) * (right[4] - left[4]) / (rho_half * a * a);
  const double pl5 = p5(ml, 1.0), pr5 = p5(mr, -1.0);
  const double p_half = pl5 * left[4] + pr5 * right[4] - ku * pl5 * pr5 * (left[0] + right[0]) * fa * a * (qr - ql);
  const double mass = a * m_half * (m_half > 0.0 ? left[0] : right[0]);
  const Primitive& up = m_half > 0.0 ? left : right;
  const double h = m_half > 0.0 ? hl : hr;
  State f;
  f << mass, mass * up[1] + p_half * n.x(), mass * up[2] + p_half * n.y(), mass * up[3] + p_half * n.z(),
      mass * h + p_half * grid_speed;
  return f;
}

State rusanov_flux(const Primitive& left, const Primitive& right, const Vector3& n, double grid_speed,
                   const IdealGas& gas, const FluxOptions&) {
  const double vl = left[1] * n.x() + left[2] * n.y() + left[3] * n.z() - grid_speed;
  const double vr = right[1] * n.x() + right[2] * n.y() + right[3] * n.z() - grid_speed;
  const double lambda = std::max(std::abs(vl) + sound_speed(left, gas), std::abs(vr) + sound_speed(right, gas));
  return 0.5 * (euler_flux(left, n, grid_speed, gas) + euler_flux(right, n, grid_speed, gas) -
                lambda * (to_conservative(right, gas) - to_conservative(left, gas)));
}

State convective_flux(FluxScheme scheme, const Primitive& left, const Primitive& right, const Vector3& n,
                      double grid_speed, const IdealGas& gas, const FluxOptions& options) {
  switch (scheme) {
    case FluxScheme::roe:
      return roe_flux(left, right, n, grid_speed, gas, options);
    case FluxScheme::hllc:
      return hllc_flux(left, right, n, grid_speed, gas, options);
    case FluxScheme::ausm_up:
      return ausm_up_flux(left, right, n, grid_speed, gas, options);
    case FluxScheme::rusanov:
      return rusanov_flux(left, right, n, grid_speed, gas, options);
  }
  return roe_flux(left, right, n, grid_speed, gas, options);
}

State viscous_flux(const Vector3& u, const Matrix3& grad_u, const Vector3& grad_t, double mu, double k,
                   const Vector3& area) {
  const double divergence = grad_u.trace();
  Matrix3 tau = mu * (grad_u + grad_u.transpose());
  tau.diagonal().array() -= 2.0 / 3.0 * mu * divergence;
  const Vector3 traction = tau * area;
  State f;
  f << 0.0, traction.x(), traction.y(), traction.z(), u.dot(traction) + k * grad_t.dot(area);
  return f;
}

}  // namespace bfsi::fluid::fv
