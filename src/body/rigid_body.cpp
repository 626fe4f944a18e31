// A rigid body integrated by the trapezoidal rule in momentum form (pitch, planar, 6-DOF).
#include "body/rigid_body.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::body {

const io::EnumRegistry<BodyMotion>& body_motions() {
  static const io::EnumRegistry<BodyMotion> registry(
      "body.motion", {{BodyMotion::pitch, "pitch", "pitch about a fixed CG"},
                      {BodyMotion::planar, "planar", "x, y and pitch"},
                      {BodyMotion::six_dof, "6dof", "quaternion attitude"},
                      {BodyMotion::fixed, "fixed", "held at rest, its strips free (the FSI benchmarks)"}});
  return registry;
}

std::string to_string(BodyMotion motion) {
  return body_motions().name(motion);
}

BodyMotion parse_body_motion(const std::string& text) {
  return body_motions().parse(text);
}

int n_dofs(BodyMotion motion) {
  switch (motion) {
    case BodyMotion::pitch:
      return 1;
    case BodyMotion::planar:
      return 3;
    case BodyMotion::six_dof:
      return 6;
    case BodyMotion::fixed:
      return 0;
  }
  return 0;
}

Eigen::Quaterniond planar_attitude(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vector3::UnitZ()));
}

Eigen::Quaterniond attitude_from_euler(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
                            Eigen::AngleAxisd(roll, Vector3::UnitX()));
}

Eigen::Quaterniond rotation_vector_to_quaternion(const Vector3& rotation) {
  const double angle = rotation.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle));
}

namespace {

// Keeps only the components a motion has: planar bodies move in x-y and turn about z.
BodyState restrict_to_motion(BodyState state, BodyMotion motion) {
  if (motion == BodyMotion::six_dof) {
    state.attitude.normalize();
    return state;
  }
  state.position.z() = 0.0;
  state.velocity.z() = 0.0;
  state.acceleration.z() = 0.0;
  state.angular_velocity.head<2>().setZero();
  state.angular_acceleration.head<2>().setZero();
  state.attitude = planar_attitude(state.pitch);
  if (motion == BodyMotion::pitch || motion == BodyMotion::fixed) {
    state.velocity.setZero();
    state.acceleration.setZero();
  }
  if (motion == BodyMotion::fixed) {
    state.angular_velocity.setZero();
    state.angular_acceleration.setZero();
  }
  return state;
}

}  // namespace

RigidBody::RigidBody(BodyMotion motion, MassProperties properties, BodyState initial, Vector3 gravity)
    : motion_(motion), properties_(std::move(properties)), gravity_(std::move(gravity)) {
  BFSI_REQUIRE(properties_.mass > 0.0,
               core::InputError(fmt::format("body mass {} kg: must be > 0", core::format_number(properties_.mass))));
  const Matrix3& inertia = properties_.inertia;
  BFSI_REQUIRE((inertia - inertia.transpose()).norm() <= 1e-12 * inertia.norm(),
               core::InputError("body inertia tensor: must be symmetric"));
  Eigen::SelfAdjointEigenSolver<Matrix3> eigen(inertia);
  const double smallest = motion_ == BodyMotion::six_dof ? eigen.eigenvalues().minCoeff() : inertia(2, 2);
  BFSI_REQUIRE(smallest > 0.0, core::InputError(fmt::format("body inertia: must be positive definite (smallest "
                                                            "principal moment {} kg m^2)",
                                                            core::format_number(smallest))));
  inverse_inertia_ = inertia.inverse();
  if (motion_ != BodyMotion::six_dof) gravity_.z() = 0.0;
  if (motion_ == BodyMotion::pitch) gravity_.setZero();  // the pivot at the CG carries the weight
  accepted_ = restrict_to_motion(initial, motion_);
  // A fixed body keeps the gravity for its strips: its support carries its own weight.
  accepted_.acceleration = motion_ == BodyMotion::pitch || motion_ == BodyMotion::fixed ? Vector3::Zero() : gravity_;
  accepted_.angular_acceleration.setZero();
  if (motion_ == BodyMotion::six_dof) {
    const Vector3& w = accepted_.angular_velocity;
    accepted_.angular_acceleration = inverse_inertia_ * (-w.cross(inertia * w));
  }
  trial_ = accepted_;
}

