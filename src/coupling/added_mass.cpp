// The added-mass model problem: participants, monolithic solution, weak-coupling stability.
#include "coupling/added_mass.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace bfsi::coupling {

Matrix AddedMassProblem::added_mass() const {
  BFSI_REQUIRE(n_panels >= 1, core::InputError(fmt::format("added_mass.panels = {}: must be >= 1", n_panels)));
  const auto n = static_cast<Eigen::Index>(n_panels);
  if (n == 1) return Matrix::Constant(1, 1, mass_ratio * structure_mass);
  Matrix laplacian = Matrix::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    laplacian(i, i) = 2.0;
    if (i > 0) laplacian(i, i - 1) = -1.0;
    if (i + 1 < n) laplacian(i, i + 1) = -1.0;
  }
  // smallest eigenvalue of tridiag(-1, 2, -1): 2 - 2 cos(pi / (n + 1))
  const double smallest = 2.0 - 2.0 * std::cos(std::numbers::pi / static_cast<double>(n + 1));
  return mass_ratio * structure_mass * smallest * laplacian.inverse();
}

Vector AddedMassProblem::initial_displacements() const {
  Vector x(n_panels);
  for (int i = 0; i < n_panels; ++i) {
    x(i) = initial_displacement * std::sin(std::numbers::pi * (i + 0.5) / n_panels);
  }
  if (n_panels == 1) x(0) = initial_displacement;
  return x;
}

Vector AddedMassProblem::forcing(double time) const {
  return Vector::Constant(n_panels, forcing_amplitude * std::sin(forcing_frequency * time));
}

Vector AddedMassProblem::initial_accelerations() const {
  const Matrix mass = structure_mass * Matrix::Identity(n_panels, n_panels) + added_mass();
  return mass.ldlt().solve(forcing(0.0) - stiffness * initial_displacements());
}

PanelStructure::PanelStructure(const AddedMassProblem& problem) : problem_(problem) {
  x0_ = problem_.initial_displacements();
  v0_ = Vector::Zero(problem_.n_panels);
  a0_ = problem_.initial_accelerations();
  x1_ = x0_;
  v1_ = v0_;
  a1_ = a0_;
}

DataMap PanelStructure::start() {
  return {{"displacement", x0_}, {"velocity", v0_}, {"acceleration", a0_}};
}

DataMap PanelStructure::solve(double dt, const DataMap& inputs) {
  ++n_solves_;
  const Vector& force = inputs.at("force");
  const double m = problem_.structure_mass, c = problem_.damping, k = problem_.stiffness;
  // (m + c dt/2 + k dt^2/4) a1 = F1 - c (v0 + dt/2 a0) - k (x0 + dt v0 + dt^2/4 a0)
  const Vector predictor_x = x0_ + dt * v0_ + 0.25 * dt * dt * a0_;
  const Vector predictor_v = v0_ + 0.5 * dt * a0_;
  a1_ = (force - c * predictor_v - k * predictor_x) / (m + 0.5 * c * dt + 0.25 * k * dt * dt);
  x1_ = predictor_x + 0.25 * dt * dt * a1_;
  v1_ = predictor_v + 0.5 * dt * a1_;
  return {{"displacement", x1_}, {"velocity", v1_}, {"acceleration", a1_}};
}

void PanelStructure::accept() {
  x0_ = x1_;
  v0_ = v1_;
  a0_ = a1_;
}

IncompressibleFluid::IncompressibleFluid(const AddedMassProblem& problem)
    : problem_(problem), added_mass_(problem.added_mass()) {}

DataMap IncompressibleFluid::start() {
  return {{"force", -added_mass_ * problem_.initial_accelerations() + problem_.forcing(0.0)}};
}

DataMap IncompressibleFluid::solve(double dt, const DataMap& inputs) {
  ++n_solves_;
  trial_time_ = time_ + dt;
  return {{"force", -added_mass_ * inputs.at("acceleration") + problem_.forcing(trial_time_)}};
}

