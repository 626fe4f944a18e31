// Variance-based global sensitivity: Saltelli's sampling scheme on scrambled Sobol' points, first-order, total
// and second-order Sobol' indices (Saltelli 2010, Jansen 1999) with bootstrap confidence intervals.
#include "doe/sobol_indices.hpp"

#include <boost/random/sobol.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>

#include "core/error.hpp"

namespace bfsi::doe {
namespace {

using Index = Eigen::Index;

Index ix(std::size_t i) {
  return static_cast<Index>(i);
}

// A random scramble of the 32 leading bits: masks[b] says which input bits feed output bit b (bit 31 = the
// most significant; lower-triangular: only bits at or above b, with b itself always), then a shift.
struct Scramble {
  std::uint32_t masks[32];
  std::uint32_t shift;
};

Scramble random_scramble(std::mt19937_64& engine) {
  Scramble s{};
  for (int b = 31; b >= 0; --b) {
    const std::uint32_t above = b == 31 ? 0u : ~((2u << b) - 1u);  // bits b+1..31
    s.masks[b] = (static_cast<std::uint32_t>(engine()) & above) | (1u << b);
  }
  s.shift = static_cast<std::uint32_t>(engine());
  return s;
}

std::uint32_t apply(const Scramble& s, std::uint32_t x) {
  std::uint32_t y = 0;
  for (int b = 0; b < 32; ++b) y |= static_cast<std::uint32_t>(std::popcount(x & s.masks[b]) & 1) << b;
  return y ^ s.shift;
}

std::vector<std::size_t> all_rows(std::size_t n) {
  std::vector<std::size_t> rows(n);
  for (std::size_t j = 0; j < n; ++j) rows[j] = j;
  return rows;
}

// Mean and variance (n - 1) of f(A) and f(B) over the resampled rows.
std::pair<double, double> mean_variance(const Vector& f_a, const Vector& f_b, const std::vector<std::size_t>& rows) {
  double sum = 0.0;
  for (std::size_t j : rows) sum += f_a(ix(j)) + f_b(ix(j));
  const double n = 2.0 * static_cast<double>(rows.size());
  const double mean = sum / n;
  double ss = 0.0;
  for (std::size_t j : rows) ss += std::pow(f_a(ix(j)) - mean, 2) + std::pow(f_b(ix(j)) - mean, 2);
  return {mean, ss / (n - 1.0)};
}

struct Point {
  double variance;
  std::vector<double> first, total, second;
};

}  // namespace

double empirical_quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

Matrix scrambled_sobol(std::size_t n, std::size_t dim, std::uint64_t seed) {
  if (dim == 0 || dim > 3000)
    throw core::InputError(fmt::format("a Sobol' sample needs 1..3000 dimensions, not {}", dim));
  boost::random::sobol engine(dim);
  std::mt19937_64 random(seed);
  std::vector<Scramble> scrambles;
  for (std::size_t d = 0; d < dim; ++d) scrambles.push_back(random_scramble(random));
  Matrix unit(ix(n), ix(dim));
  // Boost's generator starts at the second point of the sequence; the first is the origin. With it, the first
  // 2^m points form a (t, m, s)-net, which the scramble keeps.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < dim; ++d) {
      const auto leading = i == 0 ? 0u : static_cast<std::uint32_t>(engine() >> 32);
      unit(ix(i), ix(d)) = (static_cast<double>(apply(scrambles[d], leading)) + 0.5) * 0x1.0p-32;
    }
  }
  return unit;
}

std::string SaltelliLayout::block_name(std::size_t row) const {
  const std::size_t block = row / n_base;
  if (block == 0) return "A";
  if (block == 1) return "B";
  if (block < 2 + n_factors) return fmt::format("AB_{}", block - 1);
  return fmt::format("BA_{}", block - 1 - n_factors);
}

