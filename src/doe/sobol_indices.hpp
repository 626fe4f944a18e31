// Variance-based global sensitivity: Saltelli's sampling scheme on scrambled Sobol' points, first-order, total
// and second-order Sobol' indices (Saltelli 2010, Jansen 1999) with bootstrap confidence intervals.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace bfsi::doe {

/// The p-quantile of `values` by linear interpolation between order statistics (Hyndman & Fan type 7).
double empirical_quantile(std::vector<double> values, double p);

/// `n` points of the Sobol' sequence in [0, 1)^dim (Boost.Random, Joe-Kuo directions) scrambled by
/// Matousek's random linear matrix scramble plus a random digital shift (seeded): each coordinate's
/// 32 leading bits y = L x XOR e with L random lower-triangular with a unit diagonal. The scramble
/// keeps the (t, m, s)-net property and makes the points an unbiased randomised QMC sample; each
/// value sits at the centre of its 2^-32 cell, never at 0 or 1.
Matrix scrambled_sobol(std::size_t n, std::size_t dim, std::uint64_t seed);

/// The blocks of a Saltelli sample of `n_base` base points over `n_factors` factors, in row order:
/// A, B, AB_1 .. AB_k (A with column i from B) and, with second order, BA_1 .. BA_k (B with column i
/// from A); each block has n_base rows. Runs: N (k + 2), or N (2k + 2) with second order.
struct SaltelliLayout {
  std::size_t n_base = 0;
  std::size_t n_factors = 0;
  bool second_order = false;

  std::size_t n_runs() const { return n_base * (second_order ? 2 * n_factors + 2 : n_factors + 2); }
  std::size_t a(std::size_t j) const { return j; }
  std::size_t b(std::size_t j) const { return n_base + j; }
  std::size_t ab(std::size_t i, std::size_t j) const { return (2 + i) * n_base + j; }
  std::size_t ba(std::size_t i, std::size_t j) const { return (2 + n_factors + i) * n_base + j; }
  /// "A", "B", "AB_i", "BA_i" (1-based i) of a row.
  std::string block_name(std::size_t row) const;
};

/// The Saltelli sample in [0, 1)^k: A and B are the two halves of one 2k-dimensional scrambled Sobol'
/// sequence (Saltelli 2010, Sec. 3). Rows as SaltelliLayout.
Matrix saltelli_sample(const SaltelliLayout& layout, std::uint64_t seed);

/// Recognises a Saltelli sample from its points (any units): the row count is N (k + 2) or N (2k + 2)
/// and every AB_i (BA_i) row equals its A (B) row in every column but i, where it equals B (A).
/// Returns nothing if the points are not one.
std::optional<SaltelliLayout> detect_saltelli_layout(const Matrix& points, double tolerance = 1e-9);

/// An estimate with its bootstrap percentile interval.
struct Estimate {
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
};

/// A second-order index S_ij (i < j).
struct PairIndex {
  std::size_t i = 0, j = 0;
  Estimate index;
};

/// Sobol' indices of one response.
struct SobolIndices {
  std::vector<std::string> factors;
  std::size_t n_base = 0;         ///< N of the sample
  std::size_t n_used = 0;         ///< base points whose runs all succeeded
  std::size_t n_runs = 0;         ///< model evaluations
  double mean = 0.0;              ///< of f(A) and f(B)
  double variance = 0.0;          ///< V(Y) of f(A) and f(B)
  std::vector<Estimate> first;    ///< S_i
  std::vector<Estimate> total;    ///< S_Ti
  std::vector<PairIndex> second;  ///< S_ij, with second order
  double confidence = 0.95;
  std::size_t bootstrap = 0;
};

/// Bootstrap and interval options of the estimators.
struct SobolOptions {
  std::size_t bootstrap = 1000;  ///< resamples of the base points (0: no intervals)
  double confidence = 0.95;
  std::uint64_t seed = 1;
};

/// S_i = (1/N) sum_j (f(B)_j - f0) (f(AB_i)_j - f(A)_j) / V (Saltelli et al. 2010, Table 2, Eq. b, with the
/// response centred on its mean f0 as Sobol' 2001 advises: the same expectation, a smaller variance when
/// |f0| is large against the spread): the first-order partial variance V_i from one resample `rows`.
double first_order_variance(const Vector& f_a, const Vector& f_b, const Vector& f_ab, double mean,
                            const std::vector<std::size_t>& rows);
/// V_Ti = (1/2N) sum_j (f(A)_j - f(AB_i)_j)^2 (Jansen 1999; Saltelli et al. 2010, Table 2, Eq. f).
double total_variance(const Vector& f_a, const Vector& f_ab, const std::vector<std::size_t>& rows);
/// Closed second-order variance V^c_ij = V_i + V_j + V_ij = V - (1/2N) sum_j (f(BA_i)_j - f(AB_j)_j)^2: BA_i and
/// AB_j share x_i (from A) and x_j (from B) and differ in every other factor (Saltelli 2002, Jansen's form).
double closed_pair_variance(double variance, const Vector& f_ba_i, const Vector& f_ab_j,
                            const std::vector<std::size_t>& rows);

/// The indices of the responses `y` of a Saltelli sample (row order of `layout`). Base points with a
/// non-finite value in any of their runs (failed runs) are left out. Throws core::InputError if fewer
/// than 2 base points remain or the response does not vary.
SobolIndices sobol_indices(const SaltelliLayout& layout, const Vector& y, std::vector<std::string> factors,
                           const SobolOptions& options = {});

}  // namespace bfsi::doe
