// Scenario added_mass: the coupling model problem (spring-mass panels driving an incompressible
// fluid) with the scheme of [coupling], against its monolithic solution and the weak-coupling theory.
#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/strings.hpp"
#include "coupling/added_mass.hpp"
#include "coupling/coupling_schema.hpp"
#include "coupling/coupling_scheme.hpp"
#include "io/files.hpp"
#include "sim/scenario.hpp"

namespace bfsi::sim {
namespace {

void validate_added_mass(const io::Case& config) {
  step_count(config, "added_mass.end_time", "added_mass.time_step");
  const coupling::AddedMassProblem problem = coupling::added_mass_problem_from_case(config);
  coupling::IncompressibleFluid fluid(problem);
  coupling::PanelStructure structure(problem);
  coupling::CouplingScheme scheme(coupling::settings_from_case(config), fluid, structure);
  scheme.initialize();  // checks the convergence measures against the participants' data
}

nlohmann::json run_added_mass(const io::Case& config, const io::RunFolder& folder) {
  auto log = core::logger("added_mass");
  const coupling::AddedMassProblem problem = coupling::added_mass_problem_from_case(config);
  const coupling::CouplingSettings settings = coupling::settings_from_case(config);
  const double dt = config.real("added_mass.time_step");
  const long n_steps = step_count(config, "added_mass.end_time", "added_mass.time_step");

  coupling::IncompressibleFluid fluid(problem);
  coupling::PanelStructure structure(problem);
  coupling::MonolithicPanels monolithic(problem);
  coupling::CouplingScheme scheme(settings, fluid, structure);
  scheme.initialize();
  if (config.boolean("coupling.statistics")) scheme.write_statistics(folder.file("coupling.csv"));

  // Theory of weak coupling for this problem and step (explicit serial, the scheme's predictor).
  const double radius = coupling::weak_coupling_spectral_radius(problem, dt, settings.predictor);
  const double critical = coupling::critical_mass_ratio(problem, dt, settings.predictor);
  log->info("mass ratio {}: weak coupling ({} predictor) has spectral radius {:.6f}, critical ratio {:.6f}",
            core::format_number(problem.mass_ratio), coupling::to_string(settings.predictor), radius, critical);

  const Eigen::Index middle = problem.n_panels / 2;
  io::CsvWriter history(folder.file("history.csv"),
                        {"t", "displacement", "displacement_monolithic", "error", "force", "iterations"});
  history.row({0.0, scheme.data().at("displacement")(middle), monolithic.displacement()(middle), 0.0,
               scheme.data().at("force")(middle), 0.0});
  const double x0 = std::max(problem.initial_displacements().cwiseAbs().maxCoeff(), 1e-300);
  double reference = 0.0, worst = 0.0, growth = 0.0;
  core::Progress progress("added_mass", static_cast<std::size_t>(n_steps));
  for (long n = 1; n <= n_steps; ++n) {
    const coupling::StepReport report = scheme.advance(dt);
    monolithic.step(dt);
    const double t = static_cast<double>(n) * dt;
    const Vector& x = scheme.data().at("displacement");
    check_finite(x(middle), "panel displacement", n, t);
    growth = std::max(growth, x.cwiseAbs().maxCoeff() / x0);
    if (growth > 1e6) {
      throw core::RuntimeError(fmt::format(
          "diverged at step {}, t = {} s: the displacement grew {:.1e} times (mass ratio {} vs critical {:.4f} for "
          "weak coupling with this step); use an implicit coupling.scheme",
          n, core::format_number(t), growth, core::format_number(problem.mass_ratio), critical));
    }
    const double difference = (x - monolithic.displacement()).cwiseAbs().maxCoeff();
    reference = std::max(reference, monolithic.displacement().cwiseAbs().maxCoeff());
    worst = std::max(worst, difference);
    history.row({t, x(middle), monolithic.displacement()(middle), difference, scheme.data().at("force")(middle),
                 static_cast<double>(report.iterations)});
    progress.update(static_cast<std::size_t>(n));
    if (core::interrupt_requested()) break;  // SIGINT / SIGTERM: the step is complete, stop here
  }
  progress.finish();
  nlohmann::json responses;
  responses["mass_ratio"] = problem.mass_ratio;
  responses["panels"] = problem.n_panels;
  responses["weak_spectral_radius"] = radius;
  responses["critical_mass_ratio"] = critical;
  responses["max_growth"] = growth;
  responses["max_error_vs_monolithic"] = reference > 0.0 ? worst / reference : worst;
  responses["coupling"] = scheme.totals();
  responses["coupling_iterations_mean"] = scheme.totals()["iterations_mean"];
  return responses;
}

}  // namespace

Scenario added_mass_scenario() {
  return Scenario{"added_mass",
                  "Coupling model problem: spring-mass panels on an incompressible fluid, weak or strong coupling vs "
                  "the monolithic solution",
                  run_added_mass, validate_added_mass};
}

}  // namespace bfsi::sim
