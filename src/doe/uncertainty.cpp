// Uncertainty propagation: Monte Carlo and quasi-Monte Carlo samples of distributed factors, the response's mean,
// standard deviation, quantiles and empirical CDF, and the probability that a limit is exceeded.
#include "doe/uncertainty.hpp"

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {

Matrix unit_sample(std::size_t n, std::size_t k, SamplingMethod method, std::uint64_t seed) {
  if (n < 2 || n > 10'000'000 || k == 0)
    throw core::InputError(fmt::format("a sample needs 2..1e7 points and a factor, not {} points of {}", n, k));
  if (method == SamplingMethod::quasi_monte_carlo) return scrambled_sobol(n, k, seed);
  std::mt19937_64 engine(seed);
  Matrix unit(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  for (Eigen::Index i = 0; i < unit.rows(); ++i) {
    for (Eigen::Index j = 0; j < unit.cols(); ++j)
      unit(i, j) = (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1), the same everywhere
  }
  return unit;
}

Matrix to_natural(const Matrix& unit, const std::vector<Distribution>& distributions) {
  if (static_cast<std::size_t>(unit.cols()) != distributions.size())
    throw core::InputError("one distribution per factor of the sample");
  Matrix natural(unit.rows(), unit.cols());
  for (Eigen::Index j = 0; j < unit.cols(); ++j) {
    for (Eigen::Index i = 0; i < unit.rows(); ++i)
      natural(i, j) = distributions[static_cast<std::size_t>(j)].quantile(unit(i, j));
  }
  return natural;
}

std::string Limit::text() const {
  return fmt::format("{} {} {}", response, above ? ">" : "<", core::format_number(value));
}

Limit parse_limit(const std::string& spec) {
  const auto at = spec.find_first_of("<>");
  if (at == std::string::npos || at == 0)
    throw core::InputError(fmt::format("limit '{}': expected NAME>VALUE or NAME<VALUE", spec));
  Limit limit;
  limit.response = core::trim(spec.substr(0, at));
  limit.above = spec[at] == '>';
  const std::string text = core::trim(spec.substr(at + 1));
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), limit.value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(limit.value))
    throw core::InputError(fmt::format("limit '{}': '{}' is not a number", spec, text));
  return limit;
}

Exceedance exceedance(const std::vector<double>& y, const Limit& limit, double confidence) {
  Exceedance e;
  e.limit = limit;
  for (double v : y) {
    if (!std::isfinite(v)) continue;
    ++e.n;
    e.count += (limit.above ? v > limit.value : v < limit.value) ? 1 : 0;
  }
  if (e.n == 0) throw core::InputError(fmt::format("no finite values of {} for the limit", limit.response));
  const double x = static_cast<double>(e.count), n = static_cast<double>(e.n), alpha = 1.0 - confidence;
  e.probability.value = x / n;
  e.probability.low =
      e.count == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<>(x, n - x + 1.0), alpha / 2);
  e.probability.high =
      e.count == e.n ? 1.0 : boost::math::quantile(boost::math::beta_distribution<>(x + 1.0, n - x), 1.0 - alpha / 2);
  return e;
}

UncertaintySummary summarize(const std::string& response, const std::vector<double>& y,
                             const std::vector<Limit>& limits, double confidence) {
  UncertaintySummary s;
  s.response = response;
  s.confidence = confidence;
  std::vector<double> finite;
  for (double v : y) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  s.n = finite.size();
  s.n_failed = y.size() - finite.size();
  if (s.n < 2) throw core::InputError(fmt::format("{}: {} finite values, need at least 2", response, s.n));
  double sum = 0.0;
  for (double v : finite) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0.0;
  for (double v : finite) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  const double t =
      boost::math::quantile(boost::math::students_t(static_cast<double>(s.n - 1)), 0.5 * (1.0 + confidence));
  const double half = t * s.sd / std::sqrt(static_cast<double>(s.n));
  s.mean_interval = {s.mean, s.mean - half, s.mean + half};
  s.min = *std::min_element(finite.begin(), finite.end());
  s.max = *std::max_element(finite.begin(), finite.end());
  for (double p : {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99}) s.quantiles.emplace_back(p, empirical_quantile(finite, p));
  for (const auto& limit : limits) {
    if (limit.response == response) s.exceedances.push_back(exceedance(finite, limit, confidence));
  }
  return s;
}

std::pair<std::vector<double>, std::vector<double>> empirical_cdf(const std::vector<double>& y) {
  std::vector<double> x;
  for (double v : y) {
    if (std::isfinite(v)) x.push_back(v);
  }
  std::sort(x.begin(), x.end());
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = static_cast<double>(i + 1) / static_cast<double>(x.size());
  return {x, p};
}

const io::EnumRegistry<SamplingMethod>& sampling_methods() {
  static const io::EnumRegistry<SamplingMethod> registry(
      "sampling method",
      {{SamplingMethod::monte_carlo, "monte_carlo", "pseudo-random samples"},
       {SamplingMethod::quasi_monte_carlo, "quasi_monte_carlo", "scrambled Sobol' points"}},
      {{"mc", SamplingMethod::monte_carlo},
       {"qmc", SamplingMethod::quasi_monte_carlo},
       {"monte-carlo", SamplingMethod::monte_carlo},
       {"quasi-monte-carlo", SamplingMethod::quasi_monte_carlo}});
  return registry;
}

std::string to_string(SamplingMethod method) {
  return sampling_methods().name(method);
}

SamplingMethod parse_sampling_method(const std::string& text) {
  // mc and qmc are short forms, not old spellings: no warning.
  if (text == "mc") return SamplingMethod::monte_carlo;
  if (text == "qmc") return SamplingMethod::quasi_monte_carlo;
  return sampling_methods().parse(text);
}

}  // namespace bfsi::doe
