// The fluid side of a body-fluid-structure simulation (the paper's Fig. 5): a fluid model as a
// coupling participant, reading the flying body's motion and writing the loads it feels.
#pragma once

#include <string>
#include <vector>

#include "coupling/participant.hpp"
#include "fluid/fluid_model.hpp"

namespace bfsi::sim {

/// Wraps a fluid::FluidModel with the data names of coupling::FlyingBodyParticipant:
/// reads "body_motion", "strip<j>_position", "strip<j>_velocity"; writes "body_load" and
/// "strip<j>_load" (inertial components, moments about the CG).
class FluidParticipant final : public coupling::Participant {
 public:
  /// `initial_motion` is the flying body's start data, from which start() computes the loads at t0.
  FluidParticipant(fluid::FluidModel& model, std::vector<double> widths, std::vector<std::vector<double>> stations,
                   coupling::DataMap initial_motion);
  std::string name() const override { return "fluid " + model_.name(); }
  coupling::DataMap start() override;
  coupling::DataMap solve(double dt, const coupling::DataMap& inputs) override;
  void accept() override;
  /// The loads of the accepted step, its time and the fluid model's state.
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in) override;
  /// Loads of the last solve (or of start()).
  const fluid::FluidLoads& loads() const { return loads_; }

 private:
  coupling::DataMap evaluate(double time, double dt, const coupling::DataMap& motion);
  /// The fluid model's view of the flying body's data.
  void kinematics(const coupling::DataMap& motion, fluid::BodyState& body,
                  std::vector<fluid::StripState>& strips) const;

  fluid::FluidModel& model_;
  std::vector<double> widths_;
  std::vector<std::vector<double>> stations_;
  coupling::DataMap initial_;
  fluid::FluidLoads loads_;
  double time_ = 0.0;
  double trial_time_ = 0.0;
};

}  // namespace bfsi::sim
