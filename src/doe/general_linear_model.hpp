// General linear model of categorical factors: the response explained by the mean of each level of
// each factor (main effects), as Minitab fits Taguchi and general factorial designs.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"
#include "doe/regression.hpp"

namespace bfsi::doe {

/// The fitted level means of one categorical factor.
struct CategoricalFactor {
  std::string name;
  std::vector<double> levels;        ///< natural values, ascending
  std::vector<double> effects;       ///< level mean - grand mean of the fitted model (sum 0)
  std::vector<double> fitted_means;  ///< grand mean + effect (the least-squares level means)
  std::vector<std::size_t> counts;   ///< observations at each level
};

/// The result of fit_general_linear_model().
struct GeneralLinearModel {
  std::vector<CategoricalFactor> factors;
  /// One row per factor (adjusted SS, levels - 1 df, F against the residual), Residual, Lack of fit
  /// and Pure error (when settings repeat), Total.
  std::vector<AnovaRow> anova;
  double grand_mean = 0;  ///< the intercept of the effect coding: mean of the level means
  double r2 = 0, adj_r2 = 0, s = 0, df_residual = 0;
  std::size_t n_obs = 0;
};

/// Fits y = mu + sum_j tau_j(level of factor j) with sum-to-zero effects by least squares: column
/// l < L_j - 1 of factor j is +1 at its level l, -1 at its last level, 0 elsewhere. The adjusted SS of
/// a factor is the rise of the residual SS when its columns are left out (type III). `settings` holds
/// the natural value of each factor per observation (rows). Throws core::InputError when a factor
/// has one level or the model has no residual degree of freedom left for its terms to be estimated.
GeneralLinearModel fit_general_linear_model(const Matrix& settings, const Vector& y,
                                            const std::vector<std::string>& names);

}  // namespace bfsi::doe