void RigidBody::set_accepted_loads(const BodyLoads& loads) {
  loads_n_ = loads;
  if (motion_ != BodyMotion::six_dof) {
    loads_n_.force.z() = 0.0;
    loads_n_.moment.head<2>().setZero();
  }
  const Matrix3 rotation = accepted_.rotation();
  const Vector3& w = accepted_.angular_velocity;
  if (motion_ != BodyMotion::pitch) accepted_.acceleration = loads_n_.force / properties_.mass + gravity_;
  accepted_.angular_acceleration =
      inverse_inertia_ * (rotation.transpose() * loads_n_.moment - w.cross(properties_.inertia * w));
  if (motion_ != BodyMotion::six_dof) accepted_.angular_acceleration.head<2>().setZero();
  accepted_ = restrict_to_motion(accepted_, motion_);  // a fixed body stays at rest
  trial_ = accepted_;
  loads_trial_ = loads_n_;
}

void RigidBody::solve(double dt, const BodyLoads& loads_in) {
  BFSI_REQUIRE(dt > 0.0, core::LogicError("RigidBody::solve: dt must be > 0"));
  BodyLoads loads = loads_in;
  if (motion_ != BodyMotion::six_dof) {
    loads.force.z() = 0.0;
    loads.moment.head<2>().setZero();
  }
  const BodyState& s0 = accepted_;
  BodyState s1 = s0;
  s1.time = s0.time + dt;
  if (motion_ == BodyMotion::fixed) {
    trial_ = s1;
    loads_trial_ = loads;
    return;
  }
  const double mass = properties_.mass;
  const Matrix3& inertia = properties_.inertia;
  if (motion_ != BodyMotion::pitch) {
    // m (v1 - v0) = dt/2 (F0 + F1) + m g dt; x1 = x0 + dt/2 (v0 + v1)
    s1.velocity = s0.velocity + 0.5 * dt * (loads_n_.force + loads.force) / mass + dt * gravity_;
    s1.position = s0.position + 0.5 * dt * (s0.velocity + s1.velocity);
    s1.acceleration = loads.force / mass + gravity_;
  }
  if (motion_ != BodyMotion::six_dof) {
    // I (w1 - w0) = dt/2 (M0 + M1); theta1 = theta0 + dt/2 (w0 + w1)
    const double rate = s0.angular_velocity.z() + 0.5 * dt * (loads_n_.moment.z() + loads.moment.z()) / inertia(2, 2);
    s1.angular_velocity = Vector3(0.0, 0.0, rate);
    s1.pitch = s0.pitch + 0.5 * dt * (s0.angular_velocity.z() + rate);
    s1.angular_acceleration = Vector3(0.0, 0.0, loads.moment.z() / inertia(2, 2));
    s1.attitude = planar_attitude(s1.pitch);
  } else {
    // Inertial angular momentum L = R I w: L1 = L0 + dt/2 (M0 + M1). The attitude turns by the body
    // rate at the midpoint, w_m = I^-1 R(q_m)^T (L0 + L1)/2 with q_m = q0 exp(dt/2 w_m) (implicit,
    // solved by fixed-point iteration); q1 = q0 exp(dt w_m). Symmetric in time: second order.
    const Vector3 momentum0 = s0.rotation() * (inertia * s0.angular_velocity);
    const Vector3 momentum1 = momentum0 + 0.5 * dt * (loads_n_.moment + loads.moment);
    const Vector3 momentum_mid = 0.5 * (momentum0 + momentum1);
    Vector3 rate_mid = s0.angular_velocity;
    bool converged = false;
    for (int iteration = 0; iteration < 200 && !converged; ++iteration) {
      const Eigen::Quaterniond q_mid = s0.attitude * rotation_vector_to_quaternion(0.5 * dt * rate_mid);
      const Vector3 next = inverse_inertia_ * (q_mid.toRotationMatrix().transpose() * momentum_mid);
      converged = (next - rate_mid).norm() <= 1e-15 * std::max(next.norm(), 1e-300);
      rate_mid = next;
    }
    BFSI_REQUIRE(converged, core::RuntimeError(fmt::format(
                                "6-DOF attitude update did not converge at t = {} s with dt = {} s and |w| = {} rad/s: "
                                "reduce the time step so that dt |w| << 1",
                                core::format_number(s0.time), core::format_number(dt),
                                core::format_number(s0.angular_velocity.norm()))));
    s1.attitude = (s0.attitude * rotation_vector_to_quaternion(dt * rate_mid)).normalized();
    const Matrix3 rotation1 = s1.attitude.toRotationMatrix();
    s1.angular_velocity = inverse_inertia_ * (rotation1.transpose() * momentum1);
    const Vector3& w = s1.angular_velocity;
    // Euler's equations at t_{n+1}: I dw/dt + w x I w = R^T M
    s1.angular_acceleration = inverse_inertia_ * (rotation1.transpose() * loads.moment - w.cross(inertia * w));
  }
  trial_ = s1;
  loads_trial_ = loads;
}

