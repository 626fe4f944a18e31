// Unit tests of the coupling schemes on two toy participants with a known coupled solution.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "coupling/coupling_scheme.hpp"
#include "io/files.hpp"

namespace bfsi::coupling {
namespace {

// Per step: the first writes y = a x + t_{n+1} from the second's x, the second writes x = b y + s_n
// (s_n its accepted state, s_{n+1} = x); coupled fixed point x = (b t + s) / (1 - a b).
class First : public Participant {
 public:
  explicit First(double a) : a_(a) {}
  std::string name() const override { return "first"; }
  DataMap start() override { return {{"y", Vector::Zero(2)}}; }
  DataMap solve(double dt, const DataMap& inputs) override {
    ++solves;
    trial_ = time_ + dt;
    return {{"y", a_ * inputs.at("x") + Vector::Constant(2, trial_)}};
  }
  void accept() override { time_ = trial_; }
  int solves = 0;

 private:
  double a_;
  double time_ = 0.0, trial_ = 0.0;
};

class Second : public Participant {
 public:
  explicit Second(double b) : b_(b) {}
  std::string name() const override { return "second"; }
  DataMap start() override { return {{"x", state_}}; }
  DataMap solve(double, const DataMap& inputs) override {
    trial_ = b_ * inputs.at("y") + state_;
    return {{"x", trial_}};
  }
  void accept() override { state_ = trial_; }
  const Vector& state() const { return state_; }

 private:
  double b_;
  Vector state_ = Vector::Zero(2);
  Vector trial_ = Vector::Zero(2);
};

// Exact coupled solution after `steps` steps of dt.
Vector exact(double a, double b, double dt, int steps) {
  Vector s = Vector::Zero(2);
  for (int n = 1; n <= steps; ++n) s = (Vector::Constant(2, b * n * dt) + s) / (1.0 - a * b);
  return s;
}

CouplingSettings strong(AccelerationKind kind, double tolerance = 1e-10) {
  CouplingSettings settings;
  settings.scheme = SchemeKind::implicit_serial;
  settings.acceleration.kind = kind;
  settings.default_limit = tolerance;
  settings.max_iterations = 100;
  return settings;
}

TEST(CouplingScheme, NamesRoundTrip) {
  for (const auto kind : {SchemeKind::explicit_serial, SchemeKind::explicit_parallel, SchemeKind::implicit_serial,
                          SchemeKind::implicit_parallel}) {
    EXPECT_EQ(parse_scheme(to_string(kind)), kind);
  }
  for (const auto kind : {MeasureKind::absolute, MeasureKind::relative, MeasureKind::residual_relative}) {
    EXPECT_EQ(parse_measure(to_string(kind)), kind);
  }
  EXPECT_THROW(parse_scheme("implicit"), core::InputError);
  EXPECT_THROW(parse_on_nonconvergence("ignore"), core::InputError);
}

TEST(CouplingScheme, ImplicitSerialConvergesToTheCoupledSolution) {
  for (const auto kind : {AccelerationKind::constant, AccelerationKind::aitken, AccelerationKind::iqn_ils}) {
    First first(-1.5);
    Second second(0.8);
    CouplingScheme scheme(strong(kind), first, second);
    scheme.initialize();
    for (int n = 0; n < 5; ++n) EXPECT_TRUE(scheme.advance(0.1).converged);
    EXPECT_LT((second.state() - exact(-1.5, 0.8, 0.1, 5)).norm(), 1e-8) << to_string(kind);
    EXPECT_NEAR(scheme.time(), 0.5, 1e-15);
    const auto totals = scheme.totals();
    EXPECT_EQ(totals["steps"], 5);
    EXPECT_EQ(totals["steps_not_converged"], 0);
    std::printf("%s: mean iterations %.2f\n", to_string(kind).c_str(), totals["iterations_mean"].get<double>());
  }
}

TEST(CouplingScheme, ImplicitParallelConvergesToTheCoupledSolution) {
  First first(-0.9);
  Second second(0.9);
  CouplingSettings settings = strong(AccelerationKind::iqn_ils);
  settings.scheme = SchemeKind::implicit_parallel;
  CouplingScheme scheme(settings, first, second);
  scheme.initialize();
  for (int n = 0; n < 4; ++n) EXPECT_TRUE(scheme.advance(0.1).converged);
  EXPECT_LT((second.state() - exact(-0.9, 0.9, 0.1, 4)).norm(), 1e-8);
}

TEST(CouplingScheme, ExplicitSchemesSolveOncePerStep) {
  First first(-0.5);
  Second second(0.5);
  CouplingSettings settings;
  settings.scheme = SchemeKind::explicit_serial;
  CouplingScheme scheme(settings, first, second);
  scheme.initialize();
  const StepReport report = scheme.advance(0.1);
  EXPECT_EQ(report.iterations, 1);
  EXPECT_EQ(first.solves, 1);
  // first read the second's start value x = 0: y = 0.1, x = 0.05
  EXPECT_NEAR(second.state()(0), 0.05, 1e-15);
}

TEST(CouplingScheme, ExplicitParallelReadsTheOtherStartValues) {
  First first(-0.5);
  Second second(0.5);
  CouplingSettings settings;
  settings.scheme = SchemeKind::explicit_parallel;
  CouplingScheme scheme(settings, first, second);
  scheme.initialize();
  scheme.advance(0.1);
  // second read y = 0 (the first's start value): x stays 0; first read x = 0: y = 0.1
  EXPECT_EQ(second.state()(0), 0.0);
  EXPECT_NEAR(scheme.data().at("y")(0), 0.1, 1e-15);
}

TEST(CouplingScheme, ALinearPredictorSavesIterations) {
  double mean[2] = {0.0, 0.0};
  for (int p = 0; p < 2; ++p) {
    First first(-1.5);
    Second second(0.8);
    CouplingSettings settings = strong(AccelerationKind::constant);
    settings.predictor = p == 0 ? PredictorKind::constant : PredictorKind::linear;
    CouplingScheme scheme(settings, first, second);
    scheme.initialize();
    for (int n = 0; n < 20; ++n) scheme.advance(0.1);
    mean[p] = scheme.totals()["iterations_mean"].get<double>();
    EXPECT_LT((second.state() - exact(-1.5, 0.8, 0.1, 20)).norm(), 1e-8 * exact(-1.5, 0.8, 0.1, 20).norm());
  }
  EXPECT_LT(mean[1], mean[0]);
}

TEST(CouplingScheme, MinimumIterationsAndStopOrWarn) {
  First first(-1.5);
  Second second(0.8);
  CouplingSettings settings = strong(AccelerationKind::constant);
  settings.acceleration.relaxation = 0.05;  // slow on purpose
  settings.max_iterations = 3;
  settings.on_nonconvergence = OnNonConvergence::warn;
  CouplingScheme warn(settings, first, second);
  warn.initialize();
  const StepReport report = warn.advance(0.1);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.iterations, 3);
  EXPECT_EQ(warn.totals()["steps_not_converged"], 1);

