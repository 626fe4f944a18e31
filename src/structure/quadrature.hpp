// Gauss-Legendre quadrature on [-1, 1], shared by the strip models.
#pragma once

#include <vector>

namespace bfsi::structure {

struct GaussRule {
  std::vector<double> points;   ///< in (-1, 1), ascending
  std::vector<double> weights;  ///< sum 2
};

/// The n-point Gauss-Legendre rule (exact for polynomials of degree 2n - 1), by Newton's method on
/// the Legendre polynomial P_n.
GaussRule gauss_legendre(int n);

}  // namespace bfsi::structure
