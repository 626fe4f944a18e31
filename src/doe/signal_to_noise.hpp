// Taguchi analysis: S/N ratios (Eqs. 21-23), response tables per level, optimal levels and ANOVA on S/N.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "doe/factor.hpp"
#include "doe/regression.hpp"

namespace bfsi::doe {

/// The quality characteristic of an S/N ratio.
enum class SnKind {
  smaller,           ///< Eq. 21: -10 log10(mean y^2)
  larger,            ///< Eq. 23: -10 log10(mean 1/y^2)
  nominal,           ///< nominal-the-best, mean and variance: 10 log10(ybar^2 / s^2)
  nominal_variance,  ///< nominal-the-best, variance only: -10 log10(s^2)
  nominal_target,    ///< Eq. 22: -10 log10(mean (y - y0)^2) about the nominal value y0
};

/// "smaller", "larger", "nominal", "nominal-variance", "nominal-target".
std::string to_string(SnKind kind);
/// Parses the names above (and "smaller-the-better", "larger-the-better", "nominal-the-best").
SnKind parse_sn_kind(std::string_view text);

/// The S/N ratio of the repeats of one run, in dB. Throws core::InputError where it is undefined
/// (a zero y for larger, fewer than 2 repeats or zero variance for the nominal forms).
double sn_ratio(SnKind kind, std::span<const double> y, double target = 0.0);

/// Mean S/N and mean response at each level of one factor, Taguchi's response table.
struct LevelTable {
  std::string factor;
  std::vector<double> levels;  ///< natural values
  std::vector<double> mean_sn, mean_response;
  double delta_sn = 0, delta_mean = 0;  ///< max - min over the levels
  int rank_sn = 0, rank_mean = 0;       ///< 1 for the largest delta
  std::size_t best_level = 0;           ///< index of the largest mean S/N
};

/// The result of taguchi_analysis().
struct TaguchiResult {
  SnKind kind = SnKind::smaller;
  double target = 0;
  std::vector<double> sn;        ///< S/N of each distinct run
  std::vector<double> run_mean;  ///< mean response of each distinct run
  Matrix settings;               ///< natural settings of each distinct run
  std::vector<LevelTable> tables;
  std::vector<double> optimum;  ///< natural level of each factor that maximises S/N
  double grand_sn = 0, grand_mean = 0;
  double predicted_sn = 0, predicted_mean = 0;  ///< additive model at the optimum
  std::vector<AnovaRow> anova;                  ///< each factor, Error (when df remain), Total; on the S/N values
  std::vector<double> percent;                  ///< contribution of each ANOVA row except Total
};

/// Taguchi analysis of runs at the natural `settings` (rows; identical rows are repeats of one run)
/// with one or more responses per row (`responses[i]` the repeats of row i). The factors named in
/// `pool` go into the error term of the ANOVA on S/N (Taguchi's pooling; needed when a saturated
/// array leaves no error degrees of freedom); their rows are marked "(pooled)".
TaguchiResult taguchi_analysis(const Matrix& settings, const std::vector<std::vector<double>>& responses,
                               const std::vector<Factor>& factors, SnKind kind, double target = 0.0,
                               const std::vector<std::string>& pool = {});

}  // namespace bfsi::doe
