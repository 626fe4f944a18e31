// Unit tests of the single-mode integrators: exactness for linear loads and generalized-alpha order.
#include <gtest/gtest.h>

#include <cmath>

#include "structure/modal_step.hpp"

namespace bfsi::structure {
namespace {

// Exact solution of x'' + c x' + k x = q0 + r t from (x0, v0), under-damped, by its closed form
// written independently: x = x_p + e^{-c t/2} (A cos wd t + B sin wd t).
ModalValue reference(double k, double c, double x0, double v0, double q0, double r, double t) {
  const double b = r / k, a = (q0 - c * b) / k;
  const double wd = std::sqrt(k - 0.25 * c * c);
  const double A = x0 - a, B = (v0 - b + 0.5 * c * A) / wd;
  const double e = std::exp(-0.5 * c * t);
  ModalValue out;
  out.x = a + b * t + e * (A * std::cos(wd * t) + B * std::sin(wd * t));
  out.v = b + e * (-0.5 * c * (A * std::cos(wd * t) + B * std::sin(wd * t)) +
                   wd * (-A * std::sin(wd * t) + B * std::cos(wd * t)));
  return out;
}

TEST(ModalStep, ExactForLinearLoads) {
  for (double c : {0.0, 0.3, 4.0}) {
    const double k = 40.0, h = 0.07;
    const double q0 = 2.0, q1 = -1.5;
    const ModalValue start{0.1, -0.4, 0.0};
    const ModalValue end = exact_step(exact_step_coefficients(k, c, h), start, q0, q1, k, c);
    const ModalValue ref = reference(k, c, start.x, start.v, q0, (q1 - q0) / h, h);
    EXPECT_NEAR(end.x, ref.x, 1e-14) << "c = " << c;
    EXPECT_NEAR(end.v, ref.v, 1e-13) << "c = " << c;
  }
}

TEST(ModalStep, ManyStepsStayExact) {
  // 1000 steps of a load linear over the whole time: the end state is exact to round-off.
  const double k = 1000.0, c = 0.5, h = 0.01;
  const auto coefficients = exact_step_coefficients(k, c, h);
  ModalValue state{0.0, 0.0, 0.0};
  for (int n = 0; n < 1000; ++n)
    state = exact_step(coefficients, state, 3.0 + 0.5 * n * h, 3.0 + 0.5 * (n + 1) * h, k, c);
  const ModalValue ref = reference(k, c, 0.0, 0.0, 3.0, 0.5, 10.0);
  EXPECT_NEAR(state.x, ref.x, 1e-12);
  EXPECT_NEAR(state.v, ref.v, 1e-10);
}

TEST(ModalStep, SeriesAndClosedFormAgree) {
  for (double k : {-30.0, 0.5, 50.0, 5000.0}) {
    for (double c : {0.0, 0.2, 25.0}) {
      const double h = 0.05;
      const auto closed = exact_step_coefficients(k, c, h);
      const auto series = exact_step_coefficients_series(k, c, h);
      const double scale = std::abs(closed.xq0) + std::abs(closed.xq1) + 1e-300;
      EXPECT_NEAR(closed.xx, series.xx, 1e-12) << k << " " << c;
      EXPECT_NEAR(closed.xv, series.xv, 1e-13) << k << " " << c;
      EXPECT_NEAR(closed.vv, series.vv, 1e-11) << k << " " << c;
      EXPECT_NEAR(closed.xq0 / scale, series.xq0 / scale, 1e-10) << k << " " << c;
      EXPECT_NEAR(closed.xq1 / scale, series.xq1 / scale, 1e-10) << k << " " << c;
      EXPECT_NEAR(closed.vq1, series.vq1, 1e-10 * (1 + std::abs(closed.vq1))) << k << " " << c;
    }
  }
  // k = 0 (a mode exactly at the root rate): a free mass, x1 = x0 + h v0 + h^2 (q0/3 + q1/6).
  const auto free = exact_step_coefficients(0.0, 0.0, 0.1);
  EXPECT_NEAR(free.xq0, 0.01 / 3.0, 1e-15);
  EXPECT_NEAR(free.xq1, 0.01 / 6.0, 1e-15);
  EXPECT_NEAR(free.vq0, 0.05, 1e-15);
}

TEST(ModalStep, GeneralizedAlphaIsSecondOrder) {
  const double k = 100.0, c = 0.4, T = 1.0;
  const ModalValue ref = reference(k, c, 1.0, 0.0, 0.0, 0.0, T);
  for (double rho : {1.0, 0.8, 0.0}) {
    double previous = 0.0;
    for (int n : {200, 400, 800}) {
      const double h = T / n;
      const auto method = GeneralizedAlpha::from_rho_infinity(rho);
      ModalValue state{1.0, 0.0, -k};
      for (int i = 0; i < n; ++i) state = generalized_alpha_step(method, state, 0.0, 0.0, k, c, h);
      const double error = std::abs(state.x - ref.x);
      if (previous > 0.0) {
        EXPECT_NEAR(std::log2(previous / error), 2.0, 0.15) << "rho_inf " << rho << ", n " << n;
      }
      previous = error;
    }
  }
}

}  // namespace
}  // namespace bfsi::structure
