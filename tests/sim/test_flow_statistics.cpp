// Unit tests of the periodic figures of an unsteady flow run (sim/flow_statistics.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/flow_statistics.hpp"

using namespace bfsi::sim;

TEST(FlowStatistics, FiguresOfASheddingLikeSignal) {
  // c_L = sin(2 pi f t), c_D = 3 + 0.2 sin(4 pi f t), f = 7 Hz; two probes with p0 - p1 = 2 + cos(2 pi f t);
  // a transient before t = 1 s that the window must skip.
  const double f = 7.0, dt = 1.0 / (f * 80.0);
  std::vector<double> t, cl, cd, p0, p1;
  for (int i = 0; i * dt <= 3.0; ++i) {
    const double ti = i * dt, w = 2.0 * std::numbers::pi * f * ti;
    const double transient = ti < 1.0 ? 5.0 : 0.0;
    t.push_back(ti);
    cl.push_back(std::sin(w) + transient);
    cd.push_back(3.0 + 0.2 * std::sin(2.0 * w) + transient);
    p0.push_back(10.0 + std::cos(w));
    p1.push_back(8.0);
  }
  const PeriodicFlowFigures r = analyse_periodic_flow(t, cl, cd, t, {p0, p1}, 1.2, 0.1, 2.0);
  EXPECT_NEAR(r.cl_max, 1.0, 1e-3);
  EXPECT_NEAR(r.cl_min, -1.0, 1e-3);
  EXPECT_NEAR(r.cl_mean, 0.0, 1e-3);
  EXPECT_NEAR(r.cl_amplitude, 1.0, 1e-3);
  EXPECT_NEAR(r.cd_max, 3.2, 1e-3);
  EXPECT_NEAR(r.cd_mean, 3.0, 1e-3);
  EXPECT_NEAR(r.frequency, f, 1e-3 * f);
  EXPECT_NEAR(r.strouhal, f * 0.1 / 2.0, 1e-3);
  EXPECT_GE(r.periods, 12);
  // Half a period after a maximum of sin the cosine is 0: dp = 2.
  ASSERT_EQ(r.half_period_pressures.size(), 2U);
  EXPECT_NEAR(r.half_period_pressures[0] - r.half_period_pressures[1], 2.0, 1e-2);
  EXPECT_LE(r.half_period_time, 3.0);
}

TEST(FlowStatistics, AWindowWithoutStepsIsEmpty) {
  const std::vector<double> t{0.0, 0.1, 0.2}, y{0.0, 1.0, 0.0};
  const PeriodicFlowFigures r = analyse_periodic_flow(t, y, y, {}, {}, 0.5, 1.0, 1.0);
  EXPECT_EQ(r.window_end, 0.0);
  EXPECT_EQ(r.frequency, 0.0);
  EXPECT_TRUE(r.half_period_pressures.empty());
}
