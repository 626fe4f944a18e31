// Aerodynamic coefficients tabulated against incidence (and Mach), interpolated bilinearly.
#include "fluid/quasi_steady/coefficient_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace bfsi::fluid::quasi_steady {
namespace {

/// Index i of the interval [x_i, x_{i+1}] holding x (clamped) and the weight of x_{i+1}.
std::pair<std::size_t, double> bracket(const std::vector<double>& grid, double x) {
  if (grid.size() == 1 || x <= grid.front()) return {0, 0.0};
  if (x >= grid.back()) return {grid.size() - 2, 1.0};
  const auto upper = std::upper_bound(grid.begin(), grid.end(), x);
  const auto i = static_cast<std::size_t>(upper - grid.begin()) - 1;
  return {i, (x - grid[i]) / (grid[i + 1] - grid[i])};
}

}  // namespace

CoefficientTable::CoefficientTable(std::vector<double> alpha_deg, std::vector<double> mach, std::vector<double> values,
                                   bool odd, const char* name)
    : alpha_deg_(std::move(alpha_deg)), mach_(std::move(mach)), values_(std::move(values)), odd_(odd) {
  if (alpha_deg_.size() < 2) throw core::InputError(fmt::format("{}: needs at least two incidences", name));
  if (mach_.empty()) throw core::InputError(fmt::format("{}: needs at least one Mach number", name));
  if (values_.size() != alpha_deg_.size() * mach_.size()) {
    throw core::InputError(fmt::format("{}: {} values for {} incidences x {} Mach numbers", name, values_.size(),
                                       alpha_deg_.size(), mach_.size()));
  }
  if (!std::is_sorted(alpha_deg_.begin(), alpha_deg_.end()) || alpha_deg_.front() < 0.0 || alpha_deg_.back() > 180.0 ||
      std::adjacent_find(alpha_deg_.begin(), alpha_deg_.end()) != alpha_deg_.end()) {
    throw core::InputError(fmt::format("{}: incidences must rise strictly within [0, 180] deg", name));
  }
  if (!std::is_sorted(mach_.begin(), mach_.end()) || std::adjacent_find(mach_.begin(), mach_.end()) != mach_.end()) {
    throw core::InputError(fmt::format("{}: Mach numbers must rise strictly", name));
  }
}

double CoefficientTable::operator()(double alpha, double mach) const {
  double degrees = std::remainder(alpha * 180.0 / std::numbers::pi, 360.0);
  double sign = 1.0;
  if (degrees < 0.0) {
    degrees = -degrees;
    sign = odd_ ? -1.0 : 1.0;
  }
  const auto [ia, wa] = bracket(alpha_deg_, degrees);
  const auto [im, wm] = bracket(mach_, mach);
  const std::size_t n = alpha_deg_.size();
  const auto at = [&](std::size_t m, std::size_t a) { return values_[m * n + std::min(a, n - 1)]; };
  const std::size_t im1 = std::min(im + 1, mach_.size() - 1);
  const double low = (1 - wa) * at(im, ia) + wa * at(im, ia + 1);
  const double high = (1 - wa) * at(im1, ia) + wa * at(im1, ia + 1);
  return sign * ((1 - wm) * low + wm * high);
}

}  // namespace bfsi::fluid::quasi_steady
