// The schema of a simulation case file, composed from the keys each part of bfsi declares.
#include "sim/case_schema.hpp"

#include "body/body_schema.hpp"
#include "coupling/coupling_schema.hpp"
#include "fluid/fluid_schema.hpp"
#include "fluid/fv/settings.hpp"
#include "mesh/mesh_case.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_capsule.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::sim {

io::Schema case_schema() {
  io::Schema schema;
  schema.section("case", "What the case is: its name and a description for reports.");
  schema.add_string("case.name", "").doc("Name of the case in reports; empty: the case file's name");
  schema.add_string("case.description", "").doc("One-line description of the case");
  std::vector<std::string> names;
  for (const auto& scenario : scenarios()) names.push_back(scenario.name);
  if (!names.empty()) {
    schema.add_string("case.scenario", names.front()).choices(names).doc("Kind of simulation `bfsi run` performs");
  }
  // Each part declares its own sections next to the code that reads them.
  structure::declare_schema(schema);
  body::declare_schema(schema);
  fluid::declare_schema(schema);
  fluid::fv::declare_schema(schema);
  mesh::declare_schema(schema);
  coupling::declare_schema(schema);
  declare_capsule_schema(schema);
  return schema;
}

}  // namespace bfsi::sim
