// Response-surface designs: central composite (circumscribed, inscribed, face-centred) and Box-Behnken.
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"

namespace bfsi::doe {

/// Where the axial points of a central composite design sit.
enum class CcdVariant { circumscribed, inscribed, face_centred };

/// "circumscribed", "inscribed" or "face".
std::string to_string(CcdVariant variant);
CcdVariant parse_ccd_variant(const std::string& text);

struct CcdOptions {
  CcdVariant variant = CcdVariant::circumscribed;
  double alpha = 0.0;        ///< axial distance in coded units; 0: rotatable, (n_factorial)^(1/4)
  int center_points = 0;     ///< centre runs (DesignOptions::center_points adds more)
  std::size_t fraction = 0;  ///< p of a 2^(k-p) factorial part with default generators (0: full)
};

/// Central composite design: a 2^k (or 2^(k-p)) factorial, 2k axial points at +-alpha and centre
/// points. Circumscribed: the factorial at +-1 and the axial at +-alpha; inscribed: the axial at
/// +-1 and the factorial at +-1/alpha; face-centred: alpha = 1. 2 <= k <= 10.
Design central_composite(std::vector<Factor> factors, const CcdOptions& ccd = {}, const DesignOptions& options = {});

/// Box-Behnken design for 3 to 7 factors (Box & Behnken, 1960): +-1 on pairs of factors (k = 3, 4, 5)
/// or on the blocks of a balanced incomplete block design (k = 6, 7), the others at 0, plus centre points.
Design box_behnken(std::vector<Factor> factors, int center_points = 3, const DesignOptions& options = {});

}  // namespace bfsi::doe
