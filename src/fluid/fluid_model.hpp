// The interface of every fluid model (quasi-steady aerodynamics, finite volume), as the coupling
// layer sees it: body and strip kinematics in, loads on the body and the strips out.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/checkpoint.hpp"

namespace bfsi::fluid {

// Frames. Inertial frame: the free stream flows along -X (the body flies along +X), Y up, Z = X x Y.
// Pitch is the angle of the body axis (from the base to the nose) from +X, positive nose-up (+Z).

/// Planar motion of the body, inertial frame.
struct BodyState {
  Vector2 cg_position = Vector2::Zero();
  Vector2 cg_velocity = Vector2::Zero();  ///< velocity of the CG relative to still air, on top of the flight speed
  double pitch = 0.0;                     ///< rad
  double pitch_rate = 0.0;                ///< rad/s
};

/// The shape and motion of one strip, inertial frame.
struct StripState {
  double width = 0.0;               ///< m
  std::vector<double> stations;     ///< arc length from the root (m)
  std::vector<Vector2> positions;   ///< of the stations (m)
  std::vector<Vector2> velocities;  ///< of the stations, relative to still air on top of the flight (m/s)
};

/// Loads of one fluid solve.
struct FluidLoads {
  Vector2 body_force = Vector2::Zero();      ///< on the body alone, inertial frame (N)
  double body_moment = 0.0;                  ///< on the body alone, about the CG, +Z (N m)
  std::vector<std::vector<Vector2>> strips;  ///< per strip, load per unit length at its stations (N/m)
  // Diagnostics of the body alone, body axes: axial (aft positive), normal (up), moment about the CG.
  double incidence = 0.0;  ///< rad
  double c_axial = 0.0;
  double c_normal = 0.0;
  double c_moment = 0.0;
};

/// A fluid model. solve() may be called again and again for the same step (strong coupling);
/// accept() commits the step, for models with a state of their own.
class FluidModel {
 public:
  virtual ~FluidModel() = default;
  virtual std::string name() const = 0;
  virtual FluidLoads solve(double time, double dt, const BodyState& body, const std::vector<StripState>& strips) = 0;
  virtual void accept() = 0;
  /// Flight speed (m/s) and dynamic pressure (Pa) of the free stream.
  virtual double flight_speed() const = 0;
  virtual double dynamic_pressure() const = 0;
  /// The accepted state (after accept()) as checkpoint records, and back in place of the initial
  /// solve: a restart. `initial_body` and `initial_strips` are what the initial solve (dt = 0) was
  /// given, for a model that places itself there first. Nothing for a model without a state of its
  /// own (quasi-steady: the loads are a function of the motion).
  virtual void save(io::CheckpointWriter& /*out*/) const {}
  virtual void load(io::CheckpointReader& /*in*/, const BodyState& /*initial_body*/,
                    const std::vector<StripState>& /*initial_strips*/) {}
};

/// Loads as checkpoint records, and back.
inline void save(io::CheckpointWriter& out, const FluidLoads& loads) {
  out.vector2(loads.body_force);
  out.real(loads.body_moment);
  out.integer(static_cast<std::int64_t>(loads.strips.size()));
  for (const auto& strip : loads.strips) out.vectors2(strip);
  for (double v : {loads.incidence, loads.c_axial, loads.c_normal, loads.c_moment}) out.real(v);
}
inline void load(io::CheckpointReader& in, FluidLoads& loads) {
  loads.body_force = in.vector2();
  loads.body_moment = in.real();
  const std::int64_t n = in.integer();
  if (n < 0 || n > 100000) in.fail("the checkpoint is corrupt (strip loads)");
  loads.strips.assign(static_cast<std::size_t>(n), {});
  for (auto& strip : loads.strips) strip = in.vectors2();
  for (double* v : {&loads.incidence, &loads.c_axial, &loads.c_normal, &loads.c_moment}) *v = in.real();
}

/// Velocity of still air relative to the body's flight, inertial frame: (-V, 0).
inline Vector2 free_stream(double speed) {
  return {-speed, 0.0};
}

}  // namespace bfsi::fluid
