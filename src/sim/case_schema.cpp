// The schema of a simulation case file, composed from the keys each part of bfsi declares.
#include "sim/case_schema.hpp"

namespace bfsi::sim {

io::Schema case_schema() {
  io::Schema schema;
  schema.section("case", "What the case is: its name and a description for reports.");
  schema.add_string("case.name", "").doc("Name of the case in reports; empty: the case file's name");
  schema.add_string("case.description", "").doc("One-line description of the case");
  return schema;
}

}  // namespace bfsi::sim
