// An experimental design: its runs in coded and natural units, run and standard order, and what it aliases.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.hpp"
#include "doe/factor.hpp"
#include "io/files.hpp"

namespace bfsi::doe {

/// Replicates, centre points and randomisation, applied to any design after its base runs are built.
struct DesignOptions {
  int replicates = 1;      ///< copies of the base runs (std order continues across copies)
  int center_points = 0;   ///< runs at coded 0 for every factor, appended after the replicates
  bool randomize = false;  ///< shuffle the run order
  std::uint64_t seed = 1;  ///< seed of the shuffle (and of random designs)
};

/// What a 2^(k-p) fraction confounds.
struct FractionInfo {
  std::vector<std::string> generators;         ///< "D = ABC"
  std::vector<std::string> defining_relation;  ///< the words of I = ..., with signs ("ABCD", "-ABE")
  int resolution = 0;                          ///< shortest word length
  std::vector<std::string> aliases;            ///< alias chains of main effects and 2FIs, up to order 3
  std::vector<int> word_length_pattern;        ///< number of words of length 3, 4, ..., k
};

/// A design: one row per run, in run order.
struct Design {
  std::string type;  ///< "full_factorial", "taguchi_L8", "ccd_circumscribed", ...
  std::vector<Factor> factors;
  Matrix coded;                         ///< n_runs x n_factors, coded units
  Matrix natural;                       ///< n_runs x n_factors, natural units
  std::vector<int> std_order;           ///< 1-based standard order of each run
  std::vector<std::string> point_type;  ///< "factorial", "center", "axial", "edge", "array", "sample"
  std::vector<std::string> notes;       ///< lines printed above the table (array columns, alpha, ...)
  std::optional<FractionInfo> fraction;

  std::size_t n_runs() const { return static_cast<std::size_t>(coded.rows()); }
  std::size_t n_factors() const { return factors.size(); }

  /// Columns run, std_order, point_type, each factor in natural units, then each as NAME_coded.
  io::CsvTable to_table() const;
  /// The header notes, fraction information and the runs as a readable table.
  std::string to_text() const;
};

/// Builds a design from base runs given in standard order (coded units; natural values from the
/// factors' coding, or from `natural` when given) and applies replicates, centre points and the
/// random run order.
Design finish_design(std::string type, std::vector<Factor> factors, const Matrix& coded_base,
                     std::vector<std::string> point_type, const DesignOptions& options,
                     const Matrix* natural_base = nullptr);

/// The design as `bfsi doe design --json` writes it: type, n_runs, notes, factors (name, unit, low, high),
/// std_order, point_type, the coded and natural runs (arrays of rows) and the fraction (generators,
/// defining relation, resolution, aliases, word-length pattern; null for a full design).
nlohmann::json to_json(const Design& design);

/// A permutation of 0..n-1 from a seeded Mersenne twister (the same on every platform).
std::vector<std::size_t> seeded_permutation(std::size_t n, std::uint64_t seed);

}  // namespace bfsi::doe
