// Uncertainty propagation: Monte Carlo and quasi-Monte Carlo samples of distributed factors, the response's mean,
// standard deviation, quantiles and empirical CDF, and the probability that a limit is exceeded.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "doe/distribution.hpp"
#include "doe/sobol_indices.hpp"

namespace bfsi::doe {

/// Plain Monte Carlo (seeded Mersenne twister) or quasi-Monte Carlo (scrambled Sobol').
enum class SamplingMethod { monte_carlo, quasi_monte_carlo };

/// `n` points in (0, 1)^k.
Matrix unit_sample(std::size_t n, std::size_t k, SamplingMethod method, std::uint64_t seed);

/// The natural values of unit points: column j through the quantile function of distributions[j].
Matrix to_natural(const Matrix& unit, const std::vector<Distribution>& distributions);

/// A limit on a response: "max_angular_acceleration_rad_s2>60" (exceeded when above) or "NAME<VALUE".
struct Limit {
  std::string response;
  bool above = true;
  double value = 0.0;
  std::string text() const;  ///< "NAME > VALUE"
};

/// Parses "NAME>VALUE" or "NAME<VALUE"; throws core::InputError.
Limit parse_limit(const std::string& spec);

/// P(exceed) = x / n with its Clopper-Pearson interval (Clopper & Pearson 1934):
///   low = B^-1(alpha/2; x, n - x + 1), high = B^-1(1 - alpha/2; x + 1, n - x), alpha = 1 - confidence,
/// B^-1 the Beta quantile (Boost.Math). Exact for independent (Monte Carlo) samples; conservative for
/// scrambled Sobol' samples, whose error is smaller.
struct Exceedance {
  Limit limit;
  std::size_t count = 0;  ///< samples beyond the limit
  std::size_t n = 0;
  Estimate probability;
};

/// The exceedance of `limit` by the finite values of `y`.
Exceedance exceedance(const std::vector<double>& y, const Limit& limit, double confidence = 0.95);

/// The statistics of one response over the sample.
struct UncertaintySummary {
  std::string response;
  std::size_t n = 0;         ///< finite values used
  std::size_t n_failed = 0;  ///< non-finite values left out
  double mean = 0.0;
  Estimate mean_interval;  ///< mean +- t_{(1+c)/2, n-1} sd / sqrt(n)
  double sd = 0.0;         ///< (n - 1)
  double min = 0.0, max = 0.0;
  std::vector<std::pair<double, double>> quantiles;  ///< (p, y_p) at 0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99
  std::vector<Exceedance> exceedances;
  double confidence = 0.95;
};

/// Mean, sd, quantiles and the exceedance of each limit on this response (others are ignored).
UncertaintySummary summarize(const std::string& response, const std::vector<double>& y,
                             const std::vector<Limit>& limits, double confidence = 0.95);

/// The sorted finite values and their plotting positions i / n: the empirical CDF.
std::pair<std::vector<double>, std::vector<double>> empirical_cdf(const std::vector<double>& y);

/// The spellings of the sampling methods: monte_carlo, quasi_monte_carlo.
const io::EnumRegistry<SamplingMethod>& sampling_methods();
std::string to_string(SamplingMethod method);
/// Parses "mc", "monte_carlo", "qmc", "quasi_monte_carlo"; throws core::InputError.
SamplingMethod parse_sampling_method(const std::string& text);

}  // namespace bfsi::doe
