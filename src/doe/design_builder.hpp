// One entry point that builds any design from a type name and options (the CLI's and a campaign's way in).
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"
#include "doe/distribution.hpp"

namespace bfsi::doe {

/// Everything that selects and shapes a design.
struct DesignSpec {
  std::string type;  ///< one of design_types()
  std::vector<Factor> factors;
  DesignOptions options;                ///< replicates, centre points, randomisation, seed
  std::vector<std::string> generators;  ///< fractional: "D=ABC", ... (empty: default for `fraction`)
  std::size_t fraction = 0;             ///< fractional: p of 2^(k-p); ccd: p of the factorial part
  std::string array;                    ///< taguchi: "L8", ...
  std::vector<int> columns;             ///< taguchi: column of each factor (1-based)
  std::size_t runs = 0;                 ///< plackett-burman (0: smallest), lhs, sobol, halton
  std::string ccd_variant = "circumscribed";
  double alpha = 0.0;                       ///< ccd axial distance (0: rotatable)
  std::vector<Distribution> distributions;  ///< sensitivity, monte-carlo: one per factor (empty: uniform)
  bool second_order = false;                ///< sensitivity: also the BA_i blocks (S_ij)
  int levels = 4;                           ///< morris: levels p of the trajectory grid
};

/// full-factorial, general-factorial, fractional-factorial, plackett-burman, taguchi, ccd,
/// box-behnken, lhs, lhs-maximin, sobol, halton, and sensitivity_design_types() (sensitivity: `runs` is
/// the base sample N; morris, morris-radial: `runs` is the number of trajectories or blocks).
std::vector<std::string> design_types();

/// Builds the design a spec names; throws core::InputError for a bad spec (with a "did you mean").
Design build_design(const DesignSpec& spec);

}  // namespace bfsi::doe
