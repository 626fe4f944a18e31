// Case-file keys of the fluid models ([fluid] and its subsections).
#include "fluid/fluid_schema.hpp"

#include "fluid/quasi_steady/quasi_steady.hpp"

namespace bfsi::fluid {

void declare_schema(io::Schema& schema) {
  schema.section("fluid", "The fluid model and the free stream.");
  schema.add_string("fluid.model", "quasi_steady")
      .choices({"quasi_steady", "none"})
      .doc("Fluid model: quasi_steady (tables + strip resistive forces) or none (vacuum)");
  quasi_steady::declare_schema(schema);
}

}  // namespace bfsi::fluid
