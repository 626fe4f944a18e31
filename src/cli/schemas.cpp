// The kinds of input file bfsi reads (simulation case, study, campaign) and their schemas.
#include "cli/schemas.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::cli {

std::vector<std::string> file_kinds() { return {"case"}; }

io::Schema schema_for(const std::string& kind) {
  if (kind == "case") return sim::case_schema();
  const auto kinds = file_kinds();
  const auto guess = core::closest_match(kind, kinds);
  throw core::InputError(fmt::format("unknown kind of file '{}'{}", kind,
                                     guess ? fmt::format("; did you mean '{}'?", *guess) : std::string()));
}

io::Case load_any_case(const std::string& file, const std::vector<std::string>& overrides) {
  return schema_for("case").load_file(file, overrides);
}

std::string resolved_kind(const io::Case&) { return "simulation case"; }

}  // namespace bfsi::cli
