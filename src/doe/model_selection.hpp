// Choosing a model: hierarchical backward elimination by p-value and Design-Expert's fit summary.
#pragma once

#include <string>
#include <vector>

#include "doe/regression.hpp"

namespace bfsi::doe {

/// Removes, one at a time, the term with the largest p-value above `alpha_out` (among terms no other
/// term contains, when `hierarchical`), refitting each time. `removed` receives the terms in the order
/// they left. Needs residual degrees of freedom: throws core::InputError for a saturated start.
FitResult backward_elimination(const Model& start, const Matrix& coded, const Vector& y,
                               const std::vector<Factor>& factors, double alpha_out, bool hierarchical,
                               std::vector<std::string>& removed);

/// One line of the fit summary: a model of the sequence mean, linear, 2FI, quadratic, cubic.
struct FitSummaryRow {
  std::string model;
  std::size_t n_terms = 0;                    ///< estimable terms
  std::size_t n_aliased = 0;                  ///< terms the design cannot estimate
  double sequential_f = 0, sequential_p = 0;  ///< extra SS over the previous model, vs this model's MSE
  double lack_of_fit_p = 0;                   ///< NaN without pure error
  double r2 = 0, adj_r2 = 0, pred_r2 = 0;
  bool suggested = false;  ///< highest non-aliased model whose sequential p < alpha
};

/// Fits mean, linear, 2FI, quadratic and cubic models and compares them side by side.
std::vector<FitSummaryRow> fit_summary(const Matrix& coded, const Vector& y,
                                       const std::vector<std::string>& factor_names, double alpha = 0.05);

}  // namespace bfsi::doe
