// The flying body: a rigid body with strips clamped to it, advanced together in one implicit step
// (the solid participant of the coupling, the paper's Fig. 5).
#pragma once

#include <memory>
#include <vector>

#include "body/rigid_body.hpp"
#include "structure/strip_model.hpp"

namespace bfsi::body {

/// Where a strip is clamped: a point and a direction of its undeformed axis in body axes.
struct Clamp {
  Vector2 point = Vector2::Zero();  ///< from the CG, body x-y axes (m); the base of a capsule: (-(L_B - L_CG), 0)
  double direction = 3.14159265358979323846;  ///< angle of the strip's x axis from the body's x axis (rad); pi: aft
};

/// Loads on the flying body at one instant (t_{n+1} in solve()).
struct FlyingBodyLoads {
  BodyLoads body;                             ///< fluid force and moment about the CG on the body, inertial
  std::vector<structure::StripLoads> strips;  ///< fluid loads per strip at its stations (may be empty: none)
  /// true: the strips' `tangential` / `normal` are inertial x / y components, turned into each
  /// strip's root frame at the step's own (implicit) attitude; false: root-frame components.
  bool strip_loads_inertial = false;
};

/// Inertial-frame momenta and energy of body + strips.
struct SystemInvariants {
  Vector2 linear_momentum = Vector2::Zero();  ///< kg m/s
  double angular_momentum = 0.0;              ///< about the inertial origin (the fixed CG for pitch), kg m^2/s
  double kinetic_energy = 0.0;                ///< J (body + absolute kinetic energy of the strips)
  double strain_energy = 0.0;                 ///< J
  double potential_energy = 0.0;              ///< gravity, J
  double energy() const { return kinetic_energy + strain_energy + potential_energy; }
};

/// Settings of the implicit body-strip step.
struct FlyingBodySettings {
  double tolerance = 1e-14;  ///< Newton: |residual| <= tolerance * acceleration scale
  int max_iterations = 30;
  /// Spectral radius at infinite frequency of the generalized-alpha step of body and strips, in
  /// [0, 1]: 1 is the non-dissipative trapezoidal rule (alpha_m = alpha_f = 0); below 1 the modes the
  /// step does not resolve (omega dt >> 1) lose the factor rho_infinity per step, the resolved ones
  /// little (the less, the smaller omega dt).
  double rho_infinity = 0.9;
};

/// The generalized-alpha parameters of the flying body's step for `rho_infinity`: Chung-Hulbert's
/// below 1; at 1 Newmark's trapezoidal rule, the same linear scheme as Chung-Hulbert's midpoint form
/// (alpha_m = alpha_f = 1/2) with the equations at t_{n+1}, robust for the nonlinear strip.
structure::GeneralizedAlpha flying_body_scheme(double rho_infinity);

/// A planar rigid body (pitch or 3-DOF) with strips, advanced as one system by generalized-alpha
/// (Chung & Hulbert 1993): body and strips share alpha_m, alpha_f, beta, gamma. One step solves, by
/// Newton's method on the body accelerations a_{n+1} (finite-difference Jacobian, each evaluation one
/// strip solve with the base motion of its clamp), the body equations written as balances of the
/// whole system's momenta (Eqs. 19-20 in impulse form):
///   m_b v_{n+1} = P_n - sum_j P_j(n+1) + h [(1 - gamma) F*_n + gamma F*_{n+1}]
///   I_b w_{n+1} + m_b (x_{n+1} x v_{n+1}) = H_n - sum_j H_j(n+1) + (the same for the moments)
///   (1 - alpha_m) F*_{n+1} + alpha_m F*_n = (1 - alpha_f) F_{n+1} + alpha_f F_n,   F*_0 = F_0,
/// with F the external force and moment (fluid and weight), the body's kinematics from Newmark's
/// relations with beta, gamma, and each strip integrated by the same generalized-alpha with the base
/// accelerations in its inertia at t_{n+1-alpha_m}. For a linear(ised) system these are exactly the
/// generalized-alpha equations of body + strips (docs/coupling.md section 2): unconditionally
/// stable, second order, spectral radius rho_infinity at infinity. The impulse the strip exerts on
/// the body over a step is exactly the change of the strip's momentum less the fluid impulse on it,
/// so body + strips conserve linear and angular momentum to round-off in vacuum, whatever the strip
/// model. A strip's own integrator setting is replaced by the body's scheme.
class FlyingBody {
 public:
  FlyingBody(RigidBody body, std::vector<Clamp> clamps, std::vector<std::unique_ptr<structure::StripModel>> strips,
             FlyingBodySettings settings = {});

  std::size_t n_strips() const { return strips_.size(); }
  const RigidBody& body() const { return body_; }
  const structure::StripModel& strip(std::size_t j) const { return *strips_.at(j); }
  const Clamp& clamp(std::size_t j) const { return clamps_.at(j); }

