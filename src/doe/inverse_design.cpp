// Inverse design: every value of one factor that gives a target response, the other factors fixed.
#include "doe/inverse_design.hpp"

#include <boost/math/tools/roots.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::doe {

std::vector<InverseSolution> solve_for_factor(const Surrogate& surrogate, std::size_t factor, double target,
                                              const Vector& point, double coded_low, double coded_high,
                                              std::size_t n_scan) {
  if (factor >= surrogate.factors.size()) throw core::LogicError("solve_for_factor: factor index");
  if (!(coded_high > coded_low) || !std::isfinite(coded_low) || !std::isfinite(coded_high)) {
    throw core::InputError(
        fmt::format("solve: the range of '{}' must have low < high", surrogate.factors[factor].name));
  }
  if (!std::isfinite(target)) throw core::InputError("solve: the target must be a finite number");
  Vector x = point;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    if (static_cast<std::size_t>(j) != factor && !std::isfinite(x(j))) {
      throw core::InputError(fmt::format("solve: give a value for factor '{}' (--at {}=...)",
                                         surrogate.factors[static_cast<std::size_t>(j)].name,
                                         surrogate.factors[static_cast<std::size_t>(j)].name));
    }
  }
  const auto j = static_cast<Eigen::Index>(factor);
  auto g = [&](double v) {
    Vector p = x;
    p(j) = v;
    return surrogate.value(p) - target;
  };
  const double step = (coded_high - coded_low) / static_cast<double>(n_scan);
  std::vector<double> roots;
  double a = coded_low, ga = g(a);
  // Scale of the response for deciding that a value is zero.
  const double scale = std::max({1.0, std::abs(target), std::abs(ga)});
  if (std::abs(ga) <= 1e-14 * scale) roots.push_back(a);
  for (std::size_t i = 1; i <= n_scan; ++i) {
    const double b = i == n_scan ? coded_high : coded_low + static_cast<double>(i) * step, gb = g(b);
    if (std::abs(gb) <= 1e-14 * scale) {
      roots.push_back(b);
    } else if (std::abs(ga) > 1e-14 * scale && (ga < 0) != (gb < 0)) {
      boost::uintmax_t iterations = 200;
      const auto bracket =
          boost::math::tools::toms748_solve(g, a, b, ga, gb, boost::math::tools::eps_tolerance<double>(50), iterations);
      roots.push_back(0.5 * (bracket.first + bracket.second));
    }
    a = b;
    ga = gb;
  }
  if (roots.size() > 100) {
    throw core::InputError(
        fmt::format("solve: the response equals {} over whole stretches of '{}' (it hardly depends on "
                    "it there): no isolated solution",
                    target, surrogate.factors[factor].name));
  }
  std::vector<InverseSolution> out;
  const Factor& f = surrogate.factors[factor];
  for (double r : roots) {
    const double h = 1e-6 * std::max(1.0, std::abs(r));
    InverseSolution s;
    s.coded = r;
    s.natural = f.to_natural(r);
    s.slope = (g(r + h) - g(r - h)) / (2 * h);
    s.extrapolated = r < -1.0 - 1e-12 || r > 1.0 + 1e-12;
    out.push_back(s);
  }
  return out;
}

}  // namespace bfsi::doe
