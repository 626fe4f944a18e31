// The models of one coupled run, built from a case.
#include "sim/coupled_models.hpp"

#include <fmt/format.h>

#include "body/body_schema.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "coupling/coupling_schema.hpp"
#include "fluid/fluid_schema.hpp"
#include "fluid/fv/fv_fluid_model.hpp"
#include "io/files.hpp"
#include "sim/scenario.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::sim {

TimeLoop::TimeLoop(const io::Case& config)
    : dt(config.real("simulation.time_step")),
      n_steps(step_count(config, "simulation.end_time", "simulation.time_step")),
      output_every(config.integer("simulation.output_every")),
      analysis_start(config.real("simulation.analysis_start")),
      n_snapshots(config.integer("simulation.snapshots")) {}

CoupledModels::CoupledModels(const io::Case& config, bool with_strip)
    : strips(make_strips(config, with_strip)),
      flying(body::flying_body_from_case(config, std::move(strips.models))),
      fluid_model(fluid::make_fluid_model(config, config.real("body.cg_from_nose"), strips.widths.size())),
      solid_side(flying),
      fluid_side(*fluid_model, strips.widths, strips.stations, solid_side.start()),
      scheme(coupling::settings_from_case(config), fluid_side, solid_side),
      n_fields_(config.integer("simulation.flow_fields")),
      geometry_output_(geometry_output_from_case(config, "simulation.geometry_frames")) {}

CoupledModels::Strips CoupledModels::make_strips(const io::Case& config, bool with_strip) {
  Strips s;
  if (with_strip) {
    s.models.push_back(structure::make_strip_model(structure::strip_config_from_case(config)));
    s.widths.push_back(config.real("strip.width"));
    s.stations.push_back(s.models.back()->stations());
  }
  return s;
}

long CoupledModels::advance(double dt, long n_steps, const std::function<void(long, int)>& record,
                            const std::function<std::string(int)>& status, const std::string& name, long first_step,
                            const AfterStep& after_step) {
  core::Progress progress(name, static_cast<std::size_t>(n_steps));
  if (first_step == 0) record(0, 0);
  long steps_done = first_step;
  for (long step = first_step + 1; step <= n_steps; ++step) {
    const coupling::StepReport report = scheme.advance(dt);
    record(step, report.iterations);
    steps_done = step;
    const bool stop = core::interrupt_requested();  // SIGINT / SIGTERM: the step is complete, stop here
    if (after_step) after_step(step, stop || step == n_steps);
    progress.update(static_cast<std::size_t>(step), status(report.iterations));
    if (stop) break;
  }
  progress.finish();
  return steps_done;
}

long CoupledModels::advance(double dt, long n_steps, const std::function<void(long, int)>& record,
                            const std::function<std::string(int)>& status, const std::string& name,
                            RunCheckpoints& checkpoints, RunState& state) {
  const long first_step = checkpoints.restarting() ? checkpoints.restore(n_steps,
                                                                         [&](io::CheckpointReader& in) {
                                                                           load(in);
                                                                           state.load(in);
                                                                         })
                                                   : 0;
  if (checkpoints.restarting()) restart_step_ = first_step;
  const RunCheckpoints::Save save = [&](io::CheckpointWriter& out) {
    this->save(out);
    state.save(out);
  };
  return advance(dt, n_steps, record, status, name, first_step,
                 [&](long step, bool last) { checkpoints.after_step(step, scheme.time(), last, save); });
}

void CoupledModels::save(io::CheckpointWriter& out) const {
  out.tag("coupled models");
  scheme.save(out);
  // The series of frames as listed so far (those of a continued run that has written none yet: its
  // checkpoint's): a restart lists them and goes on at an uninterrupted run's cadence.
  if (geometry_) {
    geometry_->save(out);
  } else {
    out.tag("geometry frames");
    save_frames(out, restored_body_frames_);
    save_frames(out, restored_strip_frames_);
  }
  out.tag("flow frames");
  save_frames(out, fields_ ? fields_->frames() : restored_flow_frames_);
}