  /// Sets the loads of the accepted state at t0 (call before the first step if they are not zero).
  void set_accepted_loads(const FlyingBodyLoads& loads);
  /// Advances from the accepted state at t_n to t_n + dt with the loads at t_{n+1}; repeatable.
  void solve(double dt, const FlyingBodyLoads& loads);
  /// Makes the last solve() the accepted state (body and strips).
  void accept();

  /// Time of the trial state.
  double time() const { return body_.state().time; }
  /// The generalized-alpha parameters of the step.
  const structure::GeneralizedAlpha& scheme() const { return scheme_; }
  /// Newton iterations of the last solve() and the final residual (relative).
  int last_iterations() const { return last_iterations_; }
  double last_residual() const { return last_residual_; }

  /// Invariants of the trial state (the accepted one right after accept()).
  SystemInvariants invariants() const;

  /// Inertial position of strip j's root and the angle of its root frame (trial state).
  Vector2 root_position(std::size_t j) const;
  double root_angle(std::size_t j) const;
  /// Inertial positions and absolute velocities of strip j's stations (trial state).
  std::vector<Vector2> station_positions(std::size_t j) const;
  std::vector<Vector2> station_velocities(std::size_t j) const;
  /// The root reaction of strip j on the body (force inertial, moment about the root) of the last solve.
  structure::RootReaction root_reaction_inertial(std::size_t j) const;

  /// The accepted state of body and strips (call after accept()) as checkpoint records, and back: after
  /// load() the next steps are bitwise those the saved body would have taken. load() checks that the
  /// checkpoint has this body's motion and strips (io::CheckpointReader::fail otherwise).
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  struct Kinematics;
  struct Resultants {
    Vector2 force = Vector2::Zero();
    double moment = 0.0;  // about the inertial origin
  };
  Kinematics kinematics_from(const Eigen::VectorXd& accelerations, double dt) const;
  Eigen::VectorXd evaluate(const Eigen::VectorXd& accelerations, double dt, const FlyingBodyLoads& loads);
  Resultants external_resultants(const BodyState& state, const FlyingBodyLoads& loads) const;
  structure::StripLoads root_frame_loads(std::size_t j, const BodyState& state, const FlyingBodyLoads& loads) const;
  SystemInvariants invariants_of(const BodyState& state) const;
  void start_accelerations();
  Vector2 moment_arm(const BodyState& state) const;
  /// Strip j's absolute linear momentum (inertial axes) and angular momentum about the moment origin;
  /// `term_sizes`, if given, is increased by the sizes of the terms summed (linear, angular).
  Vector2 strip_momentum(std::size_t j, const BodyState& state, double* angular_momentum_about_origin,
                         Vector2* term_sizes = nullptr) const;
  /// Where strip j's root is and how it moves in `state` (every function that needs it asks here).
  struct StripRoot {
    Vector2 arm;       ///< c: from the CG to the root, inertial axes
    Matrix2 rotation;  ///< root frame -> inertial axes
    Vector2 position;  ///< the root about the moment origin (moment_arm + c)
    Vector2 velocity;  ///< inertial root velocity v + w k x c
  };
  StripRoot strip_root(std::size_t j, const BodyState& state) const;
  /// The base motion strip j feels in its root frame for CG acceleration `cg_acceleration` and
  /// angular acceleration `alpha`: a_root = a + alpha k x c - w^2 c, less g (a uniform weight acts
  /// as a base acceleration -g, so the strip model never needs its mass distribution for it).
  structure::BaseMotion base_motion(const StripRoot& root, const Vector2& cg_acceleration, double rate,
                                    double alpha) const;

  RigidBody body_;
  std::vector<Clamp> clamps_;
  std::vector<std::unique_ptr<structure::StripModel>> strips_;
  FlyingBodySettings settings_;
  structure::GeneralizedAlpha scheme_;
  int n_unknowns_;
  FlyingBodyLoads loads_n_;
  FlyingBodyLoads loads_trial_;
  Resultants external_n_;
  Resultants filtered_n_;      // F*_n: the external resultants that the accelerations a_n balance
  Resultants filtered_trial_;  // F*_{n+1} of the last evaluate()
  SystemInvariants invariants_n_;
  double velocity_scale_ = 0.0;  // of the last evaluate(): momenta in the balances / body mass
  double rate_scale_ = 0.0;      // angular momenta / body inertia
  double velocity_floor_ = 0.0;  // the sizes of the terms summed in the balances (their round-off)
  double rate_floor_ = 0.0;
  bool fresh_ = true;  // no solve() since the last accept(): the trial state is the accepted one
  int last_iterations_ = 0;
  double last_residual_ = 0.0;
};

/// Piecewise-linear loads per unit length at `stations`, integrated exactly along a piecewise-linear
/// curve through `points`: the total force and its moment about the first point (root) — the
/// quadrature the flying body uses for the fluid impulse on a strip.
structure::RootReaction integrate_strip_loads(const std::vector<double>& stations, const std::vector<Vector2>& points,
                                              const structure::StripLoads& loads);

}  // namespace bfsi::body
