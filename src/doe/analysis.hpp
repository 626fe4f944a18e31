// The analysis of a designed experiment from a table of runs: fit, ANOVA, effects, Lenth, S/N, as text and JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "doe/effects.hpp"
#include "doe/general_linear_model.hpp"
#include "doe/model_selection.hpp"
#include "doe/regression.hpp"
#include "doe/signal_to_noise.hpp"
#include "io/files.hpp"

namespace bfsi::doe {

/// What to analyse and how.
struct AnalysisOptions {
  std::string response;              ///< the response column
  std::vector<std::string> repeats;  ///< more columns with repeats of the response (Taguchi S/N)
  std::string model = "2fi";         ///< see Model::parse
  /// The factor columns. Empty: every column NAME that has a NAME_coded column beside it (the CSV
  /// that `bfsi doe design` writes). A factor without a range takes it from the data.
  std::vector<Factor> factors;
  bool coded_input = false;  ///< the factor columns hold coded values
  double alpha = 0.05;       ///< significance level of the tests, Lenth and the Pareto line
  bool backward = false;     ///< hierarchical backward elimination of the model
  double alpha_out = 0.10;   ///< p-value above which backward elimination removes a term
  bool hierarchical = true;
  std::optional<SnKind> sn;       ///< Taguchi S/N analysis of the response (and repeats)
  double sn_target = 0.0;         ///< y0 of nominal-target
  std::vector<std::string> pool;  ///< factors pooled into the error of the ANOVA on S/N
  bool fit_summary = true;        ///< compare mean, linear, 2FI, quadratic, cubic
  /// Factors analysed as categorical ("all": every factor): a general linear model of their level
  /// means (main effects) beside the polynomial fit.
  std::vector<std::string> categorical;
};

/// The factor settings and responses read from a table.
struct DesignData {
  std::string source;
  std::vector<Factor> factors;               ///< with ranges (given, from the coded column, or from the data)
  Matrix coded, natural;                     ///< runs x factors
  Vector y;                                  ///< the response
  std::vector<std::vector<double>> repeats;  ///< per run: the response and its repeat columns
  std::vector<std::size_t> rows;  ///< row of the table of each run (rows with a missing response are dropped)
};

/// Reads factor columns and responses from a table. Rows whose response is empty or NaN (failed runs)
/// are dropped with a warning. Throws core::InputError naming the file, column and line of bad cells.
DesignData read_design_data(const io::CsvTable& table, const AnalysisOptions& options);

/// Mean response at each level of one factor (main-effects plot).
struct LevelMeans {
  std::string factor;
  std::vector<double> levels;  ///< natural values
  std::vector<double> means;
};

/// Mean response at each combination of the levels of two factors (interaction plot).
struct InteractionMeans {
  std::string factor_a, factor_b;
  std::vector<double> levels_a, levels_b;
  Matrix means;  ///< levels_a x levels_b; NaN where no run sits
};

/// Everything analyze() finds.
struct Analysis {
  AnalysisOptions options;
  DesignData data;
  FitResult fit;
  bool two_level = false;
  std::vector<Effect> effects;       ///< two-level designs
  std::optional<LenthResult> lenth;  ///< saturated two-level fits
  std::vector<Contribution> contributions;
  std::vector<FitSummaryRow> fit_summary;
  std::vector<std::string> eliminated;   ///< backward elimination, in order
  std::vector<LevelMeans> main_effects;  ///< factors with at most 7 distinct levels
  std::vector<InteractionMeans> interactions;
  std::optional<TaguchiResult> taguchi;
  std::optional<GeneralLinearModel> glm;  ///< the categorical factors (options.categorical)
};

/// Analyses a table of runs (the library entry of `bfsi doe analyze`; a campaign calls it on its results).
Analysis analyze(const io::CsvTable& table, const AnalysisOptions& options);
/// Same on data already read.
Analysis analyze(DesignData data, const AnalysisOptions& options);

/// The --json document of an analysis (schema in docs/doe.md).
nlohmann::json to_json(const Analysis& analysis);
/// The readable report of an analysis.
std::string to_text(const Analysis& analysis);

}  // namespace bfsi::doe
