// Low-Mach (all-speed) treatment on the NACA 0012 from M 0.5 down to 0.001 (low_mach_case.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "low_mach_case.hpp"

using namespace bfsi;
using bfsi::fvtest::LowMachResult;
using bfsi::fvtest::solve_low_mach;

namespace {

void print(const char* label, const LowMachResult& r1, const LowMachResult& r2, const LowMachResult& r3) {
  std::printf("%s: C_L %.5f %.5f %.5f, dp/(rho u^2) %.4f %.4f %.4f, iterations %d %d %d\n", label, r1.lift, r2.lift,
              r3.lift, r1.pressure_range, r2.pressure_range, r3.pressure_range, r1.iterations, r2.iterations,
              r3.iterations);
}

void expect_independent_of_mach(const LowMachResult& m1, const LowMachResult& m2, const LowMachResult& m3) {
  EXPECT_TRUE(m1.converged);
  EXPECT_TRUE(m2.converged);
  EXPECT_TRUE(m3.converged);
  // C_L within 1 % and the scaled pressure range within 2 % from M 0.1 down to 0.001 (compressibility
  // alone moves C_L by 0.5 % between M 0.1 and 0: the Prandtl-Glauert factor 1 / sqrt(1 - M^2)).
  EXPECT_NEAR(m2.lift / m1.lift, 1.0, 0.01);
  EXPECT_NEAR(m3.lift / m1.lift, 1.0, 0.01);
  EXPECT_NEAR(m3.lift / m2.lift, 1.0, 0.001);
  EXPECT_NEAR(m2.pressure_range / m1.pressure_range, 1.0, 0.02);
  EXPECT_NEAR(m3.pressure_range / m1.pressure_range, 1.0, 0.02);
  // The range is O(1) in units of rho u^2, i.e. the fluctuations scale with M^2.
  EXPECT_LT(m3.pressure_range, 2.0);
}

}  // namespace

TEST(FvLowMach, PreconditionedSolutionIsIndependentOfMachFirstOrder) {
  const LowMachResult m1 = solve_low_mach(0.1, true, 1), m2 = solve_low_mach(0.01, true, 1),
                      m3 = solve_low_mach(0.001, true, 1);
  print("preconditioned, first order", m1, m2, m3);
  expect_independent_of_mach(m1, m2, m3);
}

TEST(FvLowMach, PreconditionedSolutionIsIndependentOfMachSecondOrder) {
  const LowMachResult m1 = solve_low_mach(0.1, true), m2 = solve_low_mach(0.01, true), m3 = solve_low_mach(0.001, true);
  print("preconditioned, second order", m1, m2, m3);
  expect_independent_of_mach(m1, m2, m3);
}

// The pseudo-time iterations to a 1e-8 residual drop are nearly independent of M from 0.5 down to 0.001:
// the most at most 25 % above the fewest, at first and at second order.
TEST(FvLowMach, IterationsAreIndependentOfMach) {
  for (int order : {1, 2}) {
    int fewest = 1 << 30, most = 0;
    for (double mach : {0.5, 0.1, 0.01, 0.001}) {
      const LowMachResult r = solve_low_mach(mach, true, order);
      std::printf("order %d, M %g: %d iterations, converged %d\n", order, mach, r.iterations, r.converged ? 1 : 0);
      EXPECT_TRUE(r.converged) << "M " << mach << ", order " << order;
      fewest = std::min(fewest, r.iterations);
      most = std::max(most, r.iterations);
    }
    EXPECT_LE(most, 1.25 * fewest) << "order " << order;
  }
}

TEST(FvLowMach, PlainRoeLosesTheLowMachSolution) {
  // Without preconditioning the Roe dissipation scales with c, not |u|: the fluctuations scale with M
  // and the lift at M 0.001 is far from the one at M 0.1.
  const LowMachResult m1 = solve_low_mach(0.1, false, 1), m3 = solve_low_mach(0.001, false, 1);
  const LowMachResult reference = solve_low_mach(0.1, true, 1);
  std::printf("plain Roe, first order: C_L %.5f %.5f (preconditioned %.5f), dp/(rho u^2) %.4f %.4f\n", m1.lift, m3.lift,
              reference.lift, m1.pressure_range, m3.pressure_range);
  EXPECT_GT(std::abs(m3.lift / reference.lift - 1.0), 0.1);
  EXPECT_GT(m3.pressure_range, 2.0 * reference.pressure_range);
}
