// The fluid side of a body-fluid-structure simulation: a fluid model as a coupling participant.
#include "sim/fluid_participant.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "coupling/flying_body_participant.hpp"

namespace bfsi::sim {
namespace {

const Vector& get(const coupling::DataMap& data, const std::string& key) {
  const auto it = data.find(key);
  if (it == data.end()) throw core::LogicError("coupling data has no '" + key + "'");
  return it->second;
}

}  // namespace

FluidParticipant::FluidParticipant(fluid::FluidModel& model, std::vector<double> widths,
                                   std::vector<std::vector<double>> stations, coupling::DataMap initial_motion)
    : model_(model), widths_(std::move(widths)), stations_(std::move(stations)), initial_(std::move(initial_motion)) {}

void FluidParticipant::kinematics(const coupling::DataMap& motion, fluid::BodyState& body,
                                  std::vector<fluid::StripState>& strips) const {
  using coupling::FlyingBodyParticipant;
  const Vector& m = get(motion, "body_motion");  // x, y, pitch, vx, vy, rate, ...
  body.cg_position = {m[0], m[1]};
  body.pitch = m[2];
  body.cg_velocity = {m[3], m[4]};
  body.pitch_rate = m[5];
  strips.assign(widths_.size(), {});
  for (std::size_t j = 0; j < strips.size(); ++j) {
    strips[j].width = widths_[j];
    strips[j].stations = stations_[j];
    strips[j].positions = FlyingBodyParticipant::unflatten(get(motion, FlyingBodyParticipant::position_name(j)));
    strips[j].velocities = FlyingBodyParticipant::unflatten(get(motion, FlyingBodyParticipant::velocity_name(j)));
  }
}

coupling::DataMap FluidParticipant::evaluate(double time, double dt, const coupling::DataMap& motion) {
  using coupling::FlyingBodyParticipant;
  fluid::BodyState body;
  std::vector<fluid::StripState> strips;
  kinematics(motion, body, strips);
  loads_ = model_.solve(time, dt, body, strips);
  coupling::DataMap out;
  Vector body_load(3);
  body_load << loads_.body_force.x(), loads_.body_force.y(), loads_.body_moment;
  out["body_load"] = body_load;
  for (std::size_t j = 0; j < loads_.strips.size(); ++j) {
    out[FlyingBodyParticipant::load_name(j)] = FlyingBodyParticipant::flatten(loads_.strips[j]);
  }
  return out;
}

coupling::DataMap FluidParticipant::start() {
  return evaluate(time_, 0.0, initial_);
}

coupling::DataMap FluidParticipant::solve(double dt, const coupling::DataMap& inputs) {
  trial_time_ = time_ + dt;
  return evaluate(trial_time_, dt, inputs);
}

void FluidParticipant::save(io::CheckpointWriter& out) const {
  out.tag("fluid " + model_.name());
  fluid::save(out, loads_);
  out.real(time_);
  out.real(trial_time_);
  model_.save(out);
}

void FluidParticipant::load(io::CheckpointReader& in) {
  in.read_tag("fluid " + model_.name());
  fluid::load(in, loads_);
  if (loads_.strips.size() != widths_.size()) {
    in.fail(fmt::format("the checkpoint holds fluid loads on {} strips, this case has {}", loads_.strips.size(),
                        widths_.size()));
  }
  time_ = in.real();
  trial_time_ = in.real();
  fluid::BodyState body;
  std::vector<fluid::StripState> strips;
  kinematics(initial_, body, strips);
  model_.load(in, body, strips);
}

void FluidParticipant::accept() {
  model_.accept();
  time_ = trial_time_;
}

}  // namespace bfsi::sim
