// Low-Mach (all-speed) treatment on the NACA 0012 at M 0.1, 0.01 and 0.001 (low_mach_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "low_mach_case.hpp"

using namespace bfsi;
using bfsi::fvtest::LowMachResult;
using bfsi::fvtest::solve_low_mach;

TEST(FvLowMach, PreconditionedSolutionIsIndependentOfMach) {
  const LowMachResult m1 = solve_low_mach(0.1, true), m2 = solve_low_mach(0.01, true), m3 = solve_low_mach(0.001, true);
  std::printf("preconditioned: C_L %.5f %.5f %.5f, dp/(rho u^2) %.4f %.4f %.4f, iterations %d %d %d\n", m1.lift,
              m2.lift, m3.lift, m1.pressure_range, m2.pressure_range, m3.pressure_range, m1.iterations, m2.iterations,
              m3.iterations);
  EXPECT_TRUE(m1.converged);
  EXPECT_TRUE(m2.converged);
  // C_L within 1 % and the scaled pressure range within 2 % from M 0.1 down to 0.001.
  EXPECT_NEAR(m2.lift / m1.lift, 1.0, 0.01);
  EXPECT_NEAR(m3.lift / m1.lift, 1.0, 0.01);
  EXPECT_NEAR(m2.pressure_range / m1.pressure_range, 1.0, 0.02);
  EXPECT_NEAR(m3.pressure_range / m1.pressure_range, 1.0, 0.02);
  // The range is O(1) in units of rho u^2, i.e. the fluctuations scale with M^2.
  EXPECT_LT(m3.pressure_range, 2.0);
}

TEST(FvLowMach, PlainRoeLosesTheLowMachSolution) {
  // Without preconditioning the Roe dissipation scales with c, not |u|: the fluctuations scale with M
  // and the lift at M 0.001 is far from the one at M 0.1.
  const LowMachResult m1 = solve_low_mach(0.1, false), m3 = solve_low_mach(0.001, false);
  const LowMachResult reference = solve_low_mach(0.1, true);
  std::printf("plain Roe: C_L %.5f %.5f (preconditioned %.5f), dp/(rho u^2) %.4f %.4f\n", m1.lift, m3.lift,
              reference.lift, m1.pressure_range, m3.pressure_range);
  EXPECT_GT(std::abs(m3.lift / reference.lift - 1.0), 0.1);
  EXPECT_GT(m3.pressure_range, 2.0 * reference.pressure_range);
}