void CoupledModels::load(io::CheckpointReader& in) {
  in.read_tag("coupled models");
  scheme.load(in);
  in.read_tag("geometry frames");
  restored_body_frames_ = load_frames(in);
  restored_strip_frames_ = load_frames(in);
  in.read_tag("flow frames");
  restored_flow_frames_ = load_frames(in);
}

void CoupledModels::write_fields(const io::RunFolder& folder, long step, long n_steps) {
  if (!geometry_) {
    geometry_ = std::make_unique<GeometrySeries>(geometry_output_, n_steps, folder.root() / "fields");
    if (restart_step_ >= 0) geometry_->resume(restored_body_frames_, restored_strip_frames_, restart_step_);
  }
  geometry_->record(flying, step);
  const auto* fv = dynamic_cast<const fluid::fv::FvFluidModel*>(fluid_model.get());
  if (fv == nullptr || n_fields_ <= 0) return;
  // A continued run: its next frame is an uninterrupted run's (the cadence of its own n_steps).
  if (!fields_ && restart_step_ >= 0) next_field_ = next_frame_after(restart_step_, n_steps, n_fields_);
  if (step < next_field_ && step != n_steps) return;
  if (!fields_) {
    fields_ = std::make_unique<FieldSeries>(folder.root() / "fields");
    if (restart_step_ >= 0) fields_->resume(restored_flow_frames_);
  }
  fields_->add(fv->solver(), fmt::format("flow_{:06d}.vtu", step));
  while (next_field_ <= step) next_field_ += std::max<long>(1, n_steps / n_fields_);
}

std::size_t CoupledModels::remesh_count() const {
  const auto* fv = dynamic_cast<const fluid::fv::FvFluidModel*>(fluid_model.get());
  return fv != nullptr ? fv->remeshings().size() : 0;
}

nlohmann::json CoupledModels::write_remeshings(const io::RunFolder& folder) const {
  const auto* fv = dynamic_cast<const fluid::fv::FvFluidModel*>(fluid_model.get());
  if (fv == nullptr) return nullptr;
  const auto& records = fv->remeshings();
  double seconds = 0.0, mass = 0.0, momentum = 0.0, energy = 0.0;
  int bdf1 = 0;
  if (!records.empty()) {
    io::CsvWriter csv(folder.file("remesh.csv"), {"step", "t", "cells_before", "cells_after", "min_volume_ratio",
                                                  "min_scaled_jacobian", "min_scaled_jacobian_after", "mass_error",
                                                  "momentum_error", "energy_error", "kept_history", "seconds"});
    for (const fluid::fv::RemeshRecord& r : records) {
      csv.row({double(r.step), r.time, double(r.transfer.cells_before), double(r.transfer.cells_after),
               r.min_volume_ratio, r.min_scaled_jacobian, r.min_scaled_jacobian_after, r.transfer.mass_error,
               r.transfer.momentum_error, r.transfer.energy_error, r.transfer.kept_history ? 1.0 : 0.0, r.seconds});
      seconds += r.seconds;
      mass = std::max(mass, r.transfer.mass_error);
      momentum = std::max(momentum, r.transfer.momentum_error);
      energy = std::max(energy, r.transfer.energy_error);
      if (!r.transfer.kept_history) ++bdf1;
    }
  }
  if (!records.empty()) {
    core::logger("fv")->info("{} re-meshings in {:.2f} s in all (remesh.csv)", records.size(), seconds);
  }
  // The wall time stays out of the responses (results, compared across runs): remesh.csv has it.
  return {{"count", records.size()},
          {"max_mass_error", mass},
          {"max_momentum_error", momentum},
          {"max_energy_error", energy},
          {"bdf1_restarts", bdf1}};
}

}  // namespace bfsi::sim
