// The flying body (rigid body + strips) as the solid participant of the coupling.
#pragma once

#include <string>

#include "body/flying_body.hpp"
#include "coupling/participant.hpp"

namespace bfsi::coupling {

/// Wraps a body::FlyingBody. All components are inertial (x, y), moments about the CG (+z).
///   reads  "body_load"       [Fx, Fy, Mz]: fluid force and moment on the body
///          "strip<j>_load"   [fx_0, fy_0, fx_1, fy_1, ...]: fluid load per unit length at the
///                            stations of strip j (N/m); a missing datum reads as zero
///   writes "body_motion"     [x, y, pitch, vx, vy, rate, ax, ay, angular acceleration] of the CG
///          "strip<j>_position", "strip<j>_velocity" [x_0, y_0, x_1, y_1, ...] at the stations
class FlyingBodyParticipant : public Participant {
 public:
  explicit FlyingBodyParticipant(body::FlyingBody& body) : body_(body) {}
  std::string name() const override { return "flying body"; }
  DataMap start() override;
  /// Takes the fluid's loads at t0 as the accepted loads of the first step.
  DataMap receive_initial(const DataMap& inputs) override;
  DataMap solve(double dt, const DataMap& inputs) override;
  void accept() override { body_.accept(); }
  void save(io::CheckpointWriter& out) const override { body_.save(out); }
  void load(io::CheckpointReader& in) override { body_.load(in); }

  /// The names of strip j's data.
  static std::string load_name(std::size_t j) { return "strip" + std::to_string(j) + "_load"; }
  static std::string position_name(std::size_t j) { return "strip" + std::to_string(j) + "_position"; }
  static std::string velocity_name(std::size_t j) { return "strip" + std::to_string(j) + "_velocity"; }

  /// Flattens points [x0, y0, x1, y1, ...] and back.
  static Vector flatten(const std::vector<Vector2>& points);
  static std::vector<Vector2> unflatten(const Vector& flat);

 private:
  DataMap outputs() const;
  body::FlyingBodyLoads loads_from(const DataMap& inputs) const;
  body::FlyingBody& body_;
};

}  // namespace bfsi::coupling