  First first2(-1.5);
  Second second2(0.8);
  settings.on_nonconvergence = OnNonConvergence::stop;
  CouplingScheme stop(settings, first2, second2);
  stop.initialize();
  EXPECT_THROW(stop.advance(0.1), core::RuntimeError);

  First first3(0.0);
  Second second3(0.0);  // converges at once
  CouplingSettings minimum = strong(AccelerationKind::iqn_ils);
  minimum.min_iterations = 4;
  CouplingScheme at_least(minimum, first3, second3);
  at_least.initialize();
  EXPECT_EQ(at_least.advance(0.1).iterations, 4);
}

TEST(CouplingScheme, NonConvergenceNamesTheMeasureFarthestAboveItsLimit) {
  // x is measured loosely (met at once), y tightly: the error must name y, not the first measure.
  First first(-1.5);
  Second second(0.8);
  CouplingSettings settings = strong(AccelerationKind::constant);
  settings.acceleration.relaxation = 0.05;
  settings.max_iterations = 3;
  settings.on_nonconvergence = OnNonConvergence::stop;
  settings.convergence = {{"x", MeasureKind::absolute, 1e3}, {"y", MeasureKind::absolute, 1e-14}};
  CouplingScheme scheme(settings, first, second);
  scheme.initialize();
  try {
    scheme.advance(0.1);
    FAIL() << "no error";
  } catch (const core::RuntimeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(y = "), std::string::npos) << what;
    EXPECT_NE(what.find("limit 1e-14"), std::string::npos) << what;
  }
}

TEST(CouplingScheme, MeasuresPerDatum) {
  First first(-1.5);
  Second second(0.8);
  CouplingSettings settings = strong(AccelerationKind::iqn_ils);
  settings.convergence = {{"x", MeasureKind::absolute, 1e-12}, {"y", MeasureKind::residual_relative, 1e-9}};
  CouplingScheme scheme(settings, first, second);
  scheme.initialize();
  const StepReport report = scheme.advance(0.1);
  ASSERT_EQ(report.residuals.size(), 2u);
  EXPECT_LE(report.residuals[0], 1e-12);
  EXPECT_LE(report.residuals[1], 1e-9);
  EXPECT_GE(report.iterations, 2);
}

TEST(CouplingScheme, InputErrorsNameTheFix) {
  First first(0.1);
  Second second(0.1);
  CouplingSettings settings;
  settings.convergence = {{"xx", MeasureKind::relative, 1e-6}};
  CouplingScheme scheme(settings, first, second);
  try {
    scheme.initialize();
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'x'"), std::string::npos) << e.what();
  }
  CouplingSettings twice;
  twice.min_iterations = 5;
  twice.max_iterations = 2;
  EXPECT_THROW(CouplingScheme(twice, first, second), core::InputError);
}

class Exploding : public First {
 public:
  Exploding() : First(1.0) {}
  DataMap solve(double, const DataMap&) override { return {{"y", Vector::Constant(2, NAN)}}; }
};

TEST(CouplingScheme, NonFiniteDataStopTheRun) {
  Exploding first;
  Second second(0.5);
  CouplingScheme scheme(CouplingSettings{}, first, second);
  scheme.initialize();
  EXPECT_THROW(scheme.advance(0.1), core::RuntimeError);
}

TEST(CouplingScheme, WritesStatisticsPerStep) {
  const auto path = std::filesystem::temp_directory_path() / "bfsi_test_coupling_statistics.csv";
  First first(-1.5);
  Second second(0.8);
  CouplingScheme scheme(strong(AccelerationKind::aitken), first, second);
  scheme.initialize();
  scheme.write_statistics(path);
  for (int n = 0; n < 3; ++n) scheme.advance(0.1);
  const io::CsvTable table = io::CsvTable::read(path);
  EXPECT_EQ(table.n_rows(), 3u);
  EXPECT_TRUE(table.has_column("residual_x"));
  EXPECT_GE(table.numbers("iterations")[0], 2.0);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bfsi::coupling
