// Verification on the added-mass model problem: weak coupling is unstable exactly above the
// critical mass ratio of its amplification matrix (1, 1/3, 1/7 as dt -> 0 for constant, linear and
// quadratic predictors) and stable below it; strong coupling equals the monolithic solution.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/added_mass.hpp"
#include "coupling/coupling_scheme.hpp"

namespace bfsi::coupling {
namespace {

AddedMassProblem problem(double ratio, int panels = 1) {
  AddedMassProblem p;
  p.n_panels = panels;
  p.mass_ratio = ratio;
  p.structure_mass = 1.0;
  p.stiffness = 100.0;
  return p;
}

// Runs the coupled problem; returns max |x| over the run relative to x0, and (if strong) the worst
// difference from the monolithic solution relative to max |x_monolithic|.
struct Outcome {
  double growth = 0.0;
  double error = 0.0;
  double mean_iterations = 0.0;
  bool diverged = false;
};

Outcome run(const AddedMassProblem& p, CouplingSettings settings, double dt, int steps) {
  IncompressibleFluid fluid(p);
  PanelStructure structure(p);
  MonolithicPanels monolithic(p);
  CouplingScheme scheme(settings, fluid, structure);
  scheme.initialize();
  Outcome outcome;
  double reference = 0.0;
  const double x0 = p.initial_displacements().cwiseAbs().maxCoeff();
  try {
    for (int n = 0; n < steps; ++n) {
      scheme.advance(dt);
      monolithic.step(dt);
      const Vector& x = scheme.data().at("displacement");
      outcome.growth = std::max(outcome.growth, x.cwiseAbs().maxCoeff() / x0);
      reference = std::max(reference, monolithic.displacement().cwiseAbs().maxCoeff());
      outcome.error = std::max(outcome.error, (x - monolithic.displacement()).cwiseAbs().maxCoeff());
      if (outcome.growth > 1e6) {
        outcome.diverged = true;
        break;
      }
    }
  } catch (const core::RuntimeError&) {
    outcome.diverged = true;
  }
  outcome.error /= reference;
  outcome.mean_iterations = scheme.totals()["iterations_mean"].get<double>();
  return outcome;
}

CouplingSettings weak(PredictorKind predictor = PredictorKind::constant) {
  CouplingSettings settings;
  settings.scheme = SchemeKind::explicit_serial;
  settings.predictor = predictor;
  return settings;
}

CouplingSettings strong(AccelerationKind kind, SchemeKind scheme = SchemeKind::implicit_serial) {
  CouplingSettings settings;
  settings.scheme = scheme;
  settings.acceleration.kind = kind;
  settings.acceleration.relaxation = 0.5;
  settings.convergence = {{"acceleration", MeasureKind::relative, 1e-10}};
  settings.max_iterations = 200;
  settings.on_nonconvergence = OnNonConvergence::stop;
  return settings;
}

TEST(AddedMass, CriticalRatioTendsToTheTheory) {
  // omega dt = 10 * 1e-4: the dt -> 0 limits 1, 1/3, 1/7 to O(dt^2)
  const double dt = 1e-4;
  const double constant = critical_mass_ratio(problem(1.0), dt, PredictorKind::constant);
  const double linear = critical_mass_ratio(problem(1.0), dt, PredictorKind::linear);
  const double quadratic = critical_mass_ratio(problem(1.0), dt, PredictorKind::quadratic);
  std::printf("critical added-mass ratio (dt = 1e-4): constant %.6f, linear %.6f, quadratic %.6f\n", constant, linear,
              quadratic);
  EXPECT_NEAR(constant, 1.0, 1e-3);
  EXPECT_NEAR(linear, 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(quadratic, 1.0 / 7.0, 1e-3);
  // the panel problem: the ratio is defined on the largest eigenvalue, so the same limit
  EXPECT_NEAR(critical_mass_ratio(problem(1.0, 8), dt, PredictorKind::constant), 1.0, 1e-3);
}

TEST(AddedMass, WeakCouplingIsStableBelowAndUnstableAboveTheCriticalRatio) {
  const double dt = 1e-3;
  for (const int panels : {1, 8}) {
    for (const auto predictor : {PredictorKind::constant, PredictorKind::linear}) {
      const double critical = critical_mass_ratio(problem(1.0, panels), dt, predictor);
      const Outcome below = run(problem(0.95 * critical, panels), weak(predictor), dt, 4000);
      const Outcome above = run(problem(1.05 * critical, panels), weak(predictor), dt, 4000);
      std::printf("weak, %d panel(s), %s predictor: mu_crit %.4f; growth %.3g at 0.95 mu_crit, %s at 1.05 mu_crit\n",
                  panels, to_string(predictor).c_str(), critical, below.growth,
                  above.diverged ? "diverged" : std::to_string(above.growth).c_str());
      EXPECT_FALSE(below.diverged);
      EXPECT_LT(below.growth, 1.5);
      EXPECT_TRUE(above.diverged || above.growth > 1e3);
    }
  }
}

TEST(AddedMass, StrongCouplingEqualsTheMonolithicSolution) {
  const double dt = 1e-3;
  for (const double ratio : {0.5, 2.0, 10.0}) {
    for (const auto kind : {AccelerationKind::aitken, AccelerationKind::iqn_ils}) {
      const Outcome outcome = run(problem(ratio, 8), strong(kind), dt, 1000);
      std::printf("strong serial %s, mu = %g: max |x - x_mono| / max |x_mono| = %.2e, %.2f iterations/step\n",
                  to_string(kind).c_str(), ratio, outcome.error, outcome.mean_iterations);
      EXPECT_FALSE(outcome.diverged);
      EXPECT_LT(outcome.error, 1e-8);
    }
  }
  const Outcome parallel =
      run(problem(4.0, 8), strong(AccelerationKind::iqn_ils, SchemeKind::implicit_parallel), dt, 500);
  std::printf("strong parallel iqn_ils, mu = 4: error %.2e, %.2f iterations/step\n", parallel.error,
              parallel.mean_iterations);
  EXPECT_LT(parallel.error, 1e-8);
}

TEST(AddedMass, ConstantRelaxationDivergesWhereTheoryPredicts) {
  // serial Gauss-Seidel with factor w on one panel: the iteration map has slope -mu', mu' =
  // mu m / (m + k dt^2 / 4); it converges iff |1 - w (1 + mu')| < 1, i.e. mu' < 2 / w - 1 = 3 for w = 0.5
  const double dt = 1e-3;
  CouplingSettings settings = strong(AccelerationKind::constant);
  settings.max_iterations = 500;
  EXPECT_FALSE(run(problem(2.5), settings, dt, 20).diverged);
  settings.on_nonconvergence = OnNonConvergence::stop;
  EXPECT_TRUE(run(problem(3.5), settings, dt, 20).diverged);
}

TEST(AddedMass, MonolithicSolutionHasTheCoupledFrequency) {
  // one panel: omega = sqrt(k / (m (1 + mu))); the trapezoidal rule's frequency 2/dt atan(omega dt / 2)
  const AddedMassProblem p = problem(3.0);
  MonolithicPanels monolithic(p);
  const double dt = 1e-3;
  const int steps = 2000;
  for (int n = 0; n < steps; ++n) monolithic.step(dt);
  const double omega = std::sqrt(100.0 / 4.0);
  const double discrete = 2.0 / dt * std::atan(omega * dt / 2.0);
  EXPECT_NEAR(monolithic.displacement()(0), 0.01 * std::cos(discrete * steps * dt), 1e-12);
}

}  // namespace
}  // namespace bfsi::coupling
