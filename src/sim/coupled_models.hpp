// The models of one coupled run (the paper's Fig. 5), built from a case: the flying body with its
// strips as the solid participant, a fluid model as the other, and the coupling scheme between them.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "body/flying_body.hpp"
#include "coupling/coupling_scheme.hpp"
#include "coupling/flying_body_participant.hpp"
#include "fluid/fluid_model.hpp"
#include "io/run_folder.hpp"
#include "io/schema.hpp"
#include "sim/field_series.hpp"
#include "sim/fluid_participant.hpp"
#include "sim/geometry_series.hpp"
#include "sim/run_checkpoint.hpp"
#include "structure/strip_model.hpp"

namespace bfsi::sim {

/// The [simulation] keys of a coupled time loop.
struct TimeLoop {
  explicit TimeLoop(const io::Case& config);
  double dt = 0.0;
  long n_steps = 0;
  long output_every = 1;
  double analysis_start = 0.0;
  long n_snapshots = 0;
};

/// Every input error of the case is thrown by the constructor, before anything is written. The
/// scheme is not initialised (for the finite-volume fluid that is a whole steady solve).
struct CoupledModels {
  /// With `with_strip`, the [strip] is clamped to the body (one strip).
  CoupledModels(const io::Case& config, bool with_strip);

  struct Strips {
    std::vector<std::unique_ptr<structure::StripModel>> models;
    std::vector<double> widths;
    std::vector<std::vector<double>> stations;
  };
  static Strips make_strips(const io::Case& config, bool with_strip);

  /// Called after each step's record(): the step, and whether the loop stops after it (the last
  /// step or an interruption). The scenario's checkpoints.
  using AfterStep = std::function<void(long step, bool last)>;

  /// The time loop: record(0, 0), then n_steps coupled steps of dt, each followed by
  /// record(step, coupling iterations), after_step and a progress line `name` with status(coupling
  /// iterations); stops after a whole step on SIGINT / SIGTERM. From `first_step` > 0 (a restart) it
  /// goes on after that step, without record(0, 0). Returns the steps done (in all).
  long advance(double dt, long n_steps, const std::function<void(long, int)>& record,
               const std::function<std::string(int)>& status, const std::string& name, long first_step = 0,
               const AfterStep& after_step = {});

  /// The same with checkpoints: on a restart (checkpoints.restarting(); the scheme not initialised) the
  /// models and the scenario's running responses `state` are read from the checkpoint and the loop goes
  /// on after its step; checkpoints are written when due, at the last step and at an interruption.
  long advance(double dt, long n_steps, const std::function<void(long, int)>& record,
               const std::function<std::string(int)>& status, const std::string& name, RunCheckpoints& checkpoints,
               RunState& state);

  /// The state of every model and of the coupling (after a step) as checkpoint records, and back in
  /// place of scheme.initialize(): a restart.
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

  /// The finite-volume fluid's re-meshings: remesh.csv in `folder` (one line each) and their totals
  /// for the summary (count, worst conservation errors, BDF1 restarts; the wall time is in the csv and
  /// the log); nothing for other fluids.
  nlohmann::json write_remeshings(const io::RunFolder& folder) const;
  /// Re-meshings so far (0 for other fluids).
  std::size_t remesh_count() const;
  /// The frames due at `step` of `n_steps`, each series evenly over the run, the first at step 0 and the
  /// last at the last step: the finite-volume fluid's flow fields (simulation.flow_fields frames,
  /// fields/flow_NNNNNN.vtu with fields/flow.pvd; nothing for other fluids), and the body's outline and
  /// its strips (simulation.geometry_frames frames, fields/body_*.vtu, fields/strip_*.vtu with their
  /// .pvd: GeometrySeries), for ParaView.
  void write_fields(const io::RunFolder& folder, long step, long n_steps);

  Strips strips;  ///< widths and stations; the models move into `flying`
  body::FlyingBody flying;
  std::unique_ptr<fluid::FluidModel> fluid_model;
  coupling::FlyingBodyParticipant solid_side;
  FluidParticipant fluid_side;
  coupling::CouplingScheme scheme;

 private:
  long n_fields_ = 0;
  long next_field_ = 0;
  long restart_step_ = -1;  ///< a continued run: the step of its checkpoint
  SeriesFrames restored_body_frames_, restored_strip_frames_, restored_flow_frames_;  ///< its frames
  std::unique_ptr<FieldSeries> fields_;
  GeometryOutput geometry_output_;
  std::unique_ptr<GeometrySeries> geometry_;
};

}  // namespace bfsi::sim
