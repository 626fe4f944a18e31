// Effects of two-level designs, percent contributions, and Lenth's method for unreplicated (saturated) designs.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "doe/regression.hpp"

namespace bfsi::doe {

/// Lenth's (1989) pseudo standard error and margins of error of m effects.
struct LenthResult {
  double s0 = 0;   ///< 1.5 * median |effect|
  double pse = 0;  ///< 1.5 * median of the |effects| below 2.5 s0
  double df = 0;   ///< m / 3
  double alpha = 0.05;
  double t = 0;               ///< t_{1-alpha/2, m/3}
  double me = 0;              ///< margin of error t * PSE
  double t_simultaneous = 0;  ///< t_{gamma, m/3}, gamma = (1 + (1-alpha)^(1/m)) / 2
  double sme = 0;             ///< simultaneous margin of error
};

/// Lenth's method on a list of effects (at least 2). Throws core::InputError for fewer.
LenthResult lenth(std::span<const double> effects, double alpha = 0.05);

/// One effect of a two-level design.
struct Effect {
  std::string term;
  double effect = 0;  ///< mean response at +1 minus mean at -1: twice the coded coefficient
  double coefficient = 0;
  double ss = 0;             ///< adjusted sum of squares of the term
  double percent = 0;        ///< ss / total ss * 100
  double standardized = 0;   ///< t value, or effect / PSE for a saturated design
  double p = 0;              ///< from the residual t test, or Lenth's t with m/3 df
  bool significant = false;  ///< p < alpha
};

/// A term's share of the total (corrected) sum of squares.
struct Contribution {
  std::string source;
  double ss = 0;
  double percent = 0;
};

/// True if every column of `coded` holds only -1 and +1 (centre points at 0 allowed).
bool is_two_level(const Matrix& coded);

/// Effects of every non-intercept term of a fit of a two-level design; with no residual degrees of
/// freedom their significance comes from Lenth's method (returned in `lenth_out`).
std::vector<Effect> two_level_effects(const FitResult& fit, double alpha, std::optional<LenthResult>& lenth_out);

/// Each term's adjusted SS as a percent of the total SS, then the residual (Design-Expert's "% contribution").
std::vector<Contribution> contributions(const FitResult& fit);

}  // namespace bfsi::doe
