// Response-surface designs: central composite (circumscribed, inscribed, face-centred) and Box-Behnken.
#include "doe/response_surface_design.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "doe/factorial.hpp"

namespace bfsi::doe {

std::string to_string(CcdVariant variant) {
  switch (variant) {
    case CcdVariant::circumscribed:
      return "circumscribed";
    case CcdVariant::inscribed:
      return "inscribed";
    case CcdVariant::face_centred:
      return "face";
  }
  return "circumscribed";
}

CcdVariant parse_ccd_variant(const std::string& text) {
  if (text == "circumscribed" || text == "ccc") return CcdVariant::circumscribed;
  if (text == "inscribed" || text == "cci") return CcdVariant::inscribed;
  if (text == "face" || text == "face-centred" || text == "face-centered" || text == "ccf")
    return CcdVariant::face_centred;
  throw core::InputError(
      fmt::format("central composite variant '{}': expected circumscribed, inscribed or face", text));
}

Design central_composite(std::vector<Factor> factors, const CcdOptions& ccd, const DesignOptions& options) {
  const std::size_t k = factors.size();
  if (k < 2 || k > 10)
    throw core::InputError(fmt::format("a central composite design takes 2 to 10 factors, not {}", k));
  if (ccd.alpha < 0 || !(ccd.alpha <= 100.0)) {
    throw core::InputError(fmt::format("central composite: alpha = {} must be in (0, 100] (0: rotatable)", ccd.alpha));
  }
  if (ccd.center_points < 0) throw core::InputError("central composite: center points must be 0 or more");
  // The factorial part, coded +-1, from the factorial generators (no options: replicated as a whole).
  std::vector<Factor> unit;
  for (std::size_t j = 0; j < k; ++j) unit.push_back(coded_factor(factors[j].name));
  const Design cube =
      ccd.fraction == 0 ? full_factorial(unit) : fractional_factorial(unit, default_generators(k, ccd.fraction));
  const auto n_factorial = static_cast<Eigen::Index>(cube.n_runs());
  double alpha = ccd.alpha > 0 ? ccd.alpha : std::pow(static_cast<double>(n_factorial), 0.25);
  if (ccd.variant == CcdVariant::face_centred) alpha = 1.0;
  const double cube_scale = ccd.variant == CcdVariant::inscribed ? 1.0 / alpha : 1.0;
  const double axial = ccd.variant == CcdVariant::inscribed ? 1.0 : alpha;
  const auto kk = static_cast<Eigen::Index>(k);
  const Eigen::Index n = n_factorial + 2 * kk + ccd.center_points;
  Matrix coded = Matrix::Zero(n, kk);
  std::vector<std::string> types;
  coded.topRows(n_factorial) = cube.coded * cube_scale;
  types.assign(static_cast<std::size_t>(n_factorial), "factorial");
  for (Eigen::Index j = 0; j < kk; ++j) {
    coded(n_factorial + 2 * j, j) = -axial;
    coded(n_factorial + 2 * j + 1, j) = axial;
    types.push_back("axial");
    types.push_back("axial");
  }
  for (int c = 0; c < ccd.center_points; ++c) types.push_back("center");
  Design design =
      finish_design(fmt::format("ccd_{}", to_string(ccd.variant)), std::move(factors), coded, types, options);
  design.notes.push_back(fmt::format("alpha = {:.6g} ({}); factorial part {}", alpha,
                                     ccd.alpha > 0 || ccd.variant == CcdVariant::face_centred ? "given" : "rotatable",
                                     cube.type));
  if (cube.fraction) design.fraction = cube.fraction;
  return design;
}

Design box_behnken(std::vector<Factor> factors, int center_points, const DesignOptions& options) {
  const std::size_t k = factors.size();
  std::vector<std::vector<int>> blocks;  // factors (0-based) varied together at +-1
  if (k >= 3 && k <= 5) {
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = a + 1; b < k; ++b) blocks.push_back({static_cast<int>(a), static_cast<int>(b)});
    }
  } else if (k == 6) {
    blocks = {{0, 1, 3}, {1, 2, 4}, {2, 3, 5}, {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
  } else if (k == 7) {
    blocks = {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3}, {2, 3, 6}, {1, 2, 5}, {0, 2, 4}};
  } else {
    throw core::InputError(fmt::format("a Box-Behnken design takes 3 to 7 factors, not {}", k));
  }
  if (center_points < 0) throw core::InputError("Box-Behnken: center points must be 0 or more");
  std::vector<std::vector<double>> rows;
  for (const auto& block : blocks) {
    const std::size_t m = block.size();
    for (std::size_t s = 0; s < (std::size_t{1} << m); ++s) {
      std::vector<double> row(k, 0.0);
      for (std::size_t i = 0; i < m; ++i) row[static_cast<std::size_t>(block[i])] = (s >> i) & 1 ? 1.0 : -1.0;
      rows.push_back(row);
    }
  }
  const auto n_edges = rows.size();
  for (int c = 0; c < center_points; ++c) rows.emplace_back(k, 0.0);
  Matrix coded(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < k; ++j) coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  }
  std::vector<std::string> types(n_edges, "edge");
  types.resize(rows.size(), "center");
  return finish_design("box_behnken", std::move(factors), coded, types, options);
}

}  // namespace bfsi::doe