Matrix saltelli_sample(const SaltelliLayout& layout, std::uint64_t seed) {
  const std::size_t n = layout.n_base, k = layout.n_factors;
  if (n < 2 || k == 0) throw core::InputError("a Saltelli sample needs at least 2 base points and 1 factor");
  const Matrix ab = scrambled_sobol(n, 2 * k, seed);
  const Matrix a = ab.leftCols(ix(k)), b = ab.rightCols(ix(k));
  Matrix out(ix(layout.n_runs()), ix(k));
  out.middleRows(0, ix(n)) = a;
  out.middleRows(ix(n), ix(n)) = b;
  for (std::size_t i = 0; i < k; ++i) {
    Matrix block = a;
    block.col(ix(i)) = b.col(ix(i));
    out.middleRows(ix(layout.ab(i, 0)), ix(n)) = block;
    if (layout.second_order) {
      Matrix back = b;
      back.col(ix(i)) = a.col(ix(i));
      out.middleRows(ix(layout.ba(i, 0)), ix(n)) = back;
    }
  }
  return out;
}

std::optional<SaltelliLayout> detect_saltelli_layout(const Matrix& points, double tolerance) {
  const auto rows = static_cast<std::size_t>(points.rows()), k = static_cast<std::size_t>(points.cols());
  if (k == 0) return std::nullopt;
  for (bool second : {false, true}) {
    const std::size_t blocks = second ? 2 * k + 2 : k + 2;
    if (rows % blocks != 0 || rows / blocks < 2) continue;
    SaltelliLayout layout{rows / blocks, k, second};
    auto same = [&](std::size_t r, std::size_t s, std::size_t col) {
      return std::abs(points(ix(r), ix(col)) - points(ix(s), ix(col))) <=
             tolerance * (1.0 + std::abs(points(ix(s), ix(col))));
    };
    bool ok = true;
    for (std::size_t i = 0; i < k && ok; ++i) {
      for (std::size_t j = 0; j < layout.n_base && ok; ++j) {
        for (std::size_t c = 0; c < k && ok; ++c) {
          ok = same(layout.ab(i, j), c == i ? layout.b(j) : layout.a(j), c);
          if (second && ok) ok = same(layout.ba(i, j), c == i ? layout.a(j) : layout.b(j), c);
        }
      }
    }
    if (ok) return layout;
  }
  return std::nullopt;
}

double first_order_variance(const Vector& f_a, const Vector& f_b, const Vector& f_ab, double mean,
                            const std::vector<std::size_t>& rows) {
  double sum = 0.0;
  for (std::size_t j : rows) sum += (f_b(ix(j)) - mean) * (f_ab(ix(j)) - f_a(ix(j)));
  return sum / static_cast<double>(rows.size());
}

double total_variance(const Vector& f_a, const Vector& f_ab, const std::vector<std::size_t>& rows) {
  double sum = 0.0;
  for (std::size_t j : rows) sum += std::pow(f_a(ix(j)) - f_ab(ix(j)), 2);
  return sum / (2.0 * static_cast<double>(rows.size()));
}

double closed_pair_variance(double variance, const Vector& f_ba_i, const Vector& f_ab_j,
                            const std::vector<std::size_t>& rows) {
  double sum = 0.0;
  for (std::size_t j : rows) sum += std::pow(f_ba_i(ix(j)) - f_ab_j(ix(j)), 2);
  return variance - sum / (2.0 * static_cast<double>(rows.size()));
}

