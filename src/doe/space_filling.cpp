// Space-filling designs for computer experiments: Latin hypercubes (random, maximin) and Sobol' and Halton points.
#include "doe/space_filling.hpp"

#include <boost/random/sobol.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"

namespace bfsi::doe {
namespace {

void check(const std::vector<Factor>& factors, std::size_t n_runs, const char* what) {
  if (factors.empty()) throw core::InputError(fmt::format("{} needs at least one factor", what));
  if (n_runs < 2 || n_runs > 1'000'000)
    throw core::InputError(fmt::format("{}: runs must be in 2..1000000, not {}", what, n_runs));
  if (factors.size() > 1000 || static_cast<double>(n_runs) * static_cast<double>(factors.size()) > 5e7) {
    throw core::InputError(fmt::format("{}: {} runs x {} factors is too large (at most 1000 factors and 5e7 values)",
                                       what, n_runs, factors.size()));
  }
}

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;  // 53 random bits, the same everywhere
}

Matrix random_hypercube(std::size_t n, std::size_t k, std::mt19937_64& engine) {
  Matrix unit(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < k; ++j) {
    const auto order = seeded_permutation(n, engine());
    for (std::size_t i = 0; i < n; ++i) {
      unit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          (static_cast<double>(order[i]) + uniform01(engine)) / static_cast<double>(n);
    }
  }
  return unit;
}

std::vector<std::string> sample_types(std::size_t n) {
  return std::vector<std::string>(n, "sample");
}

}  // namespace

double min_distance(const Matrix& points) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < points.rows(); ++a) {
    for (Eigen::Index b = a + 1; b < points.rows(); ++b)
      best = std::min(best, (points.row(a) - points.row(b)).squaredNorm());
  }
  return std::sqrt(best);
}

Design latin_hypercube(std::vector<Factor> factors, std::size_t n_runs, bool maximin, std::uint64_t seed,
                       const DesignOptions& options) {
  check(factors, n_runs, "a Latin hypercube");
  const std::size_t k = factors.size();
  std::mt19937_64 engine(seed);
  Matrix unit = random_hypercube(n_runs, k, engine);
  if (maximin) {
    if (n_runs > 1000) throw core::InputError("a maximin Latin hypercube is built for up to 1000 runs");
    double best = min_distance(unit);
    for (int trial = 0; trial < 20; ++trial) {
      Matrix candidate = random_hypercube(n_runs, k, engine);
      const double d = min_distance(candidate);
      if (d > best) {
        best = d;
        unit = candidate;
      }
    }
    // Swap the strata of two points in one column; keep the swap when the smallest distance grows.
    // A budget of about 2e8 distance terms keeps the search under a second.
    const double work = static_cast<double>(n_runs) * static_cast<double>(n_runs) * static_cast<double>(k);
    const auto swaps = static_cast<std::size_t>(std::clamp(2e8 / work, 50.0, 20000.0));
    for (std::size_t s = 0; s < swaps; ++s) {
      const auto a = static_cast<Eigen::Index>(engine() % n_runs), b = static_cast<Eigen::Index>(engine() % n_runs);
      const auto j = static_cast<Eigen::Index>(engine() % k);
      if (a == b) continue;
      std::swap(unit(a, j), unit(b, j));
      const double d = min_distance(unit);
      if (d > best) {
        best = d;
      } else {
        std::swap(unit(a, j), unit(b, j));
      }
    }
  }
  const Matrix coded = (2.0 * unit).array() - 1.0;
  Design design =
      finish_design(maximin ? "lhs_maximin" : "lhs", std::move(factors), coded, sample_types(n_runs), options);
  design.notes.push_back(
      fmt::format("seed {}; smallest distance between points {:.4g} (coded units)", seed, min_distance(coded)));
  return design;
}

Design sobol_points(std::vector<Factor> factors, std::size_t n_runs, std::size_t skip, const DesignOptions& options) {
  check(factors, n_runs, "a Sobol' design");
  const std::size_t k = factors.size();
  boost::random::sobol engine(k);
  engine.discard(skip);
  Matrix coded(static_cast<Eigen::Index>(n_runs), static_cast<Eigen::Index>(k));
  const double scale = 1.0 / (static_cast<double>(boost::random::sobol::max()) + 1.0);
  for (std::size_t i = 0; i < n_runs; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          2.0 * static_cast<double>(engine()) * scale - 1.0;
    }
  }
  return finish_design("sobol", std::move(factors), coded, sample_types(n_runs), options);
}

Design halton_points(std::vector<Factor> factors, std::size_t n_runs, const DesignOptions& options) {
  check(factors, n_runs, "a Halton design");
  const std::size_t k = factors.size();
  std::vector<unsigned> primes;
  for (unsigned candidate = 2; primes.size() < k; ++candidate) {
    bool prime = true;
    for (unsigned p : primes) prime = prime && candidate % p != 0;
    if (prime) primes.push_back(candidate);
  }
  Matrix coded(static_cast<Eigen::Index>(n_runs), static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < n_runs; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      // Radical inverse of i + 1 in base p: the digits of i + 1 mirrored about the radix point.
      double value = 0.0, weight = 1.0 / primes[j];
      for (std::size_t rest = i + 1; rest > 0; rest /= primes[j]) {
        value += static_cast<double>(rest % primes[j]) * weight;
        weight /= primes[j];
      }
      coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = 2.0 * value - 1.0;
    }
  }
  return finish_design("halton", std::move(factors), coded, sample_types(n_runs), options);
}

}  // namespace bfsi::doe
