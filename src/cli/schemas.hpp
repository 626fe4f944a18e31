// The kinds of input file bfsi reads (simulation case, study, campaign) and their schemas.
#pragma once

#include <string>
#include <vector>

#include "io/schema.hpp"

namespace bfsi::cli {

/// The kinds of file `check` and `doc` know, in the order `doc` prints them.
std::vector<std::string> file_kinds();

/// The schema of one kind of file ("case", ...). Throws core::InputError for an unknown kind.
io::Schema schema_for(const std::string& kind);

/// Loads and validates a file of whatever kind its top-level sections say it is.
io::Case load_any_case(const std::string& file, const std::vector<std::string>& overrides);

/// The kind of file a loaded case is.
std::string resolved_kind(const io::Case& loaded);

}  // namespace bfsi::cli
