// Designs of sensitivity and uncertainty studies: Saltelli samples, Morris trajectories or radial blocks, and
// Monte Carlo or quasi-Monte Carlo samples of distributed factors, as ordinary designs a campaign can run.
#include "doe/sensitivity_design.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "doe/sobol_indices.hpp"

namespace bfsi::doe {
namespace {

void check_factors(const std::vector<Factor>& factors, const char* what) {
  if (factors.empty()) throw core::InputError(fmt::format("a {} design needs at least one factor", what));
  for (const auto& f : factors) {
    if (!f.has_range()) throw core::InputError(fmt::format("{} design: factor '{}' needs low and high", what, f.name));
  }
}

Design from_unit(std::string type, std::vector<Factor> factors, const Matrix& unit,
                 const std::vector<Distribution>& distributions, std::vector<std::string> point_type) {
  const Matrix natural = to_natural(unit, distributions);
  Matrix coded(natural.rows(), natural.cols());
  for (Eigen::Index j = 0; j < natural.cols(); ++j) {
    for (Eigen::Index i = 0; i < natural.rows(); ++i)
      coded(i, j) = factors[static_cast<std::size_t>(j)].to_coded(natural(i, j));
  }
  return finish_design(std::move(type), std::move(factors), coded, std::move(point_type), DesignOptions{}, &natural);
}

void note_distributions(Design& design, const std::vector<Distribution>& distributions) {
  for (std::size_t j = 0; j < design.factors.size(); ++j)
    design.notes.push_back(fmt::format("{}: {}", design.factors[j].name, distributions[j].describe()));
}

}  // namespace

std::vector<Distribution> distributions_or_uniform(const std::vector<Factor>& factors,
                                                   const std::vector<Distribution>& given) {
  if (!given.empty()) {
    if (given.size() != factors.size()) throw core::InputError("one distribution per factor");
    return given;
  }
  std::vector<Distribution> out;
  for (const auto& f : factors) out.push_back(uniform_over(f));
  return out;
}

Design saltelli_design(std::vector<Factor> factors, const std::vector<Distribution>& distributions, std::size_t n_base,
                       bool second_order, std::uint64_t seed) {
  check_factors(factors, "sensitivity");
  if (n_base < 2 || n_base > 1'000'000)
    throw core::InputError(fmt::format("a sensitivity design needs 2..1000000 base points (runs), not {}", n_base));
  const auto dists = distributions_or_uniform(factors, distributions);
  const SaltelliLayout layout{n_base, factors.size(), second_order};
  std::vector<std::string> types;
  for (std::size_t r = 0; r < layout.n_runs(); ++r) types.push_back(layout.block_name(r));
  Design design = from_unit("sensitivity", std::move(factors), saltelli_sample(layout, seed), dists, std::move(types));
  design.notes.push_back(
      fmt::format("Saltelli sample: N = {} base points, {} runs (A, B, AB_i{}), scrambled Sobol' seed {}", n_base,
                  layout.n_runs(), second_order ? ", BA_i" : "", seed));
  if ((n_base & (n_base - 1)) != 0) design.notes.push_back("N is not a power of 2: the Sobol' points are not balanced");
  note_distributions(design, dists);
  return design;
}

Design morris_design(std::vector<Factor> factors, const MorrisOptions& options) {
  check_factors(factors, "morris");
  const auto dists = distributions_or_uniform(factors, {});
  Matrix unit = morris_design(factors.size(), options);
  // The trajectory grid includes 0 and 1; the quantile of a uniform is exact there.
  const std::string kind = to_string(options.scheme);
  Design design = from_unit(options.scheme == MorrisScheme::trajectory ? "morris" : "morris_radial", std::move(factors),
                            unit, dists, std::vector<std::string>(static_cast<std::size_t>(unit.rows()), kind));
  design.notes.push_back(options.scheme == MorrisScheme::trajectory
                             ? fmt::format("Morris: {} trajectories of k + 1 runs, {} levels, seed {}",
                                           options.repetitions, options.levels, options.seed)
                             : fmt::format("Morris radial: {} blocks of k + 1 runs, scrambled Sobol' seed {}",
                                           options.repetitions, options.seed));
  return design;
}

Design monte_carlo_design(std::vector<Factor> factors, const std::vector<Distribution>& distributions, std::size_t n,
                          SamplingMethod method, std::uint64_t seed) {
  check_factors(factors, to_string(method).c_str());
  const auto dists = distributions_or_uniform(factors, distributions);
  Design design = from_unit(to_string(method), std::move(factors), unit_sample(n, dists.size(), method, seed), dists,
                            std::vector<std::string>(n, "sample"));
  design.notes.push_back(fmt::format("{} samples, seed {}", n, seed));
  note_distributions(design, dists);
  return design;
}

}  // namespace bfsi::doe
