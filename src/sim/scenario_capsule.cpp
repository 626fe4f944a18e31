// The capsule scenario: a body pitching about its CG in a free stream, with or without a strip,
// coupled to a fluid model through a partitioned coupling scheme (the paper's Fig. 5).
#include "sim/scenario_capsule.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "coupling/coupling_scheme.hpp"
#include "coupling/flying_body_participant.hpp"
#include "fluid/fluid_schema.hpp"
#include "io/files.hpp"
#include "sim/coupled_models.hpp"
#include "sim/responses.hpp"

namespace bfsi::sim {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

using core::cross2;

/// Running sums of the coefficients, for their means over the analysed window.
struct Means {
  double c_a = 0, c_n = 0, c_m = 0, c_a_total = 0, c_n_total = 0, c_m_total = 0, weight = 0;
};

void validate_capsule(const io::Case& config) {
  step_count(config, "simulation.end_time", "simulation.time_step");
  // Builds every model (the mesh too, for the finite-volume fluid) and checks the coupling's data; the
  // finite-volume fluid's initial data would be a whole steady solve, which the run does.
  CoupledModels models(config, config.boolean("capsule.with_strip"));
  if (fluid::fluid_model_kind(config) != fluid::FluidModelKind::fv) models.scheme.initialize(0.0);
}

nlohmann::json run_capsule(const io::Case& config, const io::RunFolder& folder) {
  auto log = core::logger("capsule");
  CoupledModels models(config, config.boolean("capsule.with_strip"));
  RunCheckpoints checkpoints(config, folder, {"history.csv", "strip_shapes.csv", "coupling.csv"});
  const bool append = checkpoints.restarting();  // a restart reads the models' state instead
  if (!append) models.scheme.initialize(0.0);    // the initial data: a steady flow solve for the finite-volume fluid
  body::FlyingBody& flying = models.flying;
  const auto& fluid = models.fluid_model;
  FluidParticipant& fluid_side = models.fluid_side;
  coupling::CouplingScheme& scheme = models.scheme;
  const auto& stations = models.strips.stations;
  scheme.write_statistics(folder.file("coupling.csv"), append);

  const TimeLoop loop(config);
  const double dt = loop.dt, analysis_start = loop.analysis_start;
  const long n_steps = loop.n_steps, output_every = loop.output_every, n_snapshots = loop.n_snapshots;
  const double qs = fluid->dynamic_pressure() * config.real("fluid.body.reference_area");
  const double ql = qs * config.real("fluid.body.reference_length");

  io::CsvWriter history(
      folder.file("history.csv"),
      {"t", "pitch_deg", "pitch_rate_deg_s", "pitch_acceleration_deg_s2", "incidence_deg", "body_force_x",
       "body_force_y", "body_moment", "c_a", "c_n", "c_m", "strip_axial", "strip_normal", "strip_moment_cg",
       "strip_tip_deflection", "coupling_iterations", "angular_momentum", "energy"},
      append);
  io::CsvWriter shapes(folder.file("strip_shapes.csv"), {"t", "station", "x", "y"}, append);

  std::vector<double> times, pitch_deg;
  double max_acceleration = 0.0, max_tip = 0.0;
  double previous_rate = flying.body().state().pitch_rate(), previous_time = 0.0;
  Means means;
  long snapshot_next = 0;
  RunState running;  // what a restart carries over
  running.add(times).add(pitch_deg).add(max_acceleration).add(max_tip).add(previous_rate).add(previous_time);
  running.add(means.c_a).add(means.c_n).add(means.c_m).add(means.c_a_total).add(means.c_n_total).add(means.c_m_total);
  running.add(means.weight).add(snapshot_next);

  const auto record = [&](long step, int iterations) {
    models.write_fields(folder, step, n_steps);
    const auto& state = flying.body().state();
    const fluid::FluidLoads& loads = fluid_side.loads();
    const Vector2 nose(std::cos(state.pitch), std::sin(state.pitch));
    const Vector2 up(-nose.y(), nose.x());
    double axial = 0.0, normal = 0.0, strip_moment = 0.0, tip = 0.0;
    if (flying.n_strips() > 0) {
      const auto reaction = flying.root_reaction_inertial(0);
      const Vector2 arm = flying.root_position(0) - state.position.head<2>();
      axial = -reaction.force.dot(nose);  // aft positive, as the body's C_A
      normal = reaction.force.dot(up);
      strip_moment = reaction.moment + cross2(arm, reaction.force);  // Eq. 19, about the CG
      tip = flying.strip(0).positions().back().y();
      max_tip = std::max(max_tip, std::abs(tip));
    }
    const double t = state.time;
    sim::check_finite(state.pitch, "pitch angle", step, t);
    // The mean angular acceleration over the step, (w_{n+1} - w_n) / dt: the trapezoidal rule's
    // end-point acceleration carries an undamped (-1)^n mode from the initial state, the mean does not.
    const double acceleration = t > previous_time ? (state.pitch_rate() - previous_rate) / (t - previous_time) : 0.0;
    previous_rate = state.pitch_rate();
    previous_time = t;
    max_acceleration = std::max(max_acceleration, std::abs(acceleration));
    times.push_back(t);
    pitch_deg.push_back(state.pitch * kDeg);
    if (t >= analysis_start && qs > 0) {
      means.c_a += loads.c_axial;
      means.c_n += loads.c_normal;
      means.c_m += loads.c_moment;
      const double body_axial = -loads.body_force.dot(nose), body_normal = loads.body_force.dot(up);
      means.c_a_total += (body_axial + axial) / qs;
      means.c_n_total += (body_normal + normal) / qs;
      means.c_m_total += (loads.body_moment + strip_moment) / ql;
      means.weight += 1.0;
    }
    if (step % output_every == 0 || step == n_steps) {
      const auto invariants = flying.invariants();
      history.row({t, state.pitch * kDeg, state.pitch_rate() * kDeg, acceleration * kDeg, loads.incidence * kDeg,
                   loads.body_force.x(), loads.body_force.y(), loads.body_moment, loads.c_axial, loads.c_normal,
                   loads.c_moment, axial, normal, strip_moment, tip, static_cast<double>(iterations),
                   invariants.angular_momentum, invariants.energy()});
    }
    if (flying.n_strips() > 0 && n_snapshots > 0 && step >= snapshot_next) {
      const auto points = flying.station_positions(0);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vector2 r = points[i] - state.position.head<2>();
        shapes.row({t, stations[0][i], r.x(), r.y()});
      }
      snapshot_next += std::max<long>(1, n_steps / n_snapshots);
    }
  };

