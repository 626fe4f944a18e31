// Prediction intervals, inverse design (all roots) and optimisation with desirability on known polynomials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "doe/factorial.hpp"
#include "doe/inverse_design.hpp"
#include "doe/optimizer.hpp"

namespace bfsi::doe {
namespace {

Surrogate polynomial(const std::string& spec, std::vector<double> coefficients, std::vector<Factor> factors) {
  Surrogate s;
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  s.factors = std::move(factors);
  s.model = Model::parse(spec, names);
  s.beta = Eigen::Map<Vector>(coefficients.data(), static_cast<Eigen::Index>(coefficients.size()));
  s.response = "y";
  return s;
}

TEST(Solve, FindsEveryRootOfAQuadraticAndFlagsExtrapolation) {
  // y = x^2 - 0.25 (terms 1, x, x^2): roots at -0.5 and 0.5; y = 3 has roots +-sqrt(3.25), outside [-1, 1].
  const Surrogate s = polynomial("x + x^2", {-0.25, 0.0, 1.0}, {parse_factor("x=10:20")});
  const auto roots = solve_for_factor(s, 0, 0.0, Vector::Zero(1));
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0].coded, -0.5, 1e-12);
  EXPECT_NEAR(roots[1].coded, 0.5, 1e-12);
  EXPECT_NEAR(roots[1].natural, 17.5, 1e-10);
  EXPECT_NEAR(roots[1].slope, 1.0, 1e-6);
  EXPECT_FALSE(roots[0].extrapolated);
  EXPECT_TRUE(solve_for_factor(s, 0, 3.0, Vector::Zero(1)).empty());
  const auto far = solve_for_factor(s, 0, 3.0, Vector::Zero(1), -3.0, 3.0);
  ASSERT_EQ(far.size(), 2u);
  EXPECT_NEAR(far[1].coded, std::sqrt(3.25), 1e-12);
  EXPECT_TRUE(far[1].extrapolated);
  // A response that does not depend on the factor and equals the target has no isolated solution.
  const Surrogate flat = polynomial("x", {1.0, 0.0}, {parse_factor("x=0:1")});
  EXPECT_THROW(solve_for_factor(flat, 0, 1.0, Vector::Zero(1)), core::InputError);
  // The other factors must have values.
  const Surrogate two = polynomial("linear", {0, 1, 1}, {parse_factor("a=0:1"), parse_factor("b=0:1")});
  EXPECT_THROW(solve_for_factor(two, 0, 0.5, Vector::Constant(2, std::nan(""))), core::InputError);
}

TEST(Optimize, MinMaxAndTargetWithinBounds) {
  // y = 1 + 2a - b + a b: a saddle, so the extremes of the box are at corners.
  const Surrogate s = polynomial("a*b", {1, 2, -1, 1}, {parse_factor("a=0:10"), parse_factor("b=0:10")});
  Objective obj;
  obj.surrogate = s;
  obj.goal = Goal::maximize;
  OptimizeResult r = optimize({obj}, {});
  EXPECT_NEAR(r.responses[0], std::max({1 + 2 - 1 + 1.0, 1 + 2 + 1 - 1.0, 1 - 2 - 1 - 1.0, 1 - 2 + 1 + 1.0}), 1e-6);
  obj.goal = Goal::minimize;
  r = optimize({obj}, {});
  EXPECT_NEAR(r.responses[0], -3.0, 1e-6);
  obj.goal = Goal::target;
  obj.target = 1.5;
  r = optimize({obj}, {});
  EXPECT_NEAR(r.responses[0], 1.5, 1e-6);
  // Fixed factor and tighter bounds.
  OptimizeOptions options;
  options.fixed = Vector::Constant(2, std::nan(""));
  options.fixed(1) = 0.0;
  options.coded_low = Vector::Constant(2, -0.5);
  options.coded_high = Vector::Constant(2, 0.5);
  obj.goal = Goal::maximize;
  r = optimize({obj}, options);
  EXPECT_NEAR(r.coded(0), 0.5, 1e-6);
  EXPECT_EQ(r.coded(1), 0.0);
  EXPECT_NEAR(r.natural(0), 7.5, 1e-5);
}

TEST(Optimize, StationaryPointOfMontgomeryExample11_2) {
  // The second-order model of Montgomery Example 11.2 has its maximum at x1 = 0.389, x2 = 0.306, y = 80.21.
  const Surrogate s =
      polynomial("quadratic", {79.94, 0.995, 0.515, 0.25, -1.376, -1.001}, {coded_factor("x1"), coded_factor("x2")});
  Objective obj;
  obj.surrogate = s;
  obj.goal = Goal::maximize;
  const OptimizeResult r = optimize({obj}, {});
  EXPECT_NEAR(r.coded(0), 0.389, 1e-3);
  EXPECT_NEAR(r.coded(1), 0.306, 1e-3);
  EXPECT_NEAR(r.responses[0], 80.21, 5e-3);
}

