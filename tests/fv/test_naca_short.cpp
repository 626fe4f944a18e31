// Short CI variant of the NACA 0012 validation: the coarsest mesh of the family converges and its
// C_L is within 3 % of the grid-converged value, C_D small.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "naca_case.hpp"

using namespace bfsi;

TEST(FvNacaShort, CoarseMeshConverges) {
  const auto r = fvtest::run_naca(fvtest::naca_mesh_spec(0), 150);
  std::cout << fmt::format("NACA 0012 coarse: {} cells, {} iterations, drop {:.1e}, CL {:.6f} ({:+.2f} %), CD {:.6f}\n",
                           r.cells, r.iterations, r.residual_drop, r.lift,
                           100.0 * (r.lift / fvtest::kNacaReferenceLift - 1.0), r.drag);
  EXPECT_LT(r.residual_drop, 1e-6);
  EXPECT_NEAR(r.lift, fvtest::kNacaReferenceLift, 0.03 * fvtest::kNacaReferenceLift);
  EXPECT_LT(std::abs(r.drag), 0.005);
}

TEST(FvNacaShort, NewtonKrylovConvergesInFewerIterations) {
  // The Jacobian-free Newton-Krylov step differentiates the second-order residual itself, so at
  // large CFL numbers it converges faster per iteration than the defect correction with the
  // first-order Jacobian, to the same solution.
  const auto defect = fvtest::run_naca(fvtest::naca_mesh_spec(0), 150);
  fvtest::NacaOptions options;
  options.newton_krylov = true;
  const auto newton = fvtest::run_naca(fvtest::naca_mesh_spec(0), 150, options);
  std::cout << fmt::format(
      "NACA 0012 coarse: defect correction {} iterations ({:.2f} s), Newton-Krylov {} iterations "
      "({:.2f} s); CL {:.8f} / {:.8f}\n",
      defect.iterations, defect.seconds, newton.iterations, newton.seconds, defect.lift, newton.lift);
  EXPECT_TRUE(newton.converged);
  EXPECT_LT(newton.iterations, defect.iterations);
  EXPECT_NEAR(newton.lift, defect.lift, 1e-6);
  EXPECT_NEAR(newton.drag, defect.drag, 1e-6);
}
