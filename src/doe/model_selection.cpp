// Choosing a model: hierarchical backward elimination by p-value and Design-Expert's fit summary.
#include "doe/model_selection.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace bfsi::doe {

FitResult backward_elimination(const Model& start, const Matrix& coded, const Vector& y,
                               const std::vector<Factor>& factors, double alpha_out, bool hierarchical,
                               std::vector<std::string>& removed) {
  removed.clear();
  FitResult fit = fit_model(start, coded, y, factors);
  if (fit.df_residual <= 0) {
    throw core::InputError(
        "backward elimination needs residual degrees of freedom: the model is saturated "
        "(use a smaller --model, or Lenth's method on the effects)");
  }
  while (fit.model.n_terms() > 1) {
    std::size_t worst = fit.model.n_terms();
    double worst_p = alpha_out;
    for (std::size_t t = 0; t < fit.model.n_terms(); ++t) {
      if (fit.model.terms()[t].is_intercept()) continue;
      if (hierarchical && !fit.model.removable(t)) continue;
      const double p = fit.coefficients[t].p;
      if (std::isfinite(p) && p > worst_p) {
        worst_p = p;
        worst = t;
      }
    }
    if (worst == fit.model.n_terms()) break;
    removed.push_back(fit.coefficients[worst].term);
    fit = fit_model(fit.model.without(worst), coded, y, factors);
  }
  return fit;
}

std::vector<FitSummaryRow> fit_summary(const Matrix& coded, const Vector& y, const std::vector<std::string>& names,
                                       double alpha) {
  std::vector<FitSummaryRow> rows;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double previous_ss = 0, previous_df = 0;
  bool first = true;
  for (const std::string spec : {"mean", "linear", "2fi", "quadratic", "cubic"}) {
    if (spec == "cubic" && names.size() > 10) break;
    const Model model = spec == std::string("mean") ? Model({Term{std::vector<int>(names.size(), 0)}}, names, "mean")
                                                    : Model::parse(spec, names);
    if (model.n_terms() > 2000) break;
    FitResult fit;
    try {
      fit = fit_model(model, coded, y);
    } catch (const core::InputError&) {
      break;  // a model too large for the data ends the summary
    }
    FitSummaryRow row;
    row.model = spec;
    row.n_terms = fit.model.n_terms();
    row.n_aliased = fit.aliased.size();
    row.r2 = fit.r2;
    row.adj_r2 = fit.adj_r2;
    row.pred_r2 = fit.pred_r2;
    const AnovaRow* lof = fit.anova_row("Lack of fit");
    row.lack_of_fit_p = lof ? lof->p : nan;
    row.sequential_f = nan;
    row.sequential_p = nan;
    if (!first) {
      const double extra_df = previous_df - fit.df_residual;
      if (extra_df > 0 && fit.df_residual > 0 && fit.mse > 0) {
        row.sequential_f = ((previous_ss - fit.ss_residual) / extra_df) / fit.mse;
        row.sequential_p = f_p_value(row.sequential_f, extra_df, fit.df_residual);
      }
    }
    first = false;
    previous_ss = fit.ss_residual;
    previous_df = fit.df_residual;
    rows.push_back(row);
    if (fit.df_residual <= 0) break;  // larger models add nothing estimable with a test
  }
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    if (it->model != "mean" && it->n_aliased == 0 && std::isfinite(it->sequential_p) && it->sequential_p < alpha) {
      it->suggested = true;
      break;
    }
  }
  return rows;
}

}  // namespace bfsi::doe
