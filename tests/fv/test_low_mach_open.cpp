// Low-Mach (all-speed) treatment on the NACA 0012 at M 0.1, 0.01 and 0.001 (low_mach_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "low_mach_case.hpp"

using namespace bfsi;
using bfsi::fvtest::LowMachResult;
using bfsi::fvtest::solve_low_mach;

// Open target of the issue (label open, not run by CI): the pseudo-time iterations to a 1e-8 drop are
// nearly independent of M. Measured: 20 at M 0.1, 77 at M 0.01, not converged in 250-400 (drop 2e-6 after 400) at M
// 0.001.
TEST(FvLowMachOpen, IterationsIndependentOfMach) {
  const LowMachResult m1 = solve_low_mach(0.1, true), m3 = solve_low_mach(0.001, true);
  EXPECT_TRUE(m3.converged);
  EXPECT_LE(m3.iterations, 2 * m1.iterations + 10);
}
