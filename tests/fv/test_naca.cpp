// Validation: inviscid NACA 0012 at M 0.5, alpha 1.25 deg against the grid-converged C_L of
// Vassberg and Jameson (benchmarks.md 5.1), on three meshes of one family (every size halves per
// level), far field 100 c with the point-vortex correction; C_D must tend to zero.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "naca_case.hpp"

using namespace bfsi;
using bfsi::fvtest::kNacaReferenceLift;

TEST(FvNaca, ThreeMeshes) {
  fvtest::NacaOptions options;
  options.vortex_correction = true;
  options.coefficient_tolerance = 2e-6;  // C_L and C_D steady to 2e-6 over 20 iterations
  options.newton_krylov = true;          // the defect correction needs over 300 iterations on the finest mesh
  std::vector<fvtest::NacaResult> results;
  for (int level : {1, 2, 3}) {
    results.push_back(fvtest::run_naca(fvtest::naca_study_mesh_spec(level), 150, options));
    const auto& r = results.back();
    std::cout << fmt::format(
        "NACA 0012 level {}: {:6d} cells, {:3d} iterations (drop {:.1e}{}), {:.1f} s: "
        "CL {:.6f} (error {:+.3f} %), CD {:.6f}, CM {:.6f}\n",
        level, r.cells, r.iterations, r.residual_drop, r.converged ? ", converged" : "", r.seconds, r.lift,
        100.0 * (r.lift / kNacaReferenceLift - 1.0), r.drag, r.moment);
  }
  std::vector<double> error;
  for (const auto& r : results) error.push_back(std::abs(r.lift - kNacaReferenceLift));
  // h halves per level.
  std::cout << fmt::format("observed order of the C_L error: {:.2f}, {:.2f}\n", std::log2(error[0] / error[1]),
                           std::log2(error[1] / error[2]));
  for (const auto& r : results) EXPECT_TRUE(r.converged);
  EXPECT_LT(error[2] / kNacaReferenceLift, 0.01);  // the target: within 1 % on the finest mesh
  EXPECT_LT(error[2], error[0]);
  EXPECT_LT(std::abs(results[2].drag), 1e-4);  // C_D tends to zero (no shock, no viscosity)
}
