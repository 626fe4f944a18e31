// Aerodynamic coefficients tabulated against incidence (and Mach), interpolated bilinearly.
#pragma once

#include <vector>

namespace bfsi::fluid::quasi_steady {

/// C(alpha, M) on a grid of incidences (deg, 0..180 ascending) and Mach numbers (ascending).
/// Negative incidence uses the symmetry of an axisymmetric body: C(-a) = sign * C(a), with
/// sign = -1 for odd coefficients (C_N, C_m) and +1 for even ones (C_A).
class CoefficientTable {
 public:
  CoefficientTable() = default;
  /// `values` holds n_mach rows of n_alpha values. Throws core::InputError on inconsistent sizes.
  CoefficientTable(std::vector<double> alpha_deg, std::vector<double> mach, std::vector<double> values, bool odd,
                   const char* name);

  /// Value at incidence `alpha` (rad) and Mach `mach`; Mach is clamped to the table, incidence
  /// wrapped to [-180, 180] degrees.
  double operator()(double alpha, double mach) const;
  bool single_mach() const { return mach_.size() == 1; }
  double table_mach() const { return mach_.front(); }

 private:
  std::vector<double> alpha_deg_, mach_, values_;
  bool odd_ = true;
};

}  // namespace bfsi::fluid::quasi_steady
