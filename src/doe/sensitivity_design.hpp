// Designs of sensitivity and uncertainty studies: Saltelli samples, Morris trajectories or radial blocks, and
// Monte Carlo or quasi-Monte Carlo samples of distributed factors, as ordinary designs a campaign can run.
#pragma once

#include <vector>

#include "doe/design.hpp"
#include "doe/distribution.hpp"
#include "doe/morris.hpp"
#include "doe/uncertainty.hpp"

namespace bfsi::doe {

/// A Saltelli sample of `n_base` base points (N (k + 2) runs, N (2k + 2) with second order): unit points
/// through each factor's distribution (uniform over its range when `distributions` is empty). Point types
/// "A", "B", "AB_i", "BA_i". The run order is the layout's and must stay so.
Design saltelli_design(std::vector<Factor> factors, const std::vector<Distribution>& distributions, std::size_t n_base,
                       bool second_order, std::uint64_t seed);

/// A Morris design over the factors' ranges (point types "trajectory" or "radial").
Design morris_design(std::vector<Factor> factors, const MorrisOptions& options);

/// `n` samples of the factors' distributions (point type "sample").
Design monte_carlo_design(std::vector<Factor> factors, const std::vector<Distribution>& distributions, std::size_t n,
                          SamplingMethod method, std::uint64_t seed);

/// The distributions of the factors: `given` (one per factor) or uniform over each range when empty.
std::vector<Distribution> distributions_or_uniform(const std::vector<Factor>& factors,
                                                   const std::vector<Distribution>& given);

}  // namespace bfsi::doe
