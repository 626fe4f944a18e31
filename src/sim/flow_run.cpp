// The run loop of `bfsi flow`: history, progress, fields, wall table, summary, checkpoints, restart.
#include "sim/flow_run.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/strings.hpp"
#include "fluid/fv/probes.hpp"
#include "fluid/fv/solver.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/files.hpp"
#include "sim/field_series.hpp"
#include "sim/flow_statistics.hpp"

namespace bfsi::sim {

namespace {

namespace fv = fluid::fv;

constexpr const char* kCheckpoint = "checkpoint.bin";

void write_wall_table(const fv::Solver& solver, const std::filesystem::path& file) {
  const auto& m = solver.mesh();
  const auto& w = solver.freestream();
  const double q = 0.5 * w[0] * fv::velocity(w).squaredNorm();
  // Turbulent runs add the skin friction C_f = tau_w . e_inf / q_inf and y+ = rho u_tau y_1 / mu of the
  // first cell (y_1 its centre's distance from the face, u_tau = sqrt(|tau_w| / rho)).
  const bool turbulent = solver.settings().turbulence.enabled();
  std::vector<std::string> columns{"patch_index", "x", "y", "z", "area", "nx", "ny", "nz", "fx", "fy", "fz", "cp"};
  if (turbulent) columns.insert(columns.end(), {"cf", "y_plus"});
  // k-epsilon adds its wall function's y* = rho C_mu^(1/4) k^(1/2) y_1 / mu (log law above 11.53).
  const fv::TurbulenceTransport* turbulence = solver.discretisation().turbulence();
  const bool wall_functions = turbulent && solver.settings().turbulence.model == fv::TurbulenceModel::k_epsilon;
  if (wall_functions) columns.emplace_back("y_star");
  io::CsvWriter out(file, columns);
  const Vector3 direction = solver.settings().freestream.direction();
  for (const auto& l : solver.loads()) {
    const mesh::Patch& patch = m.patch(l.patch);
    const auto forces = solver.face_forces(l.patch);
    const double index = static_cast<double>(&patch - m.patches().data());
    for (mesh::Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Vector3& x = m.face_centre(f);
      const double a = m.face_area_magnitude(f);
      const Vector3 n = m.face_area(f) / a;  // out of the fluid, into the body
      const Vector3& force = forces[static_cast<std::size_t>(f - patch.first_face)];
      if (!turbulent) {
        out.row({index, x.x(), x.y(), x.z(), a, n.x(), n.y(), n.z(), force.x(), force.y(), force.z(),
                 force.dot(n) / (a * q)});
        continue;
      }
      // The wall shear stress of the fluid on the wall: the viscous part of the traction.
      const Vector3 shear =
          solver.discretisation().residual().viscous_force[static_cast<std::size_t>(f - m.n_interior_faces())] / a;
      const mesh::Index c = m.owner(f);
      const fv::Primitive wc = solver.primitive(c);
      const double mu = fv::viscosity(fv::temperature(wc, solver.settings().gas), solver.settings().gas);
      const double y1 = std::abs((m.cell_centre(c) - x).dot(n));
      const double y_plus = wc[0] * std::sqrt(shear.norm() / wc[0]) * y1 / mu;
      std::vector<double> row{index,
                              x.x(),
                              x.y(),
                              x.z(),
                              a,
                              n.x(),
                              n.y(),
                              n.z(),
                              force.x(),
                              force.y(),
                              force.z(),
                              force.dot(n) / (a * q),
                              shear.dot(direction) / q,
                              y_plus};
      if (wall_functions) row.push_back(turbulence->wall_y_star(f));
      out.row(row);
    }
  }
}

/// The periodic figures of an unsteady run over fluid.fv.output.analysis_start to its end (0: its
/// second half), from the run's histories (a continued run's included).
nlohmann::json periodic_json(const io::Case& config, const io::RunFolder& folder, const fv::Solver& solver) {
  double start = config.real("fluid.fv.output.analysis_start");
  if (start == 0.0) start = 0.5 * solver.time();
  const double speed = fv::velocity(solver.freestream()).norm();
  const PeriodicFlowFigures f = analyse_periodic_flow(folder.file("history.csv"), folder.file("probes.csv"), start,
                                                      solver.settings().reference_length, speed);
  if (f.window_end <= f.window_start) {
    return {{"empty", fmt::format("fewer than three steps after t = {} s (fluid.fv.output.analysis_start)", start)}};
  }
  nlohmann::json j = {{"window", {f.window_start, f.window_end}},
                      {"cl_max", f.cl_max},
                      {"cl_min", f.cl_min},
                      {"cl_mean", f.cl_mean},
                      {"cl_amplitude", f.cl_amplitude},
                      {"cd_max", f.cd_max},
                      {"cd_min", f.cd_min},
                      {"cd_mean", f.cd_mean},
                      {"frequency", f.frequency},
                      {"strouhal", f.strouhal},
                      {"periods", f.periods}};
  if (!f.half_period_pressures.empty()) {
    j["half_period_after_cl_max"] = {{"time", f.half_period_time}, {"probe_pressures", f.half_period_pressures}};
  }
  return j;
}

/// The probe points of fluid.fv.output.probes and probe_line.
std::vector<Vector3> probe_points(const io::Case& config) {
  std::vector<Vector3> points;
  const auto& flat = config.reals("fluid.fv.output.probes");
  if (flat.size() % 3 != 0) {
    throw core::InputError(config.describe("fluid.fv.output.probes", "needs three numbers (x, y, z) per point"));
  }
  for (std::size_t k = 0; k + 2 < flat.size(); k += 3) points.emplace_back(flat[k], flat[k + 1], flat[k + 2]);
  const auto& line = config.reals("fluid.fv.output.probe_line");
  if (!line.empty()) {
    if (line.size() != 7 || line[6] < 2 || line[6] != std::floor(line[6])) {
      throw core::InputError(
          config.describe("fluid.fv.output.probe_line", "needs x0, y0, z0, x1, y1, z1 and a whole n >= 2"));
    }
    const Vector3 a(line[0], line[1], line[2]), b(line[3], line[4], line[5]);
    const int n = static_cast<int>(line[6]);
    for (int k = 0; k < n; ++k) points.push_back(a + (b - a) * (static_cast<double>(k) / (n - 1)));
  }
  return points;
}

nlohmann::json probe_json(const fv::Probes& probes, const fv::Solver& solver) {
  nlohmann::json out = nlohmann::json::array();
  const auto values = probes.sample(solver);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const Vector3& x = probes.points()[k];
    const auto& w = values[k];
    out.push_back({{"x", {x.x(), x.y(), x.z()}}, {"rho", w[0]}, {"u", {w[1], w[2], w[3]}}, {"p", w[4]}});
  }
  return out;
}

/// Iterations of the steady run that a continued run starts after (from the earlier summary).
int previous_iterations(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / "summary.json";
  if (!std::filesystem::exists(file)) return 0;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("iterations") ? j["iterations"].get<int>() + 1 : 0;
}

}  // namespace

