// DOE charts: Pareto of effects with its significance line, half-normal, main effects, interactions, residuals,
// contributions.
#pragma once

#include <filesystem>
#include <vector>

#include "doe/analysis.hpp"
#include "report/plot.hpp"

namespace bfsi::report {

/// Pareto chart of the absolute standardized effects (t, or effect / PSE for a saturated two-level
/// fit), largest first, with the line of significance at level alpha (t_{1-alpha/2, df}).
BarChart pareto_chart(const doe::Analysis& analysis);
/// Half-normal plot of the absolute effects of a two-level design, labelled, with Lenth's ME line
/// (or the t-based critical effect) where it applies.
Figure half_normal_plot(const doe::Analysis& analysis);
/// Mean response at each level of each factor, against the coded level so all factors share an axis.
Figure main_effects_plot(const doe::Analysis& analysis);
/// Mean response against the levels of one factor, one line per level of another.
Figure interaction_plot(const doe::InteractionMeans& interaction, const std::string& response);
/// Normal probability plot of the residuals (Blom scores) with the line of a normal sample.
Figure residual_normal_plot(const doe::Analysis& analysis);
/// Residuals against fitted values.
Figure residual_fitted_plot(const doe::Analysis& analysis);
/// Percent contribution of each term (its SS over the total SS).
BarChart contribution_chart(const doe::Analysis& analysis);
/// Mean S/N at each level of each factor (Taguchi), against the coded level.
Figure sn_main_effects_plot(const doe::Analysis& analysis);

/// Writes every chart that applies to `analysis` into `folder` (PNG and SVG); returns the file stems.
std::vector<std::filesystem::path> write_doe_charts(const doe::Analysis& analysis, const std::filesystem::path& folder);

}  // namespace bfsi::report
