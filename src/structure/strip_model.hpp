// The interface every strip model implements, so that the solid side of the coupling does not care
// which model runs (linear modal Euler-Bernoulli, FE modes, geometrically nonlinear beam).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "structure/generalized_alpha.hpp"

namespace bfsi::structure {

// Frames. The strip is planar. Its root frame is fixed to the body at the clamp: origin at the root,
// x along the undeformed strip (pointing away from the body), y transverse in the plane of motion,
// z = x cross y. Every vector below has root-frame components.

/// Rigid motion of the root frame at t_{n+1} (the body's motion seen at the clamp).
struct BaseMotion {
  Vector2 acceleration = Vector2::Zero();  ///< absolute acceleration of the root point (m/s^2)
  /// The part of `acceleration` set by the body's position and rate alone, not by its accelerations:
  /// the centripetal -w^2 c of a root away from the CG and the weight as -g (m/s^2). Generalized-alpha
  /// evaluates it with the positions and velocities, at t_{n+1-alpha_f}, and the rest of
  /// `acceleration` with the accelerations, at t_{n+1-alpha_m}; otherwise it is first order.
  Vector2 state_terms = Vector2::Zero();
  double angular_velocity = 0.0;      ///< rate of the root frame about z (rad/s)
  double angular_acceleration = 0.0;  ///< (rad/s^2)
};

/// External (fluid) loads at t_{n+1}, per unit length, at the model's stations().
struct StripLoads {
  std::vector<double> tangential;  ///< along root-frame x (N/m)
  std::vector<double> normal;      ///< along root-frame y (N/m)
  /// Follower load per unit length along the deformed strip's normal k x t (N/m), at the stations;
  /// empty: none. The linear models apply it along y (its small-rotation direction).
  std::vector<double> pressure = {};
  /// Point force at the free end, root-frame components (N): tests and static checks.
  Vector2 tip_force = Vector2::Zero();
};

/// The force and moment the strip exerts on the body at the clamp, root-frame components; the
/// moment is about the root point (+z). Includes the strip's inertia and the external loads.
struct RootReaction {
  Vector2 force = Vector2::Zero();
  double moment = 0.0;
};

/// A strip model. It keeps an accepted state at t_n; solve() computes the state at t_n + dt and may
/// be called again and again (strong coupling) without changing the accepted state; accept() commits.
/// Loads, base motion and root reaction as checkpoint records, and back.
inline void save(io::CheckpointWriter& out, const StripLoads& loads) {
  out.reals(loads.tangential);
  out.reals(loads.normal);
  out.reals(loads.pressure);
  out.vector2(loads.tip_force);
}
inline void load(io::CheckpointReader& in, StripLoads& loads) {
  loads.tangential = in.reals();
  loads.normal = in.reals();
  loads.pressure = in.reals();
  loads.tip_force = in.vector2();
}
inline void save(io::CheckpointWriter& out, const BaseMotion& base) {
  out.vector2(base.acceleration);
  out.vector2(base.state_terms);
  out.real(base.angular_velocity);
  out.real(base.angular_acceleration);
}
inline void load(io::CheckpointReader& in, BaseMotion& base) {
  base.acceleration = in.vector2();
  base.state_terms = in.vector2();
  base.angular_velocity = in.real();
  base.angular_acceleration = in.real();
}
inline void save(io::CheckpointWriter& out, const RootReaction& reaction) {
  out.vector2(reaction.force);
  out.real(reaction.moment);
}
inline void load(io::CheckpointReader& in, RootReaction& reaction) {
  reaction.force = in.vector2();
  reaction.moment = in.real();
}

class StripModel {
 public:
  virtual ~StripModel() = default;

  virtual std::string name() const = 0;
  /// Arc-length positions from the root (m) where loads are given and the shape is reported.
  virtual const std::vector<double>& stations() const = 0;

  /// Advances from the accepted state at t_n to t_n + dt. Loads and base motion are the values at
  /// t_{n+1}; between t_n and t_{n+1} they vary linearly from the accepted ones.
  virtual void solve(double dt, const StripLoads& loads, const BaseMotion& base) = 0;
  /// Makes the last solve() the accepted state.
  virtual void accept() = 0;
  /// From now on, advances by generalized-alpha with `method` (the flying body's scheme, so that
  /// body and strips integrate as one system): the base motion's accelerations (a0 less its
  /// state_terms, and alpha) enter the inertia at t_{n+1-alpha_m}, like the strip's own acceleration;
  /// the state_terms, the rate Omega, the loads and the internal forces at t_{n+1-alpha_f}.
  virtual void set_time_integration(const GeneralizedAlpha& method) = 0;
  /// Replaces the accepted state by the static equilibrium under `loads` and a steady base motion
  /// (constant acceleration and rate, zero angular acceleration): a deflected start, a trim state.
  virtual void solve_static(const StripLoads& /*loads*/, const BaseMotion& /*base*/) {
    throw core::LogicError(name() + ": solve_static is not implemented");
  }

  /// Deformed positions of the stations in the root frame, after the last solve() (or the accepted
  /// state if none since accept()).
  virtual std::vector<Vector2> positions() const = 0;
  /// Velocities of the stations relative to the root frame.
  virtual std::vector<Vector2> velocities() const = 0;
  /// The reaction on the body of the last solve().
  virtual RootReaction root_reaction() const = 0;

  /// Kinetic energy of the motion relative to the root frame, and elastic strain energy (J).
  virtual double relative_kinetic_energy() const = 0;
  virtual double strain_energy() const = 0;
  /// Total mass (kg) of the strip.
  virtual double mass() const = 0;

  // Mass properties of the deformed strip in the root frame (state of the last solve()), from which
  // the body computes the absolute momentum of body + strip: with r the position and v_rel the
  // velocity relative to the root frame of each point,
  /// S = integral of rhoA r ds (kg m)
  virtual Vector2 first_moment_of_mass() const = 0;
  /// J = integral of rhoA |r|^2 ds (kg m^2), about the root (plus the integral of the sections'
  /// rotary inertia rhoI for a model that keeps it: the nonlinear beam)
  virtual double moment_of_inertia_about_root() const = 0;
  /// p_rel = integral of rhoA v_rel ds (kg m/s)
  virtual Vector2 relative_linear_momentum() const = 0;
  /// h_rel = integral of rhoA (r x v_rel)_z ds (kg m^2/s), about the root (plus that of rhoI
  /// theta' for a model with rotary inertia)
  virtual double relative_angular_momentum() const = 0;

  /// The accepted state (after accept()) as checkpoint records, and back: after load() the model is
  /// where it was at save(), so that its next steps are bitwise those it would have taken. A model
  /// without this support says so when a run writes a checkpoint.
  virtual void save(io::CheckpointWriter& /*out*/) const {
    throw core::LogicError(name() + ": this strip model cannot write a checkpoint (restart)");
  }
  virtual void load(io::CheckpointReader& /*in*/) {
    throw core::LogicError(name() + ": this strip model cannot read a checkpoint (restart)");
  }
};

}  // namespace bfsi::structure
