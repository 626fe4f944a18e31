// The linear Euler-Bernoulli strip by modal superposition (Eqs. 9-16), with analytic or FE modes,
// modal damping, loads from the moving root and root reactions that include the strip's inertia.
#pragma once

#include "structure/cantilever_modes.hpp"
#include "structure/modal_step.hpp"
#include "structure/strip_config.hpp"
#include "structure/strip_model.hpp"

namespace bfsi::structure {

/// Settings of the modal time integration.
struct ModalOptions {
  StripIntegrator integrator = StripIntegrator::exact;  ///< exact, generalized_alpha or newmark
  double rho_infinity = 0.9;                            ///< generalized-alpha
  std::vector<double> damping_ratios = {0.0};           ///< per mode; the last applies to the rest
};

/// A linear modal strip. Kinematics: r(s) = (s, w(s)), w = sum W_i eta_i, no axial motion relative
/// to the root. Each mode obeys
///   eta_i'' + 2 zeta_i omega_i eta_i' + (omega_i^2 - Omega^2) eta_i = Q_i - L_i a0_y - M_i alpha,
/// the projection of -rhoA times the transverse absolute acceleration of the root-frame motion
/// (translation, angular acceleration, centripetal -Omega^2 w). Coriolis acts only along x here and the
/// axial direction is rigid, so it enters the reaction, not the modes. Over a step Omega^2 is frozen at
/// its mean for Omega linear in time; everything else is linear, and the exact integrator is exact.
class ModalStrip final : public StripModel {
 public:
  /// With generalized-alpha or Newmark, a solve() with dt below this fraction of the first period
  /// starts a motion: eta and eta' stay and eta'' becomes consistent with the new loads and base
  /// motion (the exact integrator does so by itself).
  static constexpr double kVanishingStep = 1e-6;

  ModalStrip(ModeSet modes, ModalOptions options);

  std::string name() const override;
  const std::vector<double>& stations() const override { return modes_.stations; }
  void solve(double dt, const StripLoads& loads, const BaseMotion& base) override;
  void accept() override;
  void set_time_integration(const GeneralizedAlpha& method) override;
  void solve_static(const StripLoads& loads, const BaseMotion& base) override;
  std::vector<Vector2> positions() const override;
  std::vector<Vector2> velocities() const override;
  RootReaction root_reaction() const override { return current().reaction; }
  double relative_kinetic_energy() const override;
  double strain_energy() const override;
  double mass() const override { return modes_.mass; }
  Vector2 first_moment_of_mass() const override;
  double moment_of_inertia_about_root() const override;
  Vector2 relative_linear_momentum() const override;
  double relative_angular_momentum() const override;
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in) override;

  const ModeSet& modes() const { return modes_; }
  /// Modal coordinates eta, eta', eta'' of the current state (last solve, or accepted).
  const Vector& modal_displacement() const { return current().x; }
  const Vector& modal_velocity() const { return current().v; }
  const Vector& modal_acceleration() const { return current().a; }
  /// Transverse deflection of the tip, w(L), of the current state.
  double tip_deflection() const { return modes_.tip_shape.dot(current().x); }
  /// Sets the accepted modal state (zero loads and base motion at t_n); accelerations follow from
  /// the free equations.
  void set_modal_state(const Vector& displacement, const Vector& velocity);
  /// The generalised forces Q = integral W f ds (+ W(L) F_tip) of external loads (Eq. 14).
  Vector generalized_forces(const StripLoads& loads) const;

 private:
  struct State {
    Vector x, v, a;  ///< modal coordinates and their rates
    Vector q;        ///< modal load without the centripetal term: Q - L a0_y - M alpha
    Vector q_base;   ///< its part from the base accelerations, -L (a0_y - state terms) - M alpha (at t_{n+1-alpha_m})
    double omega_sq = 0;                   ///< Omega^2 at this time
    double omega = 0;                      ///< Omega
    Vector2 load_force = Vector2::Zero();  ///< resultant of the external loads
    double load_moment = 0.0;              ///< their moment about the root
    RootReaction reaction;
  };
  const State& current() const { return has_trial_ ? trial_ : accepted_; }
  void check_loads(const StripLoads& loads) const;
  /// The modal load q = Q - L a0_y - M alpha and Omega of `base` into `state`.
  void set_modal_load(State& state, const StripLoads& loads, const BaseMotion& base) const;
  /// Resultant and moment of the external loads at the state's deflection, and the root reaction.
  void finish(State& state, const StripLoads& loads, const BaseMotion& base) const;

  ModeSet modes_;
  ModalOptions options_;
  Vector damping_;  ///< c_i = 2 zeta_i omega_i
  GeneralizedAlpha alpha_;
  State accepted_, trial_;
  bool has_trial_ = false;
};

}  // namespace bfsi::structure
