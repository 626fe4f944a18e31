// Inverse design: every value of one factor that gives a target response, the other factors fixed.
#pragma once

#include <vector>

#include "doe/surrogate.hpp"

namespace bfsi::doe {

/// One root of surrogate(x) = target in the free factor.
struct InverseSolution {
  double coded = 0;
  double natural = 0;
  double slope = 0;           ///< d response / d coded factor at the root
  bool extrapolated = false;  ///< outside the factor's coded range [-1, 1]
};

/// Every root of surrogate(point with factor `factor` = x) = target for x in [coded_low, coded_high],
/// found by a scan of `n_scan` intervals for sign changes, each refined by TOMS 748 (Boost.Math).
/// `point` holds the coded values of the other factors (its entry for `factor` is ignored).
/// Throws core::InputError if another factor has no value.
std::vector<InverseSolution> solve_for_factor(const Surrogate& surrogate, std::size_t factor, double target,
                                              const Vector& point, double coded_low = -1.0, double coded_high = 1.0,
                                              std::size_t n_scan = 4000);

}  // namespace bfsi::doe
