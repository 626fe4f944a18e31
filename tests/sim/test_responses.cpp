// Unit tests of the response analysis of a pitch history against signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/responses.hpp"

namespace bfsi::sim {
namespace {

TEST(Responses, SineHasItsAmplitudeFrequencyAndMean) {
  std::vector<double> t, y;
  for (int i = 0; i <= 20000; ++i) {
    t.push_back(i * 1e-4);
    y.push_back(1.5 + 3.0 * std::sin(2 * std::numbers::pi * 1.7 * t.back()));
  }
  const Oscillation o = analyse_oscillation(t, y, 0.3);
  EXPECT_NEAR(o.amplitude, 3.0, 1e-6);
  EXPECT_NEAR(o.frequency, 1.7, 1e-6);
  EXPECT_NEAR(o.max_abs, 4.5, 1e-6);
  EXPECT_NEAR(o.mean, 1.5, 0.05);  // window of a non-integer number of periods
  EXPECT_GE(o.n_peaks, 2);
}

TEST(Responses, CoarseSamplingIsRefinedByTheParabola) {
  std::vector<double> t, y;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 0.01);
    y.push_back(std::cos(2 * std::numbers::pi * 0.9 * t.back() + 0.3));
  }
  const Oscillation o = analyse_oscillation(t, y);
  EXPECT_NEAR(o.amplitude, 1.0, 2e-3);
  EXPECT_NEAR(o.frequency, 0.9, 2e-3);
}

TEST(Responses, MonotoneSignalHasNoOscillation) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, y = {0, 1, 4, 9, 16};
  const Oscillation o = analyse_oscillation(t, y);
  EXPECT_EQ(o.n_peaks, 0);
  EXPECT_EQ(o.frequency, 0.0);
  EXPECT_EQ(o.amplitude, 0.0);
  EXPECT_EQ(o.max_abs, 16.0);
  EXPECT_EQ(o.peak_abs, 16.0);  // no extremum: the largest value of the window
}

TEST(Responses, PeakAfterReleaseIgnoresTheInitialAngle) {
  // A release from 10 deg into a decaying oscillation about 0: its first swing reaches 8 deg. The
  // whole-history maximum is the initial angle; the peak of the free oscillation is not.
  std::vector<double> t, y;
  for (int i = 0; i <= 4000; ++i) {
    t.push_back(i * 1e-3);
    const double decay = std::exp(-std::log(10.0 / 8.0) * 2.0 * t.back());  // x0.8 per half period (0.5 s)
    y.push_back(10.0 * decay * std::cos(2 * std::numbers::pi * t.back()));
  }
  const Oscillation all = analyse_oscillation(t, y);
  EXPECT_NEAR(all.max_abs, 10.0, 1e-12);
  EXPECT_NEAR(all.peak_abs, 8.0, 0.05);  // the first minimum, at t ~ 0.5 s
  const Oscillation late = analyse_oscillation(t, y, 1.2);
  EXPECT_NEAR(late.peak_abs, 10.0 * 0.8 * 0.8 * 0.8, 0.05);  // the maximum at t ~ 1.5 s
  EXPECT_NEAR(late.max_abs, 10.0, 1e-12);
}

}  // namespace
}  // namespace bfsi::sim
