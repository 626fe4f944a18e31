// The fsi scenario: a body held at rest with its elastic plate in a channel flow of the finite-volume
// fluid, the FSI benchmarks' set-up (flap behind a square, Huebner et al. 2004; Turek & Hron 2006), or
// the plate alone under its weight (fluid.model = "none": the Turek-Hron CSM tests).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "body/rigid_body.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "fluid/fluid_schema.hpp"
#include "fluid/fv/fv_fluid_model.hpp"
#include "io/files.hpp"
#include "sim/coupled_models.hpp"
#include "sim/responses.hpp"
#include "sim/scenario.hpp"

namespace bfsi::sim {
namespace {

/// The benchmarks' statistics of a periodic signal over its last full cycle: mean (max + min) / 2 and
/// amplitude (max - min) / 2 of the last maximum and the last minimum, frequency 1 / (the time between
/// the last two maxima).
struct Cycle {
  double mean = 0.0, amplitude = 0.0, frequency = 0.0;
  int n_extrema = 0;
};

Cycle last_cycle(const std::vector<double>& t, const std::vector<double>& y, double t_start) {
  Cycle c;
  const std::vector<Extremum> extrema = find_extrema(t, y, t_start);
  c.n_extrema = static_cast<int>(extrema.size());
  const auto last_max = std::find_if(extrema.rbegin(), extrema.rend(), [](const Extremum& e) { return e.maximum; });
  const auto last_min = std::find_if(extrema.rbegin(), extrema.rend(), [](const Extremum& e) { return !e.maximum; });
  if (last_max == extrema.rend() || last_min == extrema.rend()) {
    // No oscillation in the window: its last value as the mean.
    if (!y.empty()) c.mean = y.back();
    return c;
  }
  c.mean = 0.5 * (last_max->value + last_min->value);
  c.amplitude = 0.5 * (last_max->value - last_min->value);
  const auto previous_max =
      std::find_if(std::next(last_max), extrema.rend(), [](const Extremum& e) { return e.maximum; });
  if (previous_max != extrema.rend()) c.frequency = 1.0 / (last_max->time - previous_max->time);
  return c;
}

nlohmann::json to_json(const Cycle& c) {
  return {{"mean", c.mean}, {"amplitude", c.amplitude}, {"frequency_hz", c.frequency}, {"extrema", c.n_extrema}};
}

void check_fsi_case(const io::Case& config) {
  step_count(config, "simulation.end_time", "simulation.time_step");
  const fluid::FluidModelKind fluid = fluid::fluid_model_kind(config);
  if (fluid == fluid::FluidModelKind::quasi_steady) {
    throw core::InputError(config.describe("fluid.model",
                                           "scenario fsi couples its plate to the finite-volume fluid: set "
                                           "fluid.model = \"fv\" (or \"none\": the plate alone, the CSM tests)"));
  }
  if (body::body_motions().parse(config, "body.motion") != body::BodyMotion::fixed) {
    throw core::InputError(
        config.describe("body.motion", "scenario fsi holds the body at rest: set body.motion = \"fixed\""));
  }
}

void validate_fsi(const io::Case& config) {
  check_fsi_case(config);
  CoupledModels models(config, true);  // the mesh, the solver, the strip, the coupling data
}

nlohmann::json run_fsi(const io::Case& config, const io::RunFolder& folder) {
  auto log = core::logger("fsi");
  check_fsi_case(config);
  CoupledModels models(config, true);
  RunCheckpoints checkpoints(config, folder, {"history.csv", "strip_shapes.csv", "coupling.csv"});
  const bool append = checkpoints.restarting();  // a restart reads the models' state instead
  if (!append) models.scheme.initialize(0.0);    // the initial flow: a steady solve on the undeformed plate
  const body::FlyingBody& flying = models.flying;
  const FluidParticipant& fluid_side = models.fluid_side;
  coupling::CouplingScheme& scheme = models.scheme;
  const auto* fv = dynamic_cast<const fluid::fv::FvFluidModel*>(models.fluid_model.get());
  scheme.write_statistics(folder.file("coupling.csv"), append);

  const TimeLoop loop(config);
  const double dt = loop.dt, analysis_start = loop.analysis_start;
  const long n_steps = loop.n_steps, output_every = loop.output_every, n_snapshots = loop.n_snapshots;
  const std::vector<double>& stations = models.strips.stations[0];
  const double width = models.strips.widths[0];

  // The benchmark's frame is the mesh's (stream along +x): the coupling's inertial x is mirrored.
  const auto mesh_frame = [](const Vector2& v) { return Vector2(-v.x(), v.y()); };
  Vector2 tip0 = mesh_frame(flying.station_positions(0).back());

  io::CsvWriter history(folder.file("history.csv"),
                        {"t", "tip_dx", "tip_dy", "body_drag", "body_lift", "plate_drag", "plate_lift", "drag", "lift",
                         "root_force_x", "root_force_y", "root_moment", "coupling_iterations", "inner_iterations",
                         "rbf_centres", "min_volume_ratio", "min_scaled_jacobian", "remeshes"},
                        append);
  io::CsvWriter shapes(folder.file("strip_shapes.csv"), {"t", "station", "x", "y"}, append);
  std::vector<double> times, tip_dx, tip_dy, drag, lift, plate_lift;
  long snapshot_next = 0;
  RunState running;  // what a restart carries over
  running.add(times).add(tip_dx).add(tip_dy).add(drag).add(lift).add(plate_lift).add(snapshot_next);
  running.add(tip0.x()).add(tip0.y());

  const auto record = [&](long step, int iterations) {
    models.write_fields(folder, step, n_steps);
    const double t = flying.body().state().time;
    const fluid::FluidLoads& loads = fluid_side.loads();
    const std::vector<Vector2> points = flying.station_positions(0);
    const Vector2 tip = mesh_frame(points.back()) - tip0;
    // The plate's force per unit depth: its loads per unit length of strip integrated (trapezoidal, exact
    // for the piecewise-linear loads), over the strip's width.
    Vector2 plate = Vector2::Zero();
    if (!loads.strips.empty()) {
      for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
        plate += 0.5 * (stations[i + 1] - stations[i]) * (loads.strips[0][i] + loads.strips[0][i + 1]);
      }
      plate = mesh_frame(plate) / width;
    }
    const Vector2 body = mesh_frame(loads.body_force);
    const structure::RootReaction root = flying.root_reaction_inertial(0);
    check_finite(tip.y(), "plate tip displacement", step, t);
    times.push_back(t);
    tip_dx.push_back(tip.x());
    tip_dy.push_back(tip.y());
    drag.push_back(body.x() + plate.x());
    lift.push_back(body.y() + plate.y());
    plate_lift.push_back(plate.y());
    if (step % output_every == 0 || step == n_steps) {
      const Vector2 root_force = mesh_frame(root.force);
      history.row({t, tip.x(), tip.y(), body.x(), body.y(), plate.x(), plate.y(), drag.back(), lift.back(),
                   root_force.x(), root_force.y(), -root.moment, static_cast<double>(iterations),
                   static_cast<double>(fv != nullptr ? fv->inner_iterations() : 0),
                   static_cast<double>(fv != nullptr ? fv->rbf_report().n_centres : 0),
                   fv != nullptr ? fv->motion_quality().min_volume_ratio : 1.0,
                   fv != nullptr ? fv->motion_quality().min_scaled_jacobian : 1.0,
                   static_cast<double>(models.remesh_count())});
    }
    if (n_snapshots > 0 && step >= snapshot_next) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vector2 r = mesh_frame(points[i]);
        shapes.row({t, stations[i], r.x(), r.y()});
      }
      snapshot_next += std::max<long>(1, n_steps / n_snapshots);
    }
  };

  const long steps_done = models.advance(
      dt, n_steps, record,
      [&](int iterations) {
        return fmt::format("tip dy {:+.3e} m, lift {:+.3e} N/m, {} it", tip_dy.back(), lift.back(), iterations);
      },
      "fsi", checkpoints, running);

  const Cycle dx = last_cycle(times, tip_dx, analysis_start), dy = last_cycle(times, tip_dy, analysis_start);
  const Cycle cd = last_cycle(times, drag, analysis_start), cl = last_cycle(times, lift, analysis_start);
  const Cycle pl = last_cycle(times, plate_lift, analysis_start);
  const Oscillation oscillation = analyse_oscillation(times, tip_dy, analysis_start);
  log->info("tip dy {:.4e} +- {:.4e} m at {:.3f} Hz; lift {:.4e} +- {:.4e} N/m; drag {:.4e} +- {:.4e} N/m", dy.mean,
            dy.amplitude, dy.frequency, cl.mean, cl.amplitude, cd.mean, cd.amplitude);
  return {
      {"tip_dx", to_json(dx)},
      {"tip_dy", to_json(dy)},
      {"drag", to_json(cd)},
      {"lift", to_json(cl)},
      {"plate_lift", to_json(pl)},
      {"tip_dx_final", tip_dx.back()},
      {"tip_dy_final", tip_dy.back()},
      {"drag_final", drag.back()},
      {"lift_final", lift.back()},
      {"tip_dy_max_abs", oscillation.max_abs},
      {"tip_dy_amplitude_mean", oscillation.amplitude},
      {"coupling", scheme.totals()},
      {"remeshing", models.write_remeshings(folder)},
      {"steps", steps_done},
  };
}

}  // namespace

Scenario fsi_scenario() {
  return {"fsi",
          "A body held at rest (body.motion = fixed) with its elastic strip in the finite-volume flow (or alone): "
          "the FSI benchmarks (flap behind a square, Turek-Hron FSI and CSM)",
          run_fsi, validate_fsi, "simulation"};
}

}  // namespace bfsi::sim
