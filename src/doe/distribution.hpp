// Probability distributions of uncertain factors (uniform, normal, truncated normal, lognormal) over Boost.Math.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "doe/factor.hpp"
#include "io/schema.hpp"

namespace bfsi::doe {

/// The kinds of distribution a factor can have.
enum class DistributionKind { uniform, normal, truncated_normal, lognormal };

/// The spellings of the distributions ("truncated-normal" is read as truncated_normal, with a warning).
const io::EnumRegistry<DistributionKind>& distribution_kinds();
std::string to_string(DistributionKind kind);
/// Parses a name of to_string(); throws core::InputError with a "did you mean".
DistributionKind parse_distribution_kind(std::string_view text);

/// A factor's distribution in natural units. `mean` and `sd` are the mean and standard deviation of
/// the variable itself for normal and lognormal; for the truncated normal they are those of the parent
/// normal, cut to [low, high]; the uniform spans [low, high].
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double mean = 0.0;
  double sd = 1.0;
  double low = 0.0;
  double high = 1.0;

  /// The value with probability p below it, p in (0, 1) (Boost.Math quantile).
  double quantile(double p) const;
  /// P(X <= x).
  double cdf(double x) const;
  /// The mean of the distribution (of the truncated one for truncated_normal).
  double expected() const;
  /// The standard deviation of the distribution.
  double standard_deviation() const;
  /// "normal(0.45, 0.005)", for reports.
  std::string describe() const;
};

/// The uniform distribution over a factor's range [low, high] (the default of every factor).
Distribution uniform_over(const Factor& factor);

/// Checks the parameters (sd > 0, low < high, mean > 0 for lognormal); throws core::InputError naming `what`.
void check_distribution(const Distribution& distribution, const std::string& what);

/// Adds `distribution`, `mean` and `sd` to the schema of one [[factor]] table.
void add_distribution_keys(io::Schema& factor_table);

/// The distribution of a factor table that has the keys of add_distribution_keys(); uniform over
/// [low, high] when `distribution` is not set. Throws core::InputError naming the file, line and key.
Distribution distribution_from_table(const io::Case& table, const Factor& factor);

/// Parses "L=normal:0.45:0.005", "M=uniform:0.3:0.5", "W=truncated_normal:0.02:0.001:0.018:0.022",
/// "CG=lognormal:0.1:0.002" (mean, sd[, low, high]); returns the factor name and its distribution.
std::pair<std::string, Distribution> parse_distribution(const std::string& spec);

}  // namespace bfsi::doe