SobolIndices sobol_indices(const SaltelliLayout& layout, const Vector& y, std::vector<std::string> factors,
                           const SobolOptions& options) {
  const std::size_t k = layout.n_factors, n = layout.n_base;
  if (static_cast<std::size_t>(y.size()) != layout.n_runs())
    throw core::InputError(fmt::format("a Saltelli sample of N = {} over {} factors has {} runs, not {}", n, k,
                                       layout.n_runs(), y.size()));
  if (factors.size() != k) throw core::InputError("one name per factor of the Saltelli sample");
  // Keep the base points whose every run gave a finite response.
  std::vector<std::size_t> kept;
  const std::size_t blocks = layout.n_runs() / n;
  for (std::size_t j = 0; j < n; ++j) {
    bool finite = true;
    for (std::size_t b = 0; b < blocks; ++b) finite = finite && std::isfinite(y(ix(b * n + j)));
    if (finite) kept.push_back(j);
  }
  if (kept.size() < 2)
    throw core::InputError(
        fmt::format("only {} of {} base points of the Saltelli sample have every run", kept.size(), n));
  auto block = [&](std::size_t first_row) {
    Vector out(ix(kept.size()));
    for (std::size_t m = 0; m < kept.size(); ++m) out(ix(m)) = y(ix(first_row + kept[m]));
    return out;
  };
  const Vector f_a = block(0), f_b = block(n);
  std::vector<Vector> f_ab, f_ba;
  for (std::size_t i = 0; i < k; ++i) {
    f_ab.push_back(block(layout.ab(i, 0)));
    if (layout.second_order) f_ba.push_back(block(layout.ba(i, 0)));
  }

  auto estimate = [&](const std::vector<std::size_t>& rows) {
    Point p;
    const auto [f0, variance] = mean_variance(f_a, f_b, rows);
    p.variance = variance;
    for (std::size_t i = 0; i < k; ++i) {
      p.first.push_back(first_order_variance(f_a, f_b, f_ab[i], f0, rows) / p.variance);
      p.total.push_back(total_variance(f_a, f_ab[i], rows) / p.variance);
    }
    if (layout.second_order) {
      for (std::size_t i = 0; i < k; ++i) {
        for (std::size_t j = i + 1; j < k; ++j)
          p.second.push_back(closed_pair_variance(p.variance, f_ba[i], f_ab[j], rows) / p.variance - p.first[i] -
                             p.first[j]);
      }
    }
    return p;
  };

  const auto rows = all_rows(kept.size());
  const auto [mean, variance] = mean_variance(f_a, f_b, rows);
  if (!(variance > 0.0)) throw core::InputError("the response does not vary over the Saltelli sample: no indices");
  const Point point = estimate(rows);

  SobolIndices out;
  out.factors = std::move(factors);
  out.n_base = n;
  out.n_used = kept.size();
  out.n_runs = layout.n_runs();
  out.mean = mean;
  out.variance = variance;
  out.confidence = options.confidence;
  out.bootstrap = options.bootstrap;

  // Bootstrap: resample the base points with replacement, re-estimate, take the percentile interval.
  std::vector<Point> resamples;
  std::mt19937_64 engine(options.seed);
  for (std::size_t b = 0; b < options.bootstrap; ++b) {
    std::vector<std::size_t> drawn(kept.size());
    for (auto& d : drawn) d = static_cast<std::size_t>(engine() % kept.size());
    const Point p = estimate(drawn);
    if (std::isfinite(p.variance) && p.variance > 0) resamples.push_back(p);
  }
  const double tail = 0.5 * (1.0 - options.confidence);
  auto interval = [&](double value, auto pick) {
    Estimate e{value, value, value};
    if (resamples.size() < 2) return e;
    std::vector<double> values;
    for (const auto& r : resamples) values.push_back(pick(r));
    e.low = empirical_quantile(values, tail);
    e.high = empirical_quantile(values, 1.0 - tail);
    return e;
  };
  for (std::size_t i = 0; i < k; ++i) {
    out.first.push_back(interval(point.first[i], [i](const Point& r) { return r.first[i]; }));
    out.total.push_back(interval(point.total[i], [i](const Point& r) { return r.total[i]; }));
  }
  std::size_t m = 0;
  for (std::size_t i = 0; i < k && layout.second_order; ++i) {
    for (std::size_t j = i + 1; j < k; ++j, ++m)
      out.second.push_back({i, j, interval(point.second[m], [m](const Point& r) { return r.second[m]; })});
  }
  return out;
}

}  // namespace bfsi::doe
