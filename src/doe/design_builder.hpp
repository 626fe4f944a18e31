// One entry point that builds any design from a type name and options (the CLI's and a campaign's way in).
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"
#include "doe/distribution.hpp"

namespace bfsi::doe {

/// The design types a campaign (campaign.design) or `bfsi doe design --type` names.
enum class DesignType {
  full_factorial,
  general_factorial,
  fractional_factorial,
  plackett_burman,
  taguchi,
  ccd,
  box_behnken,
  lhs,
  lhs_maximin,
  sobol,
  halton,
  sensitivity,
  morris,
  morris_radial,
  monte_carlo,
  quasi_monte_carlo,
};
/// Their spellings and docs (the old kebab-case spellings, "full-factorial", are read with a warning).
const io::EnumRegistry<DesignType>& design_types();
/// The designs that keep their own run order and feed the sensitivity and uncertainty analyses:
/// sensitivity, morris, morris_radial, monte_carlo, quasi_monte_carlo.
bool is_sensitivity_design(DesignType type);

/// Everything that selects and shapes a design.
struct DesignSpec {
  std::string type;  ///< a spelling of design_types() (or taguchi_L8: taguchi with its array)
  std::vector<Factor> factors;
  DesignOptions options;                ///< replicates, centre points, randomisation, seed
  std::vector<std::string> generators;  ///< fractional: "D=ABC", ... (empty: default for `fraction`)
  std::size_t fraction = 0;             ///< fractional: p of 2^(k-p); ccd: p of the factorial part
  std::string array;                    ///< taguchi: "L8", ...
  std::vector<int> columns;             ///< taguchi: column of each factor (1-based)
  std::size_t runs = 0;                 ///< plackett-burman (0: smallest), lhs, sobol, halton
  std::string ccd_variant = "circumscribed";
  double alpha = 0.0;                       ///< ccd axial distance (0: rotatable)
  std::vector<Distribution> distributions;  ///< sensitivity, monte_carlo: one per factor (empty: uniform)
  bool second_order = false;                ///< sensitivity: also the BA_i blocks (S_ij)
  int levels = 4;                           ///< morris: levels p of the trajectory grid
};

/// Builds the design a spec names; throws core::InputError for a bad spec (with a "did you mean").
Design build_design(const DesignSpec& spec);

}  // namespace bfsi::doe
