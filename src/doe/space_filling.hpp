// Space-filling designs for computer experiments: Latin hypercubes (random, maximin) and Sobol' and Halton points.
#pragma once

#include <cstdint>
#include <vector>

#include "doe/design.hpp"

namespace bfsi::doe {

/// A Latin hypercube of `n_runs` points over the coded box [-1, 1]^k: each factor's range cut into
/// n_runs equal strata, one point per stratum (at a random position in it). With `maximin`, the
/// best of many random hypercubes improved by pair swaps that raise the smallest distance between points.
Design latin_hypercube(std::vector<Factor> factors, std::size_t n_runs, bool maximin, std::uint64_t seed,
                       const DesignOptions& options = {});

/// The first `n_runs` points of the Sobol' sequence (Boost.Random, Joe-Kuo direction numbers) in [-1, 1]^k,
/// after skipping its first `skip` points.
Design sobol_points(std::vector<Factor> factors, std::size_t n_runs, std::size_t skip = 0,
                    const DesignOptions& options = {});

/// The Halton sequence (radical inverse in the first k primes), skipping the point at the origin.
Design halton_points(std::vector<Factor> factors, std::size_t n_runs, const DesignOptions& options = {});

/// The smallest Euclidean distance between two rows of `points`.
double min_distance(const Matrix& points);

}  // namespace bfsi::doe
