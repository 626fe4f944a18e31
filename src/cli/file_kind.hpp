// What kind of input file a command was given, checked before it loads the file or writes
// anything, so that a campaign given to `bfsi run` says "run it with `bfsi doe run`".
#pragma once

#include <string>
#include <vector>

namespace bfsi::cli {

/// The kind of a file from its top-level tables: "study", "campaign", "surrogate" or "factor" if it
/// has that table, else "case". A file that cannot be read or parsed is a "case": its loader
/// reports the syntax error with its line.
std::string file_kind(const std::string& file);

/// Throws core::InputError unless `file` is of kind `expected`; `command` ("bfsi run") names the
/// command in the message, which says which command reads a file of the kind found.
void require_file_kind(const std::string& file, const std::string& expected, const std::string& command);

/// Throws core::InputError unless `file` is a simulation case that has every one of `sections`
/// (dotted table paths such as "fluid.fv"), in the file or set by one of `overrides` (key=value).
void require_case_sections(const std::string& file, const std::vector<std::string>& overrides,
                           const std::vector<std::string>& sections, const std::string& command);

/// `bfsi flow`: a simulation case with [mesh] and [fluid.fv].
void require_flow_case(const std::string& file, const std::vector<std::string>& overrides);

}  // namespace bfsi::cli
