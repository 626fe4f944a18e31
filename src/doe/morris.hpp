// Morris elementary-effects screening: trajectory (Morris 1991) and radial (Campolongo et al. 2011) designs, and
// mu, mu* (Campolongo et al. 2007) and sigma of the elementary effects.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "doe/sobol_indices.hpp"

namespace bfsi::doe {

/// How the points of a Morris design are laid out.
enum class MorrisScheme { trajectory, radial };

/// A Morris design: `repetitions` blocks of k + 1 points.
struct MorrisOptions {
  MorrisScheme scheme = MorrisScheme::trajectory;
  std::size_t repetitions = 10;  ///< r: trajectories or radial blocks
  int levels = 4;                ///< p of the trajectory grid (even)
  std::uint64_t seed = 1;
};

/// The design in [0, 1]^k, r (k + 1) rows. Trajectory (Morris 1991, Eq. 3.3 of Saltelli et al. 2008):
///   B* = (J x* + (Delta/2) [(2B - J) D* + J]) P*,  Delta = p / (2 (p - 1)),
/// B the (k+1) x k strictly lower-triangular matrix of ones, x* a random point of the grid
/// {0, 1/(p-1), ..., 1 - Delta}^k, D* a random diagonal of +-1, P* a random permutation: each row moves
/// one factor by +-Delta. Radial (Campolongo et al. 2011): a base point a and an auxiliary point b from
/// one 2k-dimensional scrambled Sobol' sequence; row 0 is a, row i is a with x_i = b_i.
Matrix morris_design(std::size_t n_factors, const MorrisOptions& options);

/// mu, mu* and sigma of one factor's elementary effects EE_i = (f(x + e_i d) - f(x)) / d, d in units of
/// the factor's range (so effects of all factors compare in units of the response).
struct MorrisEffect {
  double mu = 0.0;     ///< mean of EE (Morris 1991)
  Estimate mu_star;    ///< mean of |EE| (Campolongo et al. 2007), bootstrap interval over the blocks
  double sigma = 0.0;  ///< standard deviation of EE (n - 1)
  std::size_t n = 0;   ///< effects used
};

/// The screening of one response.
struct MorrisResult {
  std::vector<std::string> factors;
  MorrisScheme scheme = MorrisScheme::trajectory;
  std::size_t repetitions = 0;  ///< blocks in the design
  std::size_t n_runs = 0;
  std::vector<MorrisEffect> effects;
  double confidence = 0.95;
};

/// Recognises the scheme of the blocks of k + 1 rows of `unit` (any units): trajectory when each row
/// differs from the one before it in exactly one factor, radial when it differs from the block's first row
/// in exactly factor i (row i); throws core::InputError if the rows are neither.
MorrisScheme detect_morris_scheme(const Matrix& points, double tolerance = 1e-9);

/// The elementary effects of the responses `y` at the rows of `unit` (the points in [0, 1]^k). Steps
/// with a non-finite response on either end are left out.
MorrisResult morris_effects(const Matrix& unit, const Vector& y, std::vector<std::string> factors,
                            const SobolOptions& options = {});

/// "trajectory" or "radial".
std::string to_string(MorrisScheme scheme);

}  // namespace bfsi::doe