void RigidBody::set_trial(const BodyState& state, const BodyLoads& loads) {
  trial_ = restrict_to_motion(state, motion_);
  loads_trial_ = loads;
}

void RigidBody::set_accepted_accelerations(const Vector3& linear, const Vector3& angular) {
  accepted_.acceleration = motion_ == BodyMotion::pitch ? Vector3::Zero() : linear;
  accepted_.angular_acceleration = angular;
  accepted_ = restrict_to_motion(accepted_, motion_);
  trial_ = accepted_;
}

void RigidBody::accept() {
  accepted_ = trial_;
  loads_n_ = loads_trial_;
}

void save(io::CheckpointWriter& out, const BodyState& state) {
  out.real(state.time);
  out.vector3(state.position);
  out.vector3(state.velocity);
  out.vector3(state.acceleration);
  out.real(state.attitude.w());
  out.vector3(state.attitude.vec());
  out.vector3(state.angular_velocity);
  out.vector3(state.angular_acceleration);
  out.real(state.pitch);
}

void load(io::CheckpointReader& in, BodyState& state) {
  state.time = in.real();
  state.position = in.vector3();
  state.velocity = in.vector3();
  state.acceleration = in.vector3();
  const double w = in.real();
  const Vector3 v = in.vector3();
  state.attitude = Eigen::Quaterniond(w, v.x(), v.y(), v.z());
  state.angular_velocity = in.vector3();
  state.angular_acceleration = in.vector3();
  state.pitch = in.real();
}

void save(io::CheckpointWriter& out, const BodyLoads& loads) {
  out.vector3(loads.force);
  out.vector3(loads.moment);
}

void load(io::CheckpointReader& in, BodyLoads& loads) {
  loads.force = in.vector3();
  loads.moment = in.vector3();
}

void RigidBody::save(io::CheckpointWriter& out) const {
  out.tag("rigid body");
  out.text(to_string(motion_));
  body::save(out, accepted_);
  body::save(out, trial_);
  body::save(out, loads_n_);
  body::save(out, loads_trial_);
}

void RigidBody::load(io::CheckpointReader& in) {
  in.read_tag("rigid body");
  if (const std::string motion = in.text(); motion != to_string(motion_)) {
    in.fail(fmt::format("the checkpoint's body moves as '{}', this case's as '{}'", motion, to_string(motion_)));
  }
  body::load(in, accepted_);
  body::load(in, trial_);
  body::load(in, loads_n_);
  body::load(in, loads_trial_);
}

Vector3 RigidBody::linear_momentum() const {
  return properties_.mass * trial_.velocity;
}

Vector3 RigidBody::angular_momentum() const {
  return trial_.rotation() * (properties_.inertia * trial_.angular_velocity) +
         properties_.mass * trial_.position.cross(trial_.velocity);
}

double RigidBody::kinetic_energy() const {
  const Vector3& w = trial_.angular_velocity;
  return 0.5 * properties_.mass * trial_.velocity.squaredNorm() + 0.5 * w.dot(properties_.inertia * w);
}

double RigidBody::potential_energy() const {
  return -properties_.mass * gravity_.dot(trial_.position);
}

}  // namespace bfsi::body
