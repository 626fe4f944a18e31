// The [coupling] and [added_mass] sections of a case file.
#include "coupling/coupling_schema.hpp"

namespace bfsi::coupling {

void declare_schema(io::Schema& schema) {
  schema.section("coupling", "Partitioned coupling of the fluid and the flying body (weak or strong).");
  schema.add_string("coupling.scheme", to_string(SchemeKind::implicit_serial))
      .choices(scheme_kinds())
      .doc("Coupling scheme: explicit (weak) or implicit (strong), serial or parallel");
  schema.add_string("coupling.acceleration", to_string(AccelerationKind::iqn_ils))
      .choices(acceleration_kinds())
      .doc("Acceleration of the implicit schemes");
  schema.add_real("coupling.relaxation", 0.5)
      .range(0.0, 2.0)
      .doc("Constant relaxation factor; aitken / iqn_ils: factor of the first iteration");
  schema.add_integer("coupling.reuse", 8)
      .range(0, 1000)
      .doc("IQN-ILS: past time steps whose secant columns are reused");
  schema.add_real("coupling.filter", 1e-10).range(0.0, 1.0).doc("IQN-ILS: QR filter threshold (relative)");
  schema.add_integer("coupling.max_columns", 100).range(1, 100000).doc("IQN-ILS: most secant columns kept");
  schema.add_string("coupling.predictor", to_string(PredictorKind::constant))
      .choices(predictor_kinds())
      .doc("Extrapolation of the interface data to t_{n+1} for the first iteration");
  schema.add_integer("coupling.min_iterations", 1).range(1, 10000).doc("Implicit schemes: least iterations per step");
  schema.add_integer("coupling.max_iterations", 50).range(1, 10000).doc("Implicit schemes: most iterations per step");
  schema.add_string("coupling.on_nonconvergence", to_string(OnNonConvergence::warn))
      .choices(on_nonconvergence_kinds())
      .doc("When a step reaches max_iterations unconverged");
  schema.add_string("coupling.measure", to_string(MeasureKind::relative))
      .choices(measure_kinds())
      .doc("Default convergence measure on every accelerated datum (when no [[coupling.convergence]])");
  schema.add_real("coupling.tolerance", 1e-6).positive().doc("Limit of the default convergence measure");
  schema.add_strings("coupling.accelerated", {})
      .doc("Data the acceleration works on (empty: the second participant's, or both for parallel)");
  schema.add_bool("coupling.statistics", true).doc("Write coupling.csv: iterations and residuals per step");
  io::Schema measure;
  measure.add_string("data", "").required().doc("Name of the coupled datum");
  measure.add_string("measure", to_string(MeasureKind::relative)).choices(measure_kinds()).doc("Kind of measure");
  measure.add_real("limit", 1e-6).positive().doc("Converged when the measure is at most this");
  schema.add_table_array("coupling.convergence", measure).doc("Convergence measures per coupled datum (all must hold)");

  schema.section("added_mass",
                 "Scenario added_mass: spring-mass panels driving an incompressible fluid (coupling model problem).");
  schema.add_integer("added_mass.panels", 1).range(1, 1000).doc("Panels (1: a piston on a fluid column)");
  schema.add_real("added_mass.structure_mass", 1.0).positive().unit("kg").doc("Mass of each panel");
  schema.add_real("added_mass.stiffness", 100.0).non_negative().unit("N/m").doc("Spring stiffness of each panel");
  schema.add_real("added_mass.damping", 0.0).non_negative().unit("N s/m").doc("Damping of each panel");
  schema.add_real("added_mass.mass_ratio", 0.5).non_negative().doc("Added-mass ratio mu = lambda_max(M_s^-1 M_a)");
  schema.add_real("added_mass.initial_displacement", 0.01)
      .unit("m")
      .doc("Initial displacement (half-sine over panels)");
  schema.add_real("added_mass.forcing_amplitude", 0.0).unit("N").doc("Fluid pressure force F0 sin(W t) on each panel");
  schema.add_real("added_mass.forcing_frequency", 0.0).non_negative().unit("rad/s").doc("W of the forcing");
  schema.add_real("added_mass.end_time", 2.0).positive().unit("s").doc("Simulated time");
  schema.add_real("added_mass.time_step", 1e-3).positive().unit("s").doc("Time step");
}

CouplingSettings settings_from_case(const io::Case& config) {
  CouplingSettings settings;
  settings.scheme = scheme_kinds().parse(config, "coupling.scheme");
  settings.acceleration.kind = acceleration_kinds().parse(config, "coupling.acceleration");
  settings.acceleration.relaxation = config.real("coupling.relaxation");
  settings.acceleration.reuse = static_cast<int>(config.integer("coupling.reuse"));
  settings.acceleration.filter = config.real("coupling.filter");
  settings.acceleration.max_columns = static_cast<int>(config.integer("coupling.max_columns"));
  settings.predictor = predictor_kinds().parse(config, "coupling.predictor");
  settings.min_iterations = static_cast<int>(config.integer("coupling.min_iterations"));
  settings.max_iterations = static_cast<int>(config.integer("coupling.max_iterations"));
  settings.on_nonconvergence = on_nonconvergence_kinds().parse(config, "coupling.on_nonconvergence");
  settings.accelerated = config.strings("coupling.accelerated");
  settings.default_measure = measure_kinds().parse(config, "coupling.measure");
  settings.default_limit = config.real("coupling.tolerance");
  for (const auto& table : config.tables("coupling.convergence")) {
    settings.convergence.push_back(
        ConvergenceMeasure{table.string("data"), measure_kinds().parse(table, "measure"), table.real("limit")});
  }
  return settings;
}

AddedMassProblem added_mass_problem_from_case(const io::Case& config) {
  AddedMassProblem problem;
  problem.n_panels = static_cast<int>(config.integer("added_mass.panels"));
  problem.structure_mass = config.real("added_mass.structure_mass");
  problem.stiffness = config.real("added_mass.stiffness");
  problem.damping = config.real("added_mass.damping");
  problem.mass_ratio = config.real("added_mass.mass_ratio");
  problem.initial_displacement = config.real("added_mass.initial_displacement");
  problem.forcing_amplitude = config.real("added_mass.forcing_amplitude");
  problem.forcing_frequency = config.real("added_mass.forcing_frequency");
  return problem;
}

}  // namespace bfsi::coupling