  const long steps_done = models.advance(
      dt, n_steps, record,
      [&](int iterations) { return fmt::format("pitch {:+.2f} deg, {} it", pitch_deg.back(), iterations); }, "capsule",
      checkpoints, running);

  const Oscillation pitch = analyse_oscillation(times, pitch_deg, analysis_start);
  const double w = std::max(means.weight, 1.0);
  nlohmann::json responses = {
      // The paper's "maximum oscillation angle": the largest peak of the free oscillation from
      // analysis_start on (docs/model.md). The whole-history maximum is mostly the initial angle.
      {"theta_max_deg", pitch.peak_abs},
      {"theta_max_history_deg", pitch.max_abs},
      {"theta_amplitude_deg", pitch.amplitude},
      {"theta_mean_deg", pitch.mean},
      {"theta_final_deg", pitch_deg.back()},
      {"frequency_hz", pitch.frequency},
      {"n_peaks", pitch.n_peaks},
      {"max_angular_acceleration_rad_s2", max_acceleration},
      {"mean_c_a", means.c_a / w},
      {"mean_c_n", means.c_n / w},
      {"mean_c_m", means.c_m / w},
      {"mean_c_a_total", means.c_a_total / w},
      {"mean_c_n_total", means.c_n_total / w},
      {"mean_c_m_total", means.c_m_total / w},
      {"strip_tip_amplitude_m", max_tip},
      {"coupling", scheme.totals()},
      {"remeshing", models.write_remeshings(folder)},
      {"steps", steps_done},
  };
  log->info(
      "peak |pitch| {:.3f} deg from t = {} s (whole history {:.3f} deg), amplitude {:.3f} deg, frequency {:.3f} Hz",
      pitch.peak_abs, core::format_number(analysis_start), pitch.max_abs, pitch.amplitude, pitch.frequency);
  return responses;
}

}  // namespace

void declare_capsule_schema(io::Schema& schema) {
  schema.section("simulation", "The time loop of the capsule scenario.");
  schema.add_real("simulation.end_time", 2.0).positive().unit("s").doc("Simulated time");
  schema.add_real("simulation.time_step", 1e-3).positive().unit("s").doc("Time step");
  schema.add_integer("simulation.output_every", 1).range(1, 1000000).doc("Write every n-th step to history.csv");
  schema.add_real("simulation.analysis_start", 0.0)
      .non_negative()
      .unit("s")
      .doc("Responses (amplitude, frequency, means) from this time on");
  schema.add_integer("simulation.snapshots", 20).range(0, 10000).doc("Strip shapes written to strip_shapes.csv");
  schema.add_integer("simulation.flow_fields", 10)
      .range(0, 100000)
      .doc(
          "fluid.model = \"fv\": flow-field frames (fields/flow_*.vtu, fields/flow.pvd for ParaView) evenly over "
          "the run, from the initial flow to the last step; 0: none");
  schema.section("capsule", "The capsule scenario: a body pitching about its CG, with or without a strip.");
  schema.add_bool("capsule.with_strip", true).doc("Clamp the [strip] to the base of the body");
}

Scenario capsule_scenario() {
  return {"capsule", "A body pitching about its CG in a free stream, with or without a strip", run_capsule,
          validate_capsule, "simulation"};
}

}  // namespace bfsi::sim