void check_flow_case(const io::Case& config, const mesh::Mesh& mesh) {
  const fv::Settings settings = fv::settings_from_case(config);
  const fv::BoundaryTable table(mesh, settings, settings.freestream.primitive(settings.gas));
  for (const std::string& patch : fv::load_patch_names(settings)) (void)mesh.patch(patch);
  (void)probe_points(config);
}

int run_flow(const io::Case& config, const mesh::Mesh& m, const io::RunFolder& folder, const FlowRunOptions& options) {
  const fv::Settings settings = fv::settings_from_case(config);
  auto log = core::logger("fv");
  const auto start = std::chrono::steady_clock::now();
  const bool restart = !options.restart.empty();
  const std::filesystem::path checkpoint_in = options.restart / kCheckpoint;
  if (restart && !std::filesystem::exists(checkpoint_in)) {
    throw core::InputError(
        fmt::format("--restart {}: no {} there (a run writes it at its end and every "
                    "fluid.fv.output.checkpoint_interval steps)",
                    options.restart.string(), kCheckpoint));
  }
  log->info("{}D mesh of {} cells; {} flux, order {}, {} time scheme{} -> {}", m.dim(), m.n_cells(),
            fv::to_string(settings.flux), settings.order, fv::to_string(settings.scheme),
            settings.preconditioning.enabled ? ", low-Mach preconditioning" : "", folder.root().string());
  fv::Solver solver(m, settings);
  solver.set_freestream();
  int iteration_offset = 0;
  if (restart) {
    solver.read_checkpoint(checkpoint_in);
    iteration_offset = settings.steps == 0 ? previous_iterations(options.restart) : 0;
    log->info("continuing {} from t = {} s, step {}", options.restart.string(), solver.time(), solver.physical_steps());
    if (settings.steps > 0 && solver.physical_steps() >= settings.steps) {
      throw core::InputError(
          fmt::format("--restart {}: the checkpoint is at step {} of fluid.fv.time.steps = {}; "
                      "raise fluid.fv.time.steps to continue (--set fluid.fv.time.steps=N)",
                      options.restart.string(), solver.physical_steps(), settings.steps));
    }
  }
  // A continued run in its own folder appends to the history it started.
  const bool append = restart && std::filesystem::equivalent(options.restart, folder.root());
  io::CsvWriter history(folder.file("history.csv"),
                        {"iteration", "time", "res_rho", "res_mx", "res_my", "res_mz", "res_e", "cl", "cd", "cm", "cfx",
                         "cfy", "cfz", "wall_s", "cpu_s"},
                        append);
  // wall_s: seconds since the start of the run (mesh included), for time-to-converge comparisons;
  // cpu_s: processor seconds of the process (all threads), which a loaded machine disturbs less.
  auto wall_s = [&start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto cpu_s = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  FieldSeries fields(folder.root() / "fields");
  const fv::Probes probes(m, probe_points(config));
  std::unique_ptr<io::CsvWriter> probe_history;
  if (probes.size() > 0 && settings.steps > 0) {
    std::vector<std::string> columns{"step", "time"};
    for (std::size_t k = 0; k < probes.size(); ++k) {
      for (const char* q : {"p", "u", "v", "w"}) columns.push_back(fmt::format("{}_{}", q, k));
    }
    probe_history = std::make_unique<io::CsvWriter>(folder.file("probes.csv"), columns, append);
  }
  nlohmann::json summary;
  std::string status = "completed";

  auto finish = [&] {
    write_wall_table(solver, folder.file("wall.csv"));
    if (const fv::TurbulenceTransport* turbulence = solver.discretisation().turbulence();
        turbulence != nullptr && settings.turbulence.model == fv::TurbulenceModel::k_epsilon) {
      const auto [walls, sublayer] = turbulence->wall_faces_in_sublayer();
      if (sublayer > 0) {
        log->warn(
            "k_epsilon: {} of {} wall faces have their first cell centre in the viscous sublayer (y* <= {:.2f}, "
            "wall.csv column y_star), where the standard wall functions take the laminar stress; they are meant "
            "for first cell centres at y+ 30-200 (docs/fv.md)",
            sublayer, walls, fv::log_law_switch());
      }
    }
    solver.write_checkpoint(folder.file(kCheckpoint));
    const auto loads = solver.loads();
    const auto c = solver.coefficients(loads);
    summary["status"] = status;
    if (status == "interrupted") summary["signal"] = core::interrupt_signal();
    summary["cells"] = m.n_cells();
    summary["cl"] = c.lift;
    summary["cd"] = c.drag;
    summary["cm"] = c.moment.z();
    summary["force_coefficient"] = {c.force.x(), c.force.y(), c.force.z()};
    summary["moment_coefficient"] = {c.moment.x(), c.moment.y(), c.moment.z()};
    nlohmann::json patches = nlohmann::json::object();
    for (const auto& l : loads) {
      patches[l.patch] = {{"pressure_force", {l.pressure_force.x(), l.pressure_force.y(), l.pressure_force.z()}},
                          {"viscous_force", {l.viscous_force.x(), l.viscous_force.y(), l.viscous_force.z()}},
                          {"moment", {l.moment.x(), l.moment.y(), l.moment.z()}}};
    }
    summary["patches"] = patches;
    summary["threads"] = solver.n_threads();
    summary["linear_iterations"] = solver.linear_iterations();
    summary["wall_time_s"] = wall_s();
    if (probes.size() > 0) summary["probes"] = probe_json(probes, solver);
    if (restart) summary["restarted_from"] = options.restart.string();
    io::write_json(folder.file("summary.json"), summary);
    std::printf("CL %.6f  CD %.6f  CM %.6f  (%s%s)\n", c.lift, c.drag, c.moment.z(), folder.root().string().c_str(),
                status == "completed" ? "" : ", interrupted");
  };

  try {
    if (settings.steps == 0) {
      core::Progress progress("fv steady", static_cast<std::size_t>(settings.max_iterations));
      const auto result = solver.solve_steady([&](int it, const fv::ResidualNorms& norms) {
        const auto c = solver.coefficients(solver.loads());
        history.row({static_cast<double>(it + iteration_offset), 0.0, norms.rms[0], norms.rms[1], norms.rms[2],
                     norms.rms[3], norms.rms[4], c.lift, c.drag, c.moment.z(), c.force.x(), c.force.y(), c.force.z(),
                     wall_s(), cpu_s()});
        progress.update(static_cast<std::size_t>(it), fmt::format("res {:.2e} CL {:.5f}", norms.density(), c.lift));
        return !core::interrupt_requested();
      });
      progress.finish();
      if (core::interrupt_requested()) status = "interrupted";
      summary["iterations"] = result.iterations + iteration_offset;
      summary["converged"] = result.converged;
      summary["converged_by"] = !result.converged               ? "none"
                                : result.coefficients_converged ? "coefficients"
                                                                : "residual";
      summary["residual_drop"] = result.residual_drop;
      fields.add(solver, "flow.vtu");
    } else {
      const int every = static_cast<int>(config.integer("fluid.fv.output.field_interval"));
      const int checkpoint_every = static_cast<int>(config.integer("fluid.fv.output.checkpoint_interval"));
      const int first = solver.physical_steps() + 1;
      core::Progress progress("fv unsteady", static_cast<std::size_t>(settings.steps));
      int step = first;
      for (; step <= settings.steps; ++step) {
        int inner = 1;
        if (settings.scheme == fv::TimeScheme::bdf2)
          inner = solver.step_dual_time(settings.time_step);
        else
          solver.step_explicit(settings.time_step);
        const auto norms = solver.residual_norms();
        const auto c = solver.coefficients(solver.loads());
        history.row({static_cast<double>(inner), solver.time(), norms.rms[0], norms.rms[1], norms.rms[2], norms.rms[3],
                     norms.rms[4], c.lift, c.drag, c.moment.z(), c.force.x(), c.force.y(), c.force.z(), wall_s(),
                     cpu_s()});
        progress.update(static_cast<std::size_t>(step), fmt::format("t {:.4g} CL {:.5f}", solver.time(), c.lift));
        if (probe_history) {
          std::vector<double> row{static_cast<double>(step), solver.time()};
          for (const auto& w : probes.sample(solver)) row.insert(row.end(), {w[4], w[1], w[2], w[3]});
          probe_history->row(row);
        }
        const bool interrupted = core::interrupt_requested();
        if ((every > 0 && step % every == 0) || step == settings.steps || interrupted) {
          fields.add(solver, fmt::format("flow_{:06d}.vtu", step));
        }
        if (checkpoint_every > 0 && step % checkpoint_every == 0) solver.write_checkpoint(folder.file(kCheckpoint));
        if (interrupted) {
          status = "interrupted";
          break;
        }
      }
      progress.finish();
      summary["steps"] = solver.physical_steps();
      summary["time"] = solver.time();
      summary["periodic"] = periodic_json(config, folder, solver);
    }
  } catch (const core::RuntimeError& e) {
    // Keep what the run wrote; the summary says where it stopped.
    summary["status"] = "diverged";
    summary["error"] = e.what();
    summary["steps"] = solver.physical_steps();
    summary["time"] = solver.time();
    summary["wall_time_s"] = wall_s();
    io::write_json(folder.file("summary.json"), summary);
    throw;
  }
  finish();
  if (status == "interrupted") {
    log->warn(
        "interrupted by signal {} at t = {} s, step {}: fields, summary and {} written; continue with "
        "--restart {}",
        core::interrupt_signal(), solver.time(), solver.physical_steps(), kCheckpoint, folder.root().string());
    return 128 + core::interrupt_signal();  // the shell's code for a run stopped by a signal
  }
  return 0;
}

}  // namespace bfsi::sim
