// The kinds of input file bfsi reads (simulation case, study, campaign) and their schemas.
#include "cli/schemas.hpp"

#include <fmt/format.h>

#include "cli/campaign.hpp"
#include "cli/file_kind.hpp"
#include "cli/study.hpp"
#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/factor.hpp"
#include "doe/surrogate.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::cli {

std::vector<std::string> file_kinds() {
  return {"case", "study", "campaign", "surrogate", "factor"};
}

io::Schema schema_for(const std::string& kind) {
  if (kind == "case") return sim::case_schema();
  if (kind == "study") return study_schema();
  if (kind == "campaign") return campaign_schema();
  if (kind == "factor") return doe::factors_schema();
  if (kind == "surrogate") return doe::surrogate_schema();
  const auto kinds = file_kinds();
  const auto guess = core::closest_match(kind, kinds);
  throw core::InputError(fmt::format("unknown kind of file '{}'{}", kind, core::did_you_mean(guess)));
}

io::Case load_any_case(const std::string& file, const std::vector<std::string>& overrides) {
  return schema_for(file_kind(file)).load_file(file, overrides);
}

std::string resolved_kind(const io::Case& loaded) {
  if (loaded.schema().has_section("study")) return "study";
  if (loaded.schema().has_section("campaign")) return "campaign";
  if (loaded.schema().has_section("surrogate")) return "surrogate model";
  if (loaded.schema().find("factor") != nullptr) return "factor list";
  return "simulation case";
}

}  // namespace bfsi::cli
