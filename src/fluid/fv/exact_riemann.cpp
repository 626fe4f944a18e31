// Exact Riemann solver (Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, Ch. 4).
#include "fluid/fv/exact_riemann.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

namespace {

/// Toro's f_K(p) and its derivative: velocity change across a shock (p > p_K) or a rarefaction.
void pressure_function(double p, const Riemann1D& k, double gamma, double& f, double& df) {
  const double c = std::sqrt(gamma * k.p / k.rho);
  if (p > k.p) {
    const double a = 2.0 / ((gamma + 1.0) * k.rho);
    const double b = (gamma - 1.0) / (gamma + 1.0) * k.p;
    const double s = std::sqrt(a / (p + b));
    f = (p - k.p) * s;
    df = s * (1.0 - 0.5 * (p - k.p) / (b + p));
  } else {
    const double ratio = p / k.p;
    f = 2.0 * c / (gamma - 1.0) * (std::pow(ratio, (gamma - 1.0) / (2.0 * gamma)) - 1.0);
    df = 1.0 / (k.rho * c) * std::pow(ratio, -(gamma + 1.0) / (2.0 * gamma));
  }
}

}  // namespace

Riemann1D riemann_star(const Riemann1D& left, const Riemann1D& right, double gamma) {
  const double cl = std::sqrt(gamma * left.p / left.rho), cr = std::sqrt(gamma * right.p / right.rho);
  BFSI_REQUIRE(2.0 * (cl + cr) / (gamma - 1.0) > right.u - left.u,
               core::InputError("exact Riemann solver: the initial data create a vacuum"));
  double p = std::max(1e-8, 0.5 * (left.p + right.p) - 0.125 * (right.u - left.u) * (left.rho + right.rho) * (cl + cr));
  for (int it = 0; it < 100; ++it) {
    double fl, dfl, fr, dfr;
    pressure_function(p, left, gamma, fl, dfl);
    pressure_function(p, right, gamma, fr, dfr);
    const double next = std::max(1e-12 * p, p - (fl + fr + right.u - left.u) / (dfl + dfr));
    const double change = 2.0 * std::abs(next - p) / (next + p);
    p = next;
    if (change < 1e-14) break;
  }
  double fl, dfl, fr, dfr;
  pressure_function(p, left, gamma, fl, dfl);
  pressure_function(p, right, gamma, fr, dfr);
  return {0.0, 0.5 * (left.u + right.u) + 0.5 * (fr - fl), p};
}

Riemann1D exact_riemann(const Riemann1D& left, const Riemann1D& right, double gamma, double s) {
  const Riemann1D star = riemann_star(left, right, gamma);
  const double g1 = (gamma - 1.0) / (gamma + 1.0);
  const double ps = star.p, us = star.u;
  if (s <= us) {
    const Riemann1D& k = left;
    const double c = std::sqrt(gamma * k.p / k.rho);
    if (ps > k.p) {  // left shock
      const double speed =
          k.u - c * std::sqrt((gamma + 1.0) / (2.0 * gamma) * ps / k.p + (gamma - 1.0) / (2.0 * gamma));
      if (s <= speed) return k;
      return {k.rho * (ps / k.p + g1) / (g1 * ps / k.p + 1.0), us, ps};
    }
    const double cs = c * std::pow(ps / k.p, (gamma - 1.0) / (2.0 * gamma));
    if (s <= k.u - c) return k;
    if (s >= us - cs) return {k.rho * std::pow(ps / k.p, 1.0 / gamma), us, ps};
    const double factor = 2.0 / (gamma + 1.0) + g1 / c * (k.u - s);
    return {k.rho * std::pow(factor, 2.0 / (gamma - 1.0)), 2.0 / (gamma + 1.0) * (c + 0.5 * (gamma - 1.0) * k.u + s),
            k.p * std::pow(factor, 2.0 * gamma / (gamma - 1.0))};
  }
  const Riemann1D& k = right;
  const double c = std::sqrt(gamma * k.p / k.rho);
  if (ps > k.p) {  // right shock
    const double speed = k.u + c * std::sqrt((gamma + 1.0) / (2.0 * gamma) * ps / k.p + (gamma - 1.0) / (2.0 * gamma));
    if (s >= speed) return k;
    return {k.rho * (ps / k.p + g1) / (g1 * ps / k.p + 1.0), us, ps};
  }
  const double cs = c * std::pow(ps / k.p, (gamma - 1.0) / (2.0 * gamma));
  if (s >= k.u + c) return k;
  if (s <= us + cs) return {k.rho * std::pow(ps / k.p, 1.0 / gamma), us, ps};
  const double factor = 2.0 / (gamma + 1.0) - g1 / c * (k.u - s);
  return {k.rho * std::pow(factor, 2.0 / (gamma - 1.0)), 2.0 / (gamma + 1.0) * (-c + 0.5 * (gamma - 1.0) * k.u + s),
          k.p * std::pow(factor, 2.0 * gamma / (gamma - 1.0))};
}

}  // namespace bfsi::fluid::fv