void IncompressibleFluid::accept() {
  time_ = trial_time_;
}

MonolithicPanels::MonolithicPanels(const AddedMassProblem& problem) : problem_(problem) {
  mass_ = problem_.structure_mass * Matrix::Identity(problem_.n_panels, problem_.n_panels) + problem_.added_mass();
  x_ = problem_.initial_displacements();
  v_ = Vector::Zero(problem_.n_panels);
  a_ = problem_.initial_accelerations();
}

void MonolithicPanels::step(double dt) {
  const double c = problem_.damping, k = problem_.stiffness;
  const auto n = static_cast<Eigen::Index>(problem_.n_panels);
  const Vector predictor_x = x_ + dt * v_ + 0.25 * dt * dt * a_;
  const Vector predictor_v = v_ + 0.5 * dt * a_;
  const Matrix effective = mass_ + (0.5 * c * dt + 0.25 * k * dt * dt) * Matrix::Identity(n, n);
  time_ += dt;
  a_ = effective.ldlt().solve(problem_.forcing(time_) - c * predictor_v - k * predictor_x);
  x_ = predictor_x + 0.25 * dt * dt * a_;
  v_ = predictor_v + 0.5 * dt * a_;
}

double weak_coupling_spectral_radius(const AddedMassProblem& problem, double dt, PredictorKind predictor) {
  // State z = (x_n, v_n, a_n, a_{n-1}, a_{n-2}); one explicit serial step:
  //   F_{n+1} = -M_a a*,  a* = a_n | 2 a_n - a_{n-1} | 3 a_n - 3 a_{n-1} + a_{n-2}
  //   structure: Newmark with F_{n+1}.
  const auto n = static_cast<Eigen::Index>(problem.n_panels);
  const Matrix added = problem.added_mass();
  const double m = problem.structure_mass, c = problem.damping, k = problem.stiffness;
  const double effective = m + 0.5 * c * dt + 0.25 * k * dt * dt;
  const Eigen::Index size = 5 * n;
  Matrix step = Matrix::Zero(size, size);
  const double w0 = predictor == PredictorKind::constant ? 1.0 : predictor == PredictorKind::linear ? 2.0 : 3.0;
  const double w1 = predictor == PredictorKind::constant ? 0.0 : predictor == PredictorKind::linear ? -1.0 : -3.0;
  const double w2 = predictor == PredictorKind::quadratic ? 1.0 : 0.0;
  for (Eigen::Index j = 0; j < size; ++j) {
    Vector z = Vector::Zero(size);
    z(j) = 1.0;
    const Vector x = z.segment(0, n), v = z.segment(n, n), a = z.segment(2 * n, n);
    const Vector a1 = z.segment(3 * n, n), a2 = z.segment(4 * n, n);
    const Vector force = -added * (w0 * a + w1 * a1 + w2 * a2);
    const Vector px = x + dt * v + 0.25 * dt * dt * a;
    const Vector pv = v + 0.5 * dt * a;
    const Vector anew = (force - c * pv - k * px) / effective;
    Vector next(size);
    next << px + 0.25 * dt * dt * anew, pv + 0.5 * dt * anew, anew, a, a1;
    step.col(j) = next;
  }
  const Eigen::EigenSolver<Matrix> eigen(step, false);
  return eigen.eigenvalues().cwiseAbs().maxCoeff();
}

double critical_mass_ratio(AddedMassProblem problem, double dt, PredictorKind predictor) {
  const auto unstable = [&](double ratio) {
    problem.mass_ratio = ratio;
    return weak_coupling_spectral_radius(problem, dt, predictor) > 1.0 + 1e-10;
  };
  double low = 0.0, high = 1.0;
  while (!unstable(high)) {
    low = high;
    high *= 2.0;
    BFSI_REQUIRE(high < 1e6, core::RuntimeError("critical_mass_ratio: weak coupling stays stable up to mu = 1e6"));
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (unstable(mid) ? high : low) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace bfsi::coupling
