// bfsi flow CASE: a finite-volume flow run (steady or unsteady) from a case's [mesh] and [fluid.fv]
// sections. The run folder gets history.csv (residuals, coefficients and wall time), wall.csv (pressure and
// traction per wall face), summary.json, fields/ (VTU, PVD) and log.txt.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/file_kind.hpp"
#include "cli/schemas.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "fluid/fv/solver.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/files.hpp"
#include "io/run_folder.hpp"
#include "mesh/mesh_case.hpp"

namespace bfsi::cli {

namespace {

void write_wall_table(const fluid::fv::Solver& solver, const std::filesystem::path& file) {
  const auto& m = solver.mesh();
  const auto& w = solver.freestream();
  const double q = 0.5 * w[0] * fluid::fv::velocity(w).squaredNorm();
  io::CsvWriter out(file, {"patch_index", "x", "y", "z", "area", "nx", "ny", "nz", "fx", "fy", "fz", "cp"});
  for (const auto& l : solver.loads()) {
    const mesh::Patch& patch = m.patch(l.patch);
    const auto forces = solver.face_forces(l.patch);
    const double index = static_cast<double>(&patch - m.patches().data());
    for (mesh::Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Vector3& x = m.face_centre(f);
      const double a = m.face_area_magnitude(f);
      const Vector3 n = m.face_area(f) / a;  // out of the fluid, into the body
      const Vector3& force = forces[static_cast<std::size_t>(f - patch.first_face)];
      out.row({index, x.x(), x.y(), x.z(), a, n.x(), n.y(), n.z(), force.x(), force.y(), force.z(),
               force.dot(n) / (a * q)});
    }
  }
}

int run_flow(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  require_flow_case(file, overrides);  // a case with [mesh] and [fluid.fv], before anything is written
  const io::Case config = load_any_case(file, overrides);
  const fluid::fv::Settings settings = fluid::fv::settings_from_case(config);
  const io::RunFolder folder(io::default_run_folder(file, out), config);
  auto log = core::logger("fv");
  const auto start = std::chrono::steady_clock::now();
  const mesh::Mesh m(mesh::mesh_data_from_case(config));
  log->info("{}: {}D mesh of {} cells; {} flux, order {}, {} time scheme -> {}", file, m.dim(), m.n_cells(),
            fluid::fv::to_string(settings.flux), settings.order, fluid::fv::to_string(settings.scheme),
            folder.root().string());
  fluid::fv::Solver solver(m, settings);
  solver.set_freestream();

  io::CsvWriter history(folder.file("history.csv"), {"iteration", "time", "res_rho", "res_mx", "res_my", "res_mz",
                                                     "res_e", "cl", "cd", "cm", "cfx", "cfy", "cfz", "wall_s"});
  // wall_s: seconds since the start of the run (mesh included), for time-to-converge comparisons.
  auto wall_s = [&start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const std::filesystem::path fields = folder.root() / "fields";
  nlohmann::json summary;
  if (settings.steps == 0) {
    core::Progress progress("fv steady", static_cast<std::size_t>(settings.max_iterations));
    const auto result = solver.solve_steady([&](int it, const fluid::fv::ResidualNorms& norms) {
      const auto c = solver.coefficients(solver.loads());
      history.row({static_cast<double>(it), 0.0, norms.rms[0], norms.rms[1], norms.rms[2], norms.rms[3], norms.rms[4],
                   c.lift, c.drag, c.moment.z(), c.force.x(), c.force.y(), c.force.z(), wall_s()});
      progress.update(static_cast<std::size_t>(it), fmt::format("res {:.2e} CL {:.5f}", norms.density(), c.lift));
      return true;
    });
    progress.finish();
    summary["iterations"] = result.iterations;
    summary["converged"] = result.converged;
    summary["converged_by"] = !result.converged ? "none" : result.coefficients_converged ? "coefficients" : "residual";
    summary["residual_drop"] = result.residual_drop;
    solver.write_vtu(fields / "flow.vtu");
    fluid::fv::write_pvd(fields / "flow.pvd", {{0.0, "flow.vtu"}});
  } else {
    std::vector<std::pair<double, std::string>> frames;
    const int every = static_cast<int>(config.integer("fluid.fv.output.field_interval"));
    core::Progress progress("fv unsteady", static_cast<std::size_t>(settings.steps));
    for (int step = 1; step <= settings.steps; ++step) {
      int inner = 1;
      if (settings.scheme == fluid::fv::TimeScheme::bdf2) inner = solver.step_dual_time(settings.time_step);
      else solver.step_explicit(settings.time_step);
      const auto norms = solver.residual_norms();
      const auto c = solver.coefficients(solver.loads());
      history.row({static_cast<double>(inner), solver.time(), norms.rms[0], norms.rms[1], norms.rms[2], norms.rms[3],
                   norms.rms[4], c.lift, c.drag, c.moment.z(), c.force.x(), c.force.y(), c.force.z(), wall_s()});
      progress.update(static_cast<std::size_t>(step), fmt::format("t {:.4g} CL {:.5f}", solver.time(), c.lift));
      if ((every > 0 && step % every == 0) || step == settings.steps) {
        const std::string name = fmt::format("flow_{:06d}.vtu", step);
        solver.write_vtu(fields / name);
        frames.emplace_back(solver.time(), name);
        fluid::fv::write_pvd(fields / "flow.pvd", frames);
      }
    }
    progress.finish();
    summary["steps"] = settings.steps;
    summary["time"] = solver.time();
  }
  write_wall_table(solver, folder.file("wall.csv"));
  const auto loads = solver.loads();
  const auto c = solver.coefficients(loads);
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
  io::write_json(folder.file("summary.json"), summary);
  std::printf("CL %.6f  CD %.6f  CM %.6f  (%s)\n", c.lift, c.drag, c.moment.z(), folder.root().string().c_str());
  return 0;
}

}  // namespace

void add_flow_command(CLI::App& app, Globals& globals, Action& action) {
  add_case_command(app, globals, action, "flow", "Run the finite-volume flow solver on a case ([mesh], [fluid.fv])",
                   "Case file (TOML)", "fluid.fv.freestream.alpha=2", &run_flow);
}

}  // namespace bfsi::cli
