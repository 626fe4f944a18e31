// A rigid body (the flying capsule): pitch about a fixed CG, planar 3-DOF or 6-DOF, integrated
// implicitly (trapezoidal rule in momentum form) so that a step can be repeated from t_n.
#pragma once

#include <Eigen/Geometry>

#include <string>

#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "io/enum_registry.hpp"

namespace bfsi::body {

/// Which degrees of freedom the body has. Planar motion is in the inertial x-y plane, pitch about z.
enum class BodyMotion {
  pitch,    ///< rotation about z through a CG held fixed (the paper's case)
  planar,   ///< x, y of the CG and the pitch angle (3 DOF)
  six_dof,  ///< position and attitude (quaternion), full inertia tensor, Euler's equations
  fixed     ///< held at rest (a support, not a flight): its strips move, it does not (FSI benchmarks)
};

/// "pitch", "planar", "6dof", "fixed".
/// The spellings of body.motion.
const io::EnumRegistry<BodyMotion>& body_motions();
std::string to_string(BodyMotion motion);
/// Inverse of to_string; throws core::InputError naming the allowed values.
BodyMotion parse_body_motion(const std::string& text);
/// Number of degrees of freedom (1, 3, 6, 0).
int n_dofs(BodyMotion motion);

/// Mass and inertia about the CG in body axes (x forward along the body's axis, y up, z = x cross y).
struct MassProperties {
  double mass = 1.0;                      ///< kg
  Matrix3 inertia = Matrix3::Identity();  ///< kg m^2, symmetric positive definite
};

/// Loads on the body at one instant: force and moment about the CG, inertial components.
struct BodyLoads {
  Vector3 force = Vector3::Zero();
  Vector3 moment = Vector3::Zero();
};

/// The kinematic state of the body at one instant. Planar bodies keep their angle in `pitch`
/// (not wrapped) and the matching quaternion in `attitude`.
struct BodyState {
  double time = 0.0;
  Vector3 position = Vector3::Zero();                            ///< of the CG, inertial (m)
  Vector3 velocity = Vector3::Zero();                            ///< of the CG, inertial (m/s)
  Vector3 acceleration = Vector3::Zero();                        ///< of the CG, inertial (m/s^2)
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body to inertial
  Vector3 angular_velocity = Vector3::Zero();                    ///< body axes (rad/s)
  Vector3 angular_acceleration = Vector3::Zero();                ///< body axes (rad/s^2)
  double pitch = 0.0;  ///< angle of the body's x axis from the inertial x axis about z (rad), planar motions

  /// Rotation matrix body -> inertial.
  Matrix3 rotation() const { return attitude.toRotationMatrix(); }
  /// Rate about z (rad/s): the pitch rate of a planar body.
  double pitch_rate() const { return angular_velocity.z(); }
};

/// A rigid body advanced by the trapezoidal rule written for momenta:
///   m (v1 - v0) = dt/2 (F0 + F1) + m g dt,          x1 = x0 + dt/2 (v0 + v1)
///   L1 - L0 = dt/2 (M0 + M1)   (L = R I w, inertial angular momentum about the CG)
/// with the attitude advanced by the rotation of the midpoint angular velocity (6-DOF), or
/// theta1 = theta0 + dt/2 (w0 + w1) (planar). Linear and angular momentum change by exactly the
/// trapezoidal impulse; with no load they are conserved to round-off.
class RigidBody {
 public:
  RigidBody(BodyMotion motion, MassProperties properties, BodyState initial, Vector3 gravity = Vector3::Zero());

  BodyMotion motion() const { return motion_; }
  const MassProperties& properties() const { return properties_; }
  const Vector3& gravity() const { return gravity_; }

  /// Sets the loads of the accepted state (at t_n): the first step's loads at t0.
  void set_accepted_loads(const BodyLoads& loads);
  const BodyLoads& accepted_loads() const { return loads_n_; }

  /// Advances from the accepted state at t_n to t_n + dt with the loads at t_{n+1} (linear over the
  /// step). May be called again and again; the accepted state does not change.
  void solve(double dt, const BodyLoads& loads);
  /// Makes the last solve() the accepted state.
  void accept();
  /// Replaces the accelerations of the accepted state (FlyingBody: the consistent start with strips).
  void set_accepted_accelerations(const Vector3& linear, const Vector3& angular);
  /// Replaces the trial state (used by FlyingBody, which integrates the body with its strips).
  void set_trial(const BodyState& state, const BodyLoads& loads);

  /// The state of the last solve() (the accepted one if none since accept()).
  const BodyState& state() const { return trial_; }
  const BodyState& accepted_state() const { return accepted_; }

  /// Linear momentum m v (kg m/s), angular momentum about the inertial origin (kg m^2/s), kinetic
  /// energy and gravity potential energy (-m g . x) of the trial state.
  Vector3 linear_momentum() const;
  Vector3 angular_momentum() const;
  double kinetic_energy() const;
  double potential_energy() const;

  /// The accepted and trial states and loads as checkpoint records, and back (a restart).
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  BodyMotion motion_;
  MassProperties properties_;
  Matrix3 inverse_inertia_;
  Vector3 gravity_;
  BodyState accepted_;
  BodyState trial_;
  BodyLoads loads_n_;
  BodyLoads loads_trial_;
};

/// A body state and loads as checkpoint records, and back.
void save(io::CheckpointWriter& out, const BodyState& state);
void load(io::CheckpointReader& in, BodyState& state);
void save(io::CheckpointWriter& out, const BodyLoads& loads);
void load(io::CheckpointReader& in, BodyLoads& loads);

/// Quaternion of a rotation about z by `angle` (planar attitude).
Eigen::Quaterniond planar_attitude(double angle);
/// Attitude from Z-Y-X Euler angles (yaw, pitch, roll), rad.
Eigen::Quaterniond attitude_from_euler(double yaw, double pitch, double roll);
/// exp of a rotation vector (axis * angle) as a unit quaternion.
Eigen::Quaterniond rotation_vector_to_quaternion(const Vector3& rotation);

}  // namespace bfsi::body
