// Orthogonal arrays: Taguchi's L4 ... L32 with factor-to-column assignment and interaction columns, and
// Plackett-Burman.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/design.hpp"

namespace bfsi::doe {

/// An orthogonal array: levels 0 .. s-1 in each column, rows in the array's standard order.
struct OrthogonalArray {
  std::string name;                ///< "L8", "L16(4^5)", "PB12"
  Eigen::MatrixXi levels;          ///< n_runs x n_columns, 0-based levels
  std::vector<int> column_levels;  ///< number of levels of each column

  std::size_t n_runs() const { return static_cast<std::size_t>(levels.rows()); }
  std::size_t n_columns() const { return static_cast<std::size_t>(levels.cols()); }
  /// True for arrays whose every column has two levels (they have a triangular interaction table).
  bool two_level() const;
  /// The column (1-based) that holds the interaction of columns a and b (1-based) of a two-level
  /// Taguchi array: Taguchi's triangular table. Throws core::InputError for other arrays.
  int interaction_column(int a, int b) const;
};

/// Names of the Taguchi arrays: L4, L8, L9, L12, L16, L16(4^5), L18, L25, L27, L32.
std::vector<std::string> taguchi_array_names();

/// One Taguchi array by name ("L8", "l16b" and "L16(4^5)" both name the four-level L16).
OrthogonalArray taguchi_array(const std::string& name);

/// The Plackett-Burman array of N runs (N = 8, 12, 16, 20, 24): cyclic shifts of the generating row
/// of Plackett & Burman (1946), plus a row of low levels.
OrthogonalArray plackett_burman_array(std::size_t n_runs);

/// A Taguchi design: factor j on column `columns[j]` (1-based; default 1, 2, 3, ...). Each factor
/// needs as many levels as its column (Factor::levels, or low/high for two-level columns). For
/// two-level arrays the notes list the interaction column of every pair of assigned columns and warn
/// when a factor sits on the interaction column of two others.
Design taguchi(std::vector<Factor> factors, const std::string& array_name, std::vector<int> columns = {},
               const DesignOptions& options = {});

/// A Plackett-Burman screening design of `n_runs` runs (the smallest listed N > k when 0).
Design plackett_burman(std::vector<Factor> factors, std::size_t n_runs = 0, const DesignOptions& options = {});

}  // namespace bfsi::doe
