// Unit tests of the accelerations and predictors on linear fixed-point maps with known fixed points.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "core/error.hpp"
#include "coupling/acceleration.hpp"
#include "coupling/predictor.hpp"

namespace bfsi::coupling {
namespace {

// G(x) = A x + b with the fixed point x* = (I - A)^-1 b.
struct LinearMap {
  Matrix a;
  Vector b;
  Vector operator()(const Vector& x) const { return a * x + b; }
  Vector fixed_point() const { return (Matrix::Identity(a.rows(), a.cols()) - a).lu().solve(b); }
};

LinearMap test_map(int n, double strength) {
  LinearMap map;
  map.a = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    map.a(i, i) = -strength * (1.0 + i) / n;  // eigenvalues in [-strength, -strength/n]: divergent plain iteration
    if (i + 1 < n) map.a(i, i + 1) = 0.1 * strength;
  }
  map.b = Vector::LinSpaced(n, 1.0, 2.0);
  return map;
}

int iterations_to_converge(Acceleration& acceleration, const LinearMap& map, Vector x, double tolerance = 1e-10,
                           int max_iterations = 200) {
  const Vector exact = map.fixed_point();
  for (int k = 0; k < max_iterations; ++k) {
    const Vector g = map(x);
    if ((g - x).norm() <= tolerance * g.norm()) {
      EXPECT_LT((g - exact).norm(), 1e-8 * exact.norm());
      return k + 1;
    }
    x = acceleration.next(x, g, k);
  }
  return max_iterations + 1;
}

TEST(Acceleration, NamesRoundTrip) {
  for (const auto kind : {AccelerationKind::constant, AccelerationKind::aitken, AccelerationKind::iqn_ils}) {
    EXPECT_EQ(parse_acceleration(to_string(kind)), kind);
  }
  EXPECT_THROW(parse_acceleration("iqn-imvj"), core::InputError);
  AccelerationSettings bad;
  bad.relaxation = 0.0;
  EXPECT_THROW(make_acceleration(bad), core::InputError);
}

TEST(Acceleration, ConstantRelaxationConvergesAtItsRate) {
  // scalar G(x) = -2 x + 3, fixed point 1; omega = 0.25 gives the rate |1 - 0.25 * 3| = 0.25
  LinearMap map{Matrix::Constant(1, 1, -2.0), Vector::Constant(1, 3.0)};
  ConstantRelaxation relaxation(0.25);
  const int n = iterations_to_converge(relaxation, map, Vector::Zero(1));
  EXPECT_GE(n, 15);
  EXPECT_LE(n, 20);
}

TEST(Acceleration, AitkenSolvesAScalarLinearMapInThreeIterations) {
  LinearMap map{Matrix::Constant(1, 1, -5.0), Vector::Constant(1, 3.0)};
  AitkenRelaxation aitken(0.1);
  EXPECT_LE(iterations_to_converge(aitken, map, Vector::Zero(1)), 3);
}

TEST(Acceleration, IqnIlsConvergesWhereThePlainIterationDiverges) {
  const LinearMap map = test_map(10, 3.0);
  AccelerationSettings settings;
  settings.relaxation = 0.1;
  IqnIls iqn(settings);
  const int n = iterations_to_converge(iqn, map, Vector::Zero(10));
  // a secant method on an n-dimensional linear map: at most n + 2 iterations
  EXPECT_LE(n, 12);
  AitkenRelaxation aitken(0.1);
  const int n_aitken = iterations_to_converge(aitken, map, Vector::Zero(10));
  std::printf("10-dim linear map, spectral radius 3: IQN-ILS %d, Aitken %d iterations\n", n, n_aitken);
  EXPECT_LT(n, n_aitken);
}

TEST(Acceleration, IqnIlsReusesPastStepsAndFiltersDependentColumns) {
  const LinearMap map = test_map(8, 2.0);
  AccelerationSettings settings;
  settings.reuse = 4;
  IqnIls iqn(settings);
  const int first = iterations_to_converge(iqn, map, Vector::Zero(8));
  iqn.end_step();
  EXPECT_GT(iqn.n_columns(), 0);
  // the next "time step": a new right-hand side, same Jacobian; the reused columns know it
  LinearMap next = map;
  next.b *= 1.5;
  const int second = iterations_to_converge(iqn, next, Vector::Zero(8));
  std::printf("IQN-ILS with reuse: %d iterations in the first step, %d in the second\n", first, second);
  EXPECT_LT(second, first);
  EXPECT_LE(second, 3);
  // without reuse the second step costs as much as the first
  settings.reuse = 0;
  IqnIls fresh(settings);
  iterations_to_converge(fresh, map, Vector::Zero(8));
  fresh.end_step();
  EXPECT_EQ(fresh.n_columns(), 0);
}

TEST(Acceleration, IqnIlsFilterDropsRepeatedDirections) {
  AccelerationSettings settings;
  settings.filter = 1e-3;
  IqnIls iqn(settings);
  // residuals that change along one direction only: one column survives
  Vector x = Vector::Zero(4);
  const Vector direction = Vector::Unit(4, 1);
  for (int k = 0; k < 4; ++k) {
    const Vector g = x + (1.0 + k) * direction;
    x = iqn.next(x, g, k);
  }
  EXPECT_LE(iqn.n_columns(), 1);
  EXPECT_GE(iqn.n_filtered(), 1);
}

TEST(Acceleration, SafeStartFromAZeroState) {
  // G(x) = 0 at x = 0: zero residual differences carry no information and must not break the QR
  IqnIls iqn(AccelerationSettings{});
  const Vector zero = Vector::Zero(3);
  Vector x = iqn.next(zero, zero, 0);
  x = iqn.next(x, zero, 1);
  EXPECT_TRUE(x.allFinite());
  EXPECT_EQ(x.norm(), 0.0);
  AitkenRelaxation aitken(0.5);
  x = aitken.next(zero, zero, 0);
  x = aitken.next(x, zero, 1);
  EXPECT_TRUE(x.allFinite());
}

TEST(Predictor, ExtrapolatesPolynomialsExactly) {
  const auto value = [](double t) { return Vector::Constant(2, 1.0 + 2.0 * t - 3.0 * t * t); };
  Predictor quadratic(PredictorKind::quadratic), linear(PredictorKind::linear), constant(PredictorKind::constant);
  for (double t : {0.0, 0.1, 0.25}) {
    for (Predictor* p : {&quadratic, &linear, &constant}) p->push(t, {{"x", value(t)}});
  }
  EXPECT_NEAR((quadratic.predict(0.4).at("x") - value(0.4)).norm(), 0.0, 1e-13);
  const double slope = (value(0.25)(0) - value(0.1)(0)) / 0.15;
  EXPECT_NEAR(linear.predict(0.4).at("x")(0), value(0.25)(0) + slope * 0.15, 1e-13);
  EXPECT_EQ(constant.predict(0.4).at("x"), value(0.25));
  EXPECT_THROW(parse_predictor("cubic"), core::InputError);
}

}  // namespace
}  // namespace bfsi::coupling
