// The geometrically nonlinear strip: planar geometrically exact (Simo-Reissner) beam elements in the
// root frame, with every inertial term of the root's motion, follower loads, and Newton iterations
// inside generalized-alpha (or Newmark) steps.
#pragma once

#include <vector>

#include "structure/band_matrix.hpp"
#include "structure/modal_step.hpp"
#include "structure/reissner_element.hpp"
#include "structure/strip_config.hpp"
#include "structure/strip_model.hpp"

namespace bfsi::structure {

/// A large-deflection strip. Unknowns per node: root-frame position (x, y) and section rotation theta;
/// the root node is clamped. Mass is consistent (linear interpolation), with the rotary inertia of
/// the sections rhoI = rhoA EI/EA (without it the rotations are algebraic unknowns, which the
/// midpoint form of generalized-alpha leaves undamped and which then drift). The interface's mass
/// properties include it: J adds the integral of rhoI, h_rel adds that of rhoI theta'. Each node obeys
///   M (a_rel + a0 + alpha k x r - Omega^2 r + 2 Omega k x v_rel) + f_int(q) + f_damp = f_ext(q),
///   I_rot (alpha + theta'') + m_int(q) = 0,
/// i.e. the strip keeps the full absolute acceleration of the root-frame motion: translation,
/// angular acceleration, centripetal and Coriolis terms; centrifugal stiffening and the tension of
/// axial loads come from the geometric nonlinearity. Damping: Kelvin-Voigt on the curvature rate,
/// M_d = tau EI dk/dt, with tau = 2 zeta_1 / omega_1 so that the first bending mode has the damping
/// ratio strip.damping[0] (and mode i about zeta_1 omega_i / omega_1); it is objective under large
/// rotations. The stiff axial and shear modes are left to the integrator's dissipation (rho_inf < 1).
class NonlinearStrip final : public StripModel {
 public:
  /// A solve() with dt below this fraction of the first period starts a motion: positions and
  /// velocities stay and the accelerations become consistent with the new loads and base motion.
  static constexpr double kVanishingStep = 1e-6;

  explicit NonlinearStrip(const StripConfig& config);

  std::string name() const override;
  const std::vector<double>& stations() const override { return stations_; }
  void solve(double dt, const StripLoads& loads, const BaseMotion& base) override;
  void accept() override;
  void set_time_integration(const GeneralizedAlpha& method) override;
  void solve_static(const StripLoads& loads, const BaseMotion& base) override;
  std::vector<Vector2> positions() const override;
  std::vector<Vector2> velocities() const override;
  RootReaction root_reaction() const override { return current().reaction; }
  double relative_kinetic_energy() const override;
  double strain_energy() const override;
  double mass() const override { return total_mass_; }
  Vector2 first_moment_of_mass() const override;
  double moment_of_inertia_about_root() const override;
  Vector2 relative_linear_momentum() const override;
  double relative_angular_momentum() const override;
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in) override;

  int n_elements() const { return n_elements_; }
  /// Section rotations theta at the nodes (rad), current state.
  std::vector<double> rotations() const;
  /// Axial force, shear force and bending moment (N, V, M) at the element midpoints, current state.
  std::vector<Vector3> element_stresses() const;
  /// Newton iterations of the last solve (or of the last load increment of solve_static).
  int last_iterations() const { return current().iterations; }
  /// Kelvin-Voigt retardation time (s).
  double retardation_time() const { return retardation_time_; }

 private:
  struct State {
    Vector d, v, a;  ///< free dofs (x, y, theta) of nodes 1..N
    StripLoads loads;
    BaseMotion base;
    RootReaction reaction;
    int iterations = 0;
  };
  /// Where the equations are evaluated and how the unknown d enters each term.
  struct Evaluation {
    const Vector* d = nullptr;
    const Vector* v = nullptr;
    const Vector* a = nullptr;
    double coefficient_a = 0.0;  ///< d(a_eval)/d(d)
    double coefficient_v = 0.0;  ///< d(v_eval)/d(d)
    double coefficient_d = 1.0;  ///< d(d_eval)/d(d)
    BaseMotion base;
    StripLoads loads;
  };
  const State& current() const { return has_trial_ ? trial_ : accepted_; }
  Vector2 position(const Vector& d, int node) const;
  Vector2 velocity(const Vector& v, int node) const;
  double rotation(const Vector& d, int node) const;
  void check_loads(const StripLoads& loads) const;
  /// Nodal external forces (fixed-direction, tip and follower) for all nodes, at positions d.
  std::vector<Vector2> external_forces(const Vector& d, const StripLoads& loads) const;
  /// Residual of the equations; with `jacobian` also its derivative with respect to the unknown.
  void assemble(const Evaluation& eval, Vector& residual, BandMatrix* jacobian) const;
  void finish(State& state) const;
  /// Newton on d (updated in place); `update` maps d to the evaluation. Returns iterations, or -1.
  template <class Update>
  int newton(Vector& d, Update update) const;

  StripConfig config_;
  double first_period_ = 0.0;  ///< of the linearised strip (s)
  int n_elements_ = 0;
  double h_ = 0.0;
  std::vector<double> stations_;
  std::vector<BeamSection> sections_;
  std::vector<double> mass_diagonal_, mass_off_;      ///< consistent node mass matrix (tridiagonal)
  std::vector<double> length_diagonal_, length_off_;  ///< integral of N_a N_b ds (loads)
  std::vector<double> rotary_diagonal_, rotary_off_;  ///< integral of rhoI N_a N_b ds
  double total_mass_ = 0.0;
  double rotary_inertia_ = 0.0;  ///< integral of rhoI ds
  double retardation_time_ = 0.0;
  GeneralizedAlpha alpha_;
  State accepted_, trial_;
  bool has_trial_ = false;
};

}  // namespace bfsi::structure
