// The schema of a simulation case file, composed from the keys each part of bfsi declares.
#include "sim/case_schema.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/strings.hpp"

#include "body/body_schema.hpp"
#include "coupling/coupling_schema.hpp"
#include "fluid/fluid_schema.hpp"
#include "fluid/fv/fv_fluid_model.hpp"
#include "fluid/fv/settings.hpp"
#include "mesh/mesh_case.hpp"
#include "sim/geometry_series.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_capsule.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::sim {

namespace {

io::Schema build_case_schema() {
  io::Schema schema;
  schema.section("case", "What the case is: its name and a description for reports.");
  schema.add_string("case.name", "").doc("Name of the case in reports; empty: the case file's name");
  schema.add_string("case.description", "").doc("One-line description of the case");
  // The scenarios are the registry of case.scenario: their names and docs are its choices.
  io::ChoiceList names;
  for (const auto& scenario : scenarios()) names.choices.push_back({scenario.name, scenario.doc});
  if (!names.empty()) {
    schema.add_string("case.scenario", names.choices.front().name)
        .choices(names)
        .doc("Kind of simulation `bfsi run` performs");
  }
  // Each part declares its own sections next to the code that reads them.
  structure::declare_schema(schema);
  body::declare_schema(schema);
  fluid::declare_schema(schema);
  fluid::fv::declare_schema(schema);
  fluid::fv::declare_coupling_schema(schema);
  mesh::declare_schema(schema);
  coupling::declare_schema(schema);
  declare_capsule_schema(schema);
  declare_geometry_schema(schema);
  declare_checkpoint_schema(schema);
  // A step count that overflows or runs for days is a unit slip: an error before any run starts.
  declare_step_count_check(schema, "simulation.end_time", "simulation.time_step");
  declare_step_count_check(schema, "vacuum.end_time", "vacuum.time_step");
  declare_step_count_check(schema, "added_mass.end_time", "added_mass.time_step");
  // Responses come from t >= analysis_start: a window past the end would leave them all empty.
  schema.add_check([](const io::Case& config) {
    const double start = config.real("simulation.analysis_start"), end = config.real("simulation.end_time");
    if (start >= end) {
      throw core::InputError(config.describe(
          "simulation.analysis_start",
          fmt::format("the analysed window from {} s to simulation.end_time = {} s is empty, so every response "
                      "would be; set analysis_start below end_time",
                      core::format_number(start), core::format_number(end))));
    }
  });
  return schema;
}

}  // namespace

const io::Schema& case_schema() {
  static const io::Schema schema = build_case_schema();
  return schema;
}

}  // namespace bfsi::sim
