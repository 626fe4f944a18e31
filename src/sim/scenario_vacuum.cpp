// Scenario vacuum: the flying body with its strips and no fluid, started with a pitch rate. The
// history shows the exchange of momentum between body and strips and the conserved totals.
#include <fmt/format.h>

#include <cmath>

#include "body/body_schema.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "io/files.hpp"
#include "sim/geometry_series.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/scenario.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::sim {
namespace {

body::FlyingBody build_flyer(const io::Case& config) {
  const auto& clamps = config.tables("body.clamp");
  const std::size_t n_strips =
      clamps.empty() ? static_cast<std::size_t>(config.integer("vacuum.strips")) : clamps.size();
  std::vector<std::unique_ptr<structure::StripModel>> strips;
  const structure::StripConfig strip_config = structure::strip_config_from_case(config);
  for (std::size_t j = 0; j < n_strips; ++j) strips.push_back(structure::make_strip_model(strip_config));
  return body::flying_body_from_case(config, std::move(strips));
}

void validate_vacuum(const io::Case& config) {
  step_count(config, "vacuum.end_time", "vacuum.time_step");
  build_flyer(config);
}

nlohmann::json run_vacuum(const io::Case& config, const io::RunFolder& folder) {
  auto log = core::logger("vacuum");
  body::FlyingBody flyer = build_flyer(config);
  const bool free_flight = flyer.body().motion() == body::BodyMotion::planar;

  const double dt = config.real("vacuum.time_step");
  const long n_steps = step_count(config, "vacuum.end_time", "vacuum.time_step");
  const long output_every = config.integer("vacuum.output_every");
  RunCheckpoints checkpoints(config, folder, {"history.csv"});
  io::CsvWriter history(
      folder.file("history.csv"),
      {"t", "pitch", "rate", "x", "y", "vx", "vy", "linear_momentum_x", "linear_momentum_y", "angular_momentum",
       "kinetic_energy", "strain_energy", "energy", "tip_deflection", "newton_iterations"},
      checkpoints.restarting());
  const auto write = [&](double t) {
    const body::BodyState& s = flyer.body().state();
    const body::SystemInvariants inv = flyer.invariants();
    const double tip = flyer.n_strips() > 0 ? flyer.strip(0).positions().back().y() : 0.0;
    history.row({t, s.pitch, s.pitch_rate(), s.position.x(), s.position.y(), s.velocity.x(), s.velocity.y(),
                 inv.linear_momentum.x(), inv.linear_momentum.y(), inv.angular_momentum, inv.kinetic_energy,
                 inv.strain_energy, inv.energy(), tip, static_cast<double>(flyer.last_iterations())});
  };
  body::SystemInvariants start = flyer.invariants();
  double drift_linear = 0.0, drift_angular = 0.0, drift_energy = 0.0, max_tip = 0.0, max_pitch = 0.0;
  long newton_total = 0;
  RunState running;  // what a restart carries over, with the body
  running.add(start.linear_momentum.x()).add(start.linear_momentum.y()).add(start.angular_momentum);
  running.add(start.kinetic_energy).add(start.strain_energy).add(start.potential_energy);
  running.add(drift_linear).add(drift_angular).add(drift_energy).add(max_tip).add(max_pitch).add(newton_total);
  GeometrySeries geometry(geometry_output_from_case(config, "vacuum.geometry_frames"), n_steps,
                          folder.root() / "fields");
  const RunCheckpoints::Save save = [&](io::CheckpointWriter& out) {
    flyer.save(out);
    running.save(out);
    geometry.save(out);
  };
  // A restarted run lists the frames of its checkpoint and goes on at an uninterrupted run's cadence.
  const long first_step = checkpoints.restarting() ? checkpoints.restore(n_steps,
                                                                         [&](io::CheckpointReader& in) {
                                                                           flyer.load(in);
                                                                           running.load(in);
                                                                           geometry.load(in);
                                                                         })
                                                   : 0;
  if (first_step > 0) geometry.resume(first_step);
  if (first_step == 0) {
    write(0.0);
    geometry.record(flyer, 0);
  }
  core::Progress progress("vacuum", static_cast<std::size_t>(n_steps));
  long steps_done = n_steps;
  for (long n = first_step + 1; n <= n_steps; ++n) {
    flyer.solve(dt, body::FlyingBodyLoads{});
    flyer.accept();
    const double t = static_cast<double>(n) * dt;
    const body::SystemInvariants inv = flyer.invariants();
    check_finite(flyer.body().state().pitch, "pitch angle", n, t);
    check_finite(inv.energy(), "energy", n, t);
    if (free_flight) {
      drift_linear = std::max(drift_linear, (inv.linear_momentum - start.linear_momentum).norm() /
                                                std::max(start.linear_momentum.norm(), 1e-300));
    }
    drift_angular = std::max(drift_angular, std::abs(inv.angular_momentum - start.angular_momentum) /
                                                std::max(std::abs(start.angular_momentum), 1e-300));
    drift_energy = std::max(drift_energy, std::abs(inv.energy() - start.energy()) / std::max(start.energy(), 1e-300));
    if (flyer.n_strips() > 0) max_tip = std::max(max_tip, std::abs(flyer.strip(0).positions().back().y()));
    max_pitch = std::max(max_pitch, std::abs(flyer.body().state().pitch));
    newton_total += flyer.last_iterations();
    if (n % output_every == 0 || n == n_steps) write(t);
    geometry.record(flyer, n);
    progress.update(static_cast<std::size_t>(n));
    const bool stop = core::interrupt_requested();  // SIGINT / SIGTERM: the step is complete, stop here
    if (stop && n % output_every != 0 && n != n_steps) write(t);
    checkpoints.after_step(n, t, stop || n == n_steps, save);
    if (stop) {
      steps_done = n;
      break;
    }
  }
  progress.finish();
  log->info("momentum drift: angular {:.2e}{}, energy {:.2e} over {} steps", drift_angular,
            free_flight ? fmt::format(", linear {:.2e}", drift_linear) : std::string(), drift_energy, n_steps);
  nlohmann::json responses;
  responses["steps"] = steps_done;
  responses["strips"] = flyer.n_strips();
  responses["angular_momentum_drift"] = drift_angular;
  if (free_flight) responses["linear_momentum_drift"] = drift_linear;
  responses["energy_drift"] = drift_energy;
  responses["max_abs_pitch_rad"] = max_pitch;
  responses["final_pitch_rate"] = flyer.body().state().pitch_rate();
  responses["max_tip_deflection_m"] = max_tip;
  responses["newton_iterations_mean"] =
      steps_done > 0 ? static_cast<double>(newton_total) / static_cast<double>(steps_done) : 0.0;
  return responses;
}

}  // namespace

Scenario vacuum_scenario() {
  return Scenario{"vacuum",
                  "Flying body with strips in vacuum, started with a pitch rate: momentum and energy conservation",
                  run_vacuum, validate_vacuum, "vacuum"};
}

}  // namespace bfsi::sim
