// A response as a polynomial in coded factors, fitted or read from a file: what predict, solve and optimize use.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "doe/regression.hpp"
#include "io/schema.hpp"

namespace bfsi::doe {

/// y = sum beta_t * term_t(x) over coded factors x; with the fit when it came from data (for intervals).
struct Surrogate {
  std::string response;
  std::vector<Factor> factors;
  Model model;
  Vector beta;
  std::shared_ptr<const FitResult> fit;  ///< null for coefficients read from a file

  /// The response at a coded point.
  double value(const Vector& coded) const;
  /// Index of a factor by name; throws core::InputError with a "did you mean".
  std::size_t factor_index(const std::string& name) const;
};

/// The surrogate of a fit.
Surrogate make_surrogate(const FitResult& fit, std::string response);

/// Schema of a surrogate file: [[factor]] tables (as factors_schema()) and a [surrogate] table with
/// `response`, `terms` (model terms as Model::parse writes them, "1" the intercept) and `coefficients`
/// in coded units.
io::Schema surrogate_schema();

/// Reads a surrogate file (e.g. the paper's Eq. 27). Throws core::InputError naming file, line and key.
Surrogate load_surrogate(const std::filesystem::path& file);
/// The surrogate of a case loaded with surrogate_schema(); `source` names it (the model's default source).
Surrogate surrogate_from_case(const io::Case& loaded, const std::string& source);

/// Parses "L=0.4,W=0.022" into a coded point over `factors`; unnamed factors are NaN. With `coded`,
/// the values are coded already. Throws core::InputError for unknown names or bad numbers.
Vector parse_point(const std::string& spec, const std::vector<Factor>& factors, bool coded);

}  // namespace bfsi::doe
