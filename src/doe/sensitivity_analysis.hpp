// Sensitivity and uncertainty analysis of a table of runs (a campaign's results or a sampled surrogate): Sobol'
// indices of a Saltelli sample, Morris effects of a Morris design, statistics and exceedance of any sample; JSON
// and text output.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "doe/morris.hpp"
#include "doe/sobol_indices.hpp"
#include "doe/uncertainty.hpp"
#include "io/files.hpp"

namespace bfsi::doe {

/// What to compute from the runs.
enum class SensitivityMethod { automatic, sobol, morris, uncertainty };

/// Parses "auto", "sobol", "morris", "uncertainty"; throws core::InputError.
SensitivityMethod parse_sensitivity_method(const std::string& text);

/// The results for one response. `values` are the responses of the independent samples (A and B of a
/// Saltelli sample, every run of a Monte Carlo sample; none for Morris), which `uncertainty` summarises.
struct SensitivityResult {
  std::string response;
  std::optional<SobolIndices> sobol;
  std::optional<MorrisResult> morris;
  std::optional<UncertaintySummary> uncertainty;
  std::vector<double> values;
};

/// Runs in coded units (rows in run order) and one response (NaN: failed run). `automatic` takes
/// Sobol' indices of a Saltelli sample (and the statistics of its A and B runs), Morris effects of a Morris
/// design, else the statistics of the sample. Throws core::InputError when the method does not fit the runs.
SensitivityResult analyze_sensitivity(const Matrix& coded, const Vector& y, const std::vector<std::string>& factors,
                                      const std::string& response, SensitivityMethod method,
                                      const SobolOptions& options, const std::vector<Limit>& limits);

/// The factor columns (NAME with NAME_coded) of a table and its coded values; failed runs' empty response
/// cells become NaN in response_column().
struct RunTable {
  std::vector<std::string> factors;
  Matrix coded;
};
/// The rows of a campaign's results.csv that belong to its design (its `kind` column is "design"; the
/// nominal and check runs are left out); a table without a `kind` column as it is.
io::CsvTable design_runs(const io::CsvTable& table);
/// Reads the factors from the NAME_coded columns of `table`. Throws core::InputError if there are none.
RunTable read_run_table(const io::CsvTable& table);
/// A response column: numbers, NaN for empty, nan or NA cells. Throws core::InputError for other text.
Vector response_column(const io::CsvTable& table, const std::string& name);

nlohmann::json to_json(const SobolIndices& indices);
nlohmann::json to_json(const MorrisResult& result);
nlohmann::json to_json(const UncertaintySummary& summary);
/// {"response", "sobol" | null, "morris" | null, "uncertainty" | null}.
nlohmann::json to_json(const SensitivityResult& result);

std::string to_text(const SobolIndices& indices);
std::string to_text(const MorrisResult& result);
std::string to_text(const UncertaintySummary& summary);
std::string to_text(const SensitivityResult& result);

/// Analytic and sampled indices of a surrogate side by side, with the difference (sampled - analytic) of
/// every index and whether the analytic value lies in the sampled interval.
std::string comparison_text(const SobolIndices& analytic, const SobolIndices& sampled);
nlohmann::json comparison_json(const SobolIndices& analytic, const SobolIndices& sampled);

}  // namespace bfsi::doe
