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
}

}  // namespace
}  // namespace bfsi::sim
