// The added-mass model problem: spring-mass pistons (panels) driving an incompressible fluid,
// with its monolithic solution and the stability theory of weak coupling.
#pragma once

#include "coupling/participant.hpp"
#include "coupling/predictor.hpp"

namespace bfsi::coupling {

/// n panels of mass m, stiffness k and damping c each, wetted by an incompressible fluid whose
/// pressure on them is -M_a a + f(t): for one panel a piston on a fluid column (M_a = rho A L); for
/// n panels a wall under a thin channel open at both ends, M_a proportional to the inverse of the
/// discrete Laplacian tridiag(-1, 2, -1), scaled so that the largest eigenvalue of M_s^-1 M_a is
/// the mass ratio mu. Monolithic equations:  (M_s + M_a) a + C v + K x = f(t),  f = F0 sin(W t).
struct AddedMassProblem {
  int n_panels = 1;
  double structure_mass = 1.0;         ///< m, per panel (kg)
  double stiffness = 100.0;            ///< k, per panel (N/m)
  double damping = 0.0;                ///< c, per panel (N s/m)
  double mass_ratio = 0.5;             ///< mu = lambda_max(M_s^-1 M_a)
  double initial_displacement = 0.01;  ///< m (a half-sine over the panels)
  double forcing_amplitude = 0.0;      ///< F0 (N per panel)
  double forcing_frequency = 0.0;      ///< W (rad/s)

  /// The added-mass matrix M_a (n x n, symmetric positive definite).
  Matrix added_mass() const;
  /// Initial displacement of every panel.
  Vector initial_displacements() const;
  /// f(t) on every panel.
  Vector forcing(double time) const;
  /// The acceleration at t = 0 that satisfies the monolithic equations.
  Vector initial_accelerations() const;
};

/// The structure: M_s a + C v + K x = F (the fluid force), Newmark average acceleration
/// (trapezoidal). Writes "displacement", "velocity", "acceleration"; reads "force".
class PanelStructure : public Participant {
 public:
  explicit PanelStructure(const AddedMassProblem& problem);
  std::string name() const override { return "structure"; }
  DataMap start() override;
  DataMap solve(double dt, const DataMap& inputs) override;
  void accept() override;
  long n_solves() const { return n_solves_; }

 private:
  AddedMassProblem problem_;
  Vector x0_, v0_, a0_, x1_, v1_, a1_;
  long n_solves_ = 0;
};

/// The fluid: F = -M_a a + f(t_{n+1}) from the structure's acceleration. Writes "force"; reads
/// "acceleration".
class IncompressibleFluid : public Participant {
 public:
  explicit IncompressibleFluid(const AddedMassProblem& problem);
  std::string name() const override { return "fluid"; }
  DataMap start() override;
  DataMap solve(double dt, const DataMap& inputs) override;
  void accept() override;
  long n_solves() const { return n_solves_; }

 private:
  AddedMassProblem problem_;
  Matrix added_mass_;
  double time_ = 0.0;
  double trial_time_ = 0.0;
  long n_solves_ = 0;
};

/// The monolithic solution with the same Newmark rule: what strong coupling converges to.
class MonolithicPanels {
 public:
  explicit MonolithicPanels(const AddedMassProblem& problem);
  void step(double dt);
  const Vector& displacement() const { return x_; }
  const Vector& velocity() const { return v_; }
  const Vector& acceleration() const { return a_; }
  double time() const { return time_; }

 private:
  AddedMassProblem problem_;
  Matrix mass_;
  Vector x_, v_, a_;
  double time_ = 0.0;
};

/// Spectral radius of one step of weak coupling (explicit serial, fluid first, the fluid reading the
/// structure's acceleration extrapolated by `predictor`) for the free problem (f = 0). Above 1 the
/// coupled scheme is unstable. As dt -> 0 it exceeds 1 exactly when mu > 1 (constant predictor),
/// mu > 1/3 (linear), mu > 1/7 (quadratic).
double weak_coupling_spectral_radius(const AddedMassProblem& problem, double dt, PredictorKind predictor);

/// The mass ratio at which weak coupling becomes unstable for this problem and dt (bisection on
/// weak_coupling_spectral_radius).
double critical_mass_ratio(AddedMassProblem problem, double dt, PredictorKind predictor);

}  // namespace bfsi::coupling
