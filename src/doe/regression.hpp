// Ordinary least squares of a polynomial model: coefficients, ANOVA, R^2 statistics, lack of fit and predictions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "doe/factor.hpp"
#include "doe/model.hpp"

namespace bfsi::doe {

/// One estimated coefficient in coded units.
struct Coefficient {
  std::string term;
  double estimate = 0;
  double se = 0;   ///< standard error (NaN without residual degrees of freedom)
  double t = 0;    ///< estimate / se
  double p = 0;    ///< two-sided p-value of t with the residual degrees of freedom
  double vif = 1;  ///< variance inflation factor (1 for orthogonal columns)
};

/// One row of an ANOVA table; F and p are NaN where they do not apply.
struct AnovaRow {
  std::string source;
  double df = 0, ss = 0, ms = 0, f = 0, p = 0;
};

/// Montgomery's single-degree-of-freedom test for curvature in a two-level design with centre points.
struct CurvatureTest {
  double ss = 0;
  double mean_factorial = 0, mean_center = 0;
  double f = 0, p = 0;  ///< against pure error; NaN without it
};

/// A term of the fitted polynomial written in natural units ("L", "L*W", "ln(D)^2").
struct NaturalCoefficient {
  std::string term;
  double estimate = 0;
};

/// The result of fit_model().
struct FitResult {
  Model model;                       ///< the terms estimated (aliased terms removed)
  std::vector<std::string> aliased;  ///< terms dropped: linear combinations of earlier terms
  std::vector<Factor> factors;       ///< for natural units (may be coded_factor()s)
  Vector beta;                       ///< coefficients in coded units, in model term order
  Matrix cov_unscaled;               ///< (X'X)^-1
  std::vector<Coefficient> coefficients;
  std::vector<NaturalCoefficient> natural;  ///< empty unless every factor has a range
  /// Model, each term (adjusted, type III SS), Residual, Lack of fit and Pure error (when there are
  /// replicated points), Total (corrected).
  std::vector<AnovaRow> anova;
  std::optional<CurvatureTest> curvature;
  std::size_t n_obs = 0;
  double df_residual = 0, mse = 0, s = 0;
  double ss_total = 0, ss_residual = 0, ss_pure_error = 0, df_pure_error = 0;
  double mean = 0;
  double r2 = 0, adj_r2 = 0, pred_r2 = 0, press = 0;  ///< NaN where undefined (no residual df, leverage 1)
  Vector y, fitted, residuals, leverage, standardized_residuals;
  Matrix coded;  ///< the design points used

  /// The ANOVA row of a source, or nullptr.
  const AnovaRow* anova_row(const std::string& source) const;
  /// The coefficient of a term, or nullptr.
  const Coefficient* coefficient(const std::string& term) const;
};

/// Fits `model` to responses `y` at the coded points (rows of `coded`) by least squares through a
/// Householder QR of the model matrix. Terms that are linear combinations of earlier ones (aliases
/// in a fraction, or a model larger than the design supports) are dropped and listed. Throws
/// core::InputError when there are fewer points than estimable terms' needs or the data hold NaN.
FitResult fit_model(const Model& model, const Matrix& coded, const Vector& y, const std::vector<Factor>& factors = {});

/// A fitted value with its confidence interval (mean response) and prediction interval (one new run).
struct Prediction {
  double value = 0, se_fit = 0;
  double ci_low = 0, ci_high = 0, pi_low = 0, pi_high = 0;  ///< NaN without residual df
};

/// The prediction at one coded point, with intervals at `confidence` (Student t, residual df).
Prediction predict(const FitResult& fit, const Vector& coded_point, double confidence = 0.95);

/// Two-sided p-value of a t statistic with `df` degrees of freedom (Boost.Math); NaN if df <= 0.
double t_p_value(double t, double df);
/// Upper-tail p-value of an F statistic (Boost.Math); NaN if a df <= 0 or F is not finite.
double f_p_value(double f, double df1, double df2);
/// Student t quantile for a two-sided interval of `confidence` (e.g. 0.95 -> t_{0.975, df}).
double t_quantile(double confidence, double df);

}  // namespace bfsi::doe