TEST(Desirability, DerringerSuichRampsAndCompositeOptimum) {
  Objective o;
  o.goal = Goal::maximize;
  o.low = 10;
  o.high = 20;
  EXPECT_EQ(desirability(o, 5), 0.0);
  EXPECT_NEAR(desirability(o, 15), 0.5, 1e-15);
  EXPECT_EQ(desirability(o, 25), 1.0);
  o.weight = 2;
  EXPECT_NEAR(desirability(o, 15), 0.25, 1e-15);
  o = Objective{};
  o.goal = Goal::target;
  o.target = 12;
  o.low = 10;
  o.high = 20;
  EXPECT_NEAR(desirability(o, 11), 0.5, 1e-15);
  EXPECT_NEAR(desirability(o, 16), 0.5, 1e-15);
  EXPECT_EQ(desirability(o, 21), 0.0);
  // Two goals on one response y = x over [-1, 1]: maximise (d1 = (x+1)/2) and minimise with weight 2
  // (d2 = ((1-x)/2)^2). sqrt(d1 d2) peaks where (1-x)(-3x-1) = 0, x = -1/3; with weight 1, at x = 0.
  const Surrogate s = polynomial("x", {0, 1}, {coded_factor("x")});
  Objective up;
  up.surrogate = s;
  up.goal = Goal::maximize;
  up.low = -1;
  up.high = 1;
  Objective down = up;
  down.goal = Goal::minimize;
  const OptimizeResult r = optimize({up, down}, {});
  EXPECT_NEAR(r.coded(0), 0.0, 1e-4);
  EXPECT_NEAR(r.desirability, 0.5, 1e-6);
  down.weight = 2;
  const OptimizeResult r2 = optimize({up, down}, {});
  EXPECT_NEAR(r2.coded(0), -1.0 / 3.0, 1e-4);
  EXPECT_NEAR(r2.desirability, std::sqrt((2.0 / 3.0 / 2.0) * std::pow(4.0 / 3.0 / 2.0, 2)), 1e-6);
}

TEST(Predict, IntervalsFollowTheFormulas) {
  // 2^2 x 3 replicates, linear model: (X'X)^-1 = I / 12, so at (1, 1) x'(X'X)^-1 x = 3 / 12.
  DesignOptions options;
  options.replicates = 3;
  const Design design = full_factorial({coded_factor("A"), coded_factor("B")}, options);
  Vector y(12);
  y << 28, 36, 18, 31, 25, 32, 19, 30, 27, 32, 23, 29;
  const FitResult fit = fit_model(Model::parse("linear", {"A", "B"}), design.coded, y);
  const Vector x = Vector::Ones(2);
  const Prediction p = predict(fit, x, 0.95);
  EXPECT_NEAR(p.value, 27.5 + 25.0 / 6.0 - 2.5, 1e-12);
  EXPECT_NEAR(p.se_fit, fit.s * std::sqrt(0.25), 1e-12);
  const double t = t_quantile(0.95, 9.0);
  EXPECT_NEAR(t, 2.262157, 1e-6);  // Student t, 9 df, 97.5 %
  EXPECT_NEAR(p.pi_high - p.value, t * fit.s * std::sqrt(1.25), 1e-12);
  EXPECT_THROW(predict(fit, Vector::Ones(3)), core::InputError);
}

}  // namespace
}  // namespace bfsi::doe

namespace bfsi::doe {

TEST(GoalGrammar, ParsesEveryFormAndNamesTheGoalInItsErrors) {
  Surrogate y;
  y.response = "y";
  Surrogate z;
  z.response = "z";
  const Objective min = parse_objective("min", {y});
  EXPECT_EQ(min.goal, Goal::minimize);
  EXPECT_EQ(min.surrogate.response, "y");
  const Objective target = parse_objective("z : target : 2.5 : 1 : 4 : 2", {y, z});
  EXPECT_EQ(target.surrogate.response, "z");
  EXPECT_EQ(target.goal, Goal::target);
  EXPECT_EQ(target.target, 2.5);
  EXPECT_EQ(target.low, 1.0);
  EXPECT_EQ(target.high, 4.0);
  EXPECT_EQ(target.weight, 2.0);
  const Objective max = parse_objective("y:max:0:1", {y, z});
  EXPECT_EQ(max.goal, Goal::maximize);
  EXPECT_EQ(max.weight, 1.0);
  auto error = [&](const std::string& goal) {
    try {
      parse_objective(goal, {y, z});
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("min").find("name the response"), std::string::npos);
  EXPECT_NE(error("w:min").find("'w' is not a response"), std::string::npos);
  EXPECT_NE(error("y").find("missing min, max or target"), std::string::npos);
  EXPECT_NE(error("y:target").find("target needs a value"), std::string::npos);
  EXPECT_NE(error("y:min:1").find("give both LOW and HIGH"), std::string::npos);
  EXPECT_NE(error("y:min:2:1").find("LOW must be below HIGH"), std::string::npos);
  EXPECT_NE(error("y:min:0:1:0").find("the weight must be > 0"), std::string::npos);
  EXPECT_NE(error("y:min:0:1:1:5").find("too many fields"), std::string::npos);
  EXPECT_NE(error("y:target:abc").find("--goal y:target:abc: 'abc' is not a number"), std::string::npos);
}

}  // namespace bfsi::doe
