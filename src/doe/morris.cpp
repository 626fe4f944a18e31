// Morris elementary-effects screening: trajectory (Morris 1991) and radial (Campolongo et al. 2011) designs, and
// mu, mu* (Campolongo et al. 2007) and sigma of the elementary effects.
#include "doe/morris.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "doe/design.hpp"

namespace bfsi::doe {
namespace {

using Index = Eigen::Index;
Index ix(std::size_t i) {
  return static_cast<Index>(i);
}

// The single column in which rows r and s differ, or -1 (none or several).
int changed_column(const Matrix& points, Index r, Index s, double tolerance) {
  int column = -1;
  for (Index c = 0; c < points.cols(); ++c) {
    if (std::abs(points(r, c) - points(s, c)) > tolerance * (1.0 + std::abs(points(s, c)))) {
      if (column >= 0) return -1;
      column = static_cast<int>(c);
    }
  }
  return column;
}

bool is_scheme(const Matrix& points, MorrisScheme scheme, double tolerance) {
  const auto k = static_cast<std::size_t>(points.cols());
  const std::size_t blocks = static_cast<std::size_t>(points.rows()) / (k + 1);
  for (std::size_t b = 0; b < blocks; ++b) {
    std::vector<bool> seen(k, false);
    const std::size_t first = b * (k + 1);
    for (std::size_t r = 1; r <= k; ++r) {
      const Index from = scheme == MorrisScheme::trajectory ? ix(first + r - 1) : ix(first);
      const int c = changed_column(points, ix(first + r), from, tolerance);
      if (c < 0 || seen[static_cast<std::size_t>(c)]) return false;
      if (scheme == MorrisScheme::radial && static_cast<std::size_t>(c) != r - 1) return false;
      seen[static_cast<std::size_t>(c)] = true;
    }
  }
  return true;
}

}  // namespace

std::string to_string(MorrisScheme scheme) {
  return scheme == MorrisScheme::trajectory ? "trajectory" : "radial";
}

Matrix morris_design(std::size_t k, const MorrisOptions& options) {
  if (k == 0) throw core::InputError("a Morris design needs at least one factor");
  if (options.repetitions < 2 || options.repetitions > 100000)
    throw core::InputError(fmt::format("a Morris design needs 2..100000 repetitions, not {}", options.repetitions));
  const std::size_t r = options.repetitions;
  Matrix out(ix(r * (k + 1)), ix(k));
  if (options.scheme == MorrisScheme::radial) {
    // Shift b by 4 points of the sequence from a, as Campolongo et al. (2011) advise, so a_i != b_i.
    const Matrix ab = scrambled_sobol(r + 4, 2 * k, options.seed);
    for (std::size_t t = 0; t < r; ++t) {
      for (std::size_t row = 0; row <= k; ++row) {
        for (std::size_t c = 0; c < k; ++c)
          out(ix(t * (k + 1) + row), ix(c)) = (row == c + 1) ? ab(ix(t + 4), ix(k + c)) : ab(ix(t), ix(c));
      }
    }
    return out;
  }
  const int p = options.levels;
  if (p < 2 || p % 2 != 0 || p > 100)
    throw core::InputError(fmt::format("Morris levels must be even, 2..100, not {}", p));
  const double delta = p / (2.0 * (p - 1));
  std::mt19937_64 engine(options.seed);
  for (std::size_t t = 0; t < r; ++t) {
    const auto perm = seeded_permutation(k, engine());
    std::vector<double> x_star(k), d(k);
    for (std::size_t c = 0; c < k; ++c) {
      x_star[c] = static_cast<double>(engine() % static_cast<std::uint64_t>(p / 2)) / (p - 1);
      d[c] = (engine() & 1u) ? 1.0 : -1.0;
    }
    for (std::size_t row = 0; row <= k; ++row) {
      for (std::size_t c = 0; c < k; ++c) {
        const double b = row > c ? 1.0 : 0.0;  // B: strictly lower-triangular ones
        const double value = x_star[c] + 0.5 * delta * ((2.0 * b - 1.0) * d[c] + 1.0);
        out(ix(t * (k + 1) + row), ix(perm[c])) = value;  // P*: column c goes to column perm[c]
      }
    }
  }
  return out;
}

MorrisScheme detect_morris_scheme(const Matrix& points, double tolerance) {
  const auto k = static_cast<std::size_t>(points.cols());
  if (k == 0 || points.rows() == 0 || static_cast<std::size_t>(points.rows()) % (k + 1) != 0) {
    throw core::InputError(fmt::format("{} runs over {} factors are not blocks of k + 1 = {} runs of a Morris design",
                                       points.rows(), k, k + 1));
  }
  if (is_scheme(points, MorrisScheme::trajectory, tolerance)) return MorrisScheme::trajectory;
  if (is_scheme(points, MorrisScheme::radial, tolerance)) return MorrisScheme::radial;
  throw core::InputError(
      "the runs are not a Morris design: in each block of k + 1 runs every run must change one "
      "factor (from the run before it, or from the block's first run)");
}

MorrisResult morris_effects(const Matrix& unit, const Vector& y, std::vector<std::string> factors,
                            const SobolOptions& options) {
  const auto k = static_cast<std::size_t>(unit.cols());
  if (static_cast<std::size_t>(y.size()) != static_cast<std::size_t>(unit.rows()))
    throw core::InputError("one response per run of the Morris design");
  if (factors.size() != k) throw core::InputError("one name per factor of the Morris design");
  const MorrisScheme scheme = detect_morris_scheme(unit);
  const std::size_t blocks = static_cast<std::size_t>(unit.rows()) / (k + 1);
  // ee[b][i]: the effect of factor i in block b (NaN if a run failed).
  std::vector<std::vector<double>> ee(blocks, std::vector<double>(k, std::nan("")));
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = b * (k + 1);
    for (std::size_t r = 1; r <= k; ++r) {
      const Index to = ix(first + r), from = scheme == MorrisScheme::trajectory ? ix(first + r - 1) : ix(first);
      const auto c = static_cast<std::size_t>(changed_column(unit, to, from, 1e-9));
      const double step = unit(to, ix(c)) - unit(from, ix(c));
      ee[b][c] = (y(to) - y(from)) / step;  // EE_i = [f(x + Delta e_i) - f(x)] / Delta (Morris 1991, Eq. 1)
    }
  }
  auto mu_star = [&](const std::vector<std::size_t>& rows, std::size_t i) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t b : rows) {
      if (std::isfinite(ee[b][i])) {
        sum += std::abs(ee[b][i]);
        ++n;
      }
    }
    return n ? sum / static_cast<double>(n) : std::nan("");
  };
  std::vector<std::size_t> all(blocks);
  for (std::size_t b = 0; b < blocks; ++b) all[b] = b;
  std::mt19937_64 engine(options.seed);
  std::vector<std::vector<double>> boot(k);
  for (std::size_t s = 0; s < options.bootstrap; ++s) {
    std::vector<std::size_t> drawn(blocks);
    for (auto& d : drawn) d = static_cast<std::size_t>(engine() % blocks);
    for (std::size_t i = 0; i < k; ++i) {
      const double m = mu_star(drawn, i);
      if (std::isfinite(m)) boot[i].push_back(m);
    }
  }
  MorrisResult out;
  out.factors = std::move(factors);
  out.scheme = scheme;
  out.repetitions = blocks;
  out.n_runs = static_cast<std::size_t>(unit.rows());
  out.confidence = options.confidence;
  const double tail = 0.5 * (1.0 - options.confidence);
  for (std::size_t i = 0; i < k; ++i) {
    MorrisEffect e;
    double sum = 0.0;
    for (std::size_t b = 0; b < blocks; ++b) {
      if (std::isfinite(ee[b][i])) {
        sum += ee[b][i];
        ++e.n;
      }
    }
    e.mu = e.n ? sum / static_cast<double>(e.n) : std::nan("");
    double ss = 0.0;
    for (std::size_t b = 0; b < blocks; ++b) {
      if (std::isfinite(ee[b][i])) ss += std::pow(ee[b][i] - e.mu, 2);
    }
    e.sigma = e.n > 1 ? std::sqrt(ss / static_cast<double>(e.n - 1)) : std::nan("");
    const double value = mu_star(all, i);
    e.mu_star = {value, value, value};
    if (boot[i].size() >= 2) {
      e.mu_star.low = empirical_quantile(boot[i], tail);
      e.mu_star.high = empirical_quantile(boot[i], 1.0 - tail);
    }
    out.effects.push_back(e);
  }
  return out;
}

}  // namespace bfsi::doe
