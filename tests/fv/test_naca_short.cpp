// Short CI variant of the NACA 0012 validation: the coarsest mesh of the family converges and its
// C_L is within 3 % of the grid-converged value, C_D small.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "naca_case.hpp"

using namespace bfsi;

TEST(FvNacaShort, CoarseMeshConverges) {
  const auto r = fvtest::run_naca(0, 150);
  std::cout << fmt::format("NACA 0012 coarse: {} cells, {} iterations, drop {:.1e}, CL {:.6f} ({:+.2f} %), CD {:.6f}\n",
                           r.cells, r.iterations, r.residual_drop, r.lift,
                           100.0 * (r.lift / fvtest::kNacaReferenceLift - 1.0), r.drag);
  EXPECT_LT(r.residual_drop, 1e-6);
  EXPECT_NEAR(r.lift, fvtest::kNacaReferenceLift, 0.03 * fvtest::kNacaReferenceLift);
  EXPECT_LT(std::abs(r.drag), 0.005);
}
