// What kind of input file a command was given, checked before it loads the file or writes anything.
#include "cli/file_kind.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::cli {
namespace {

/// Top-level tables that make a file a kind of its own, and the command that reads that kind.
struct KindInfo {
  const char* kind;
  const char* noun;
  const char* command;  ///< "{}" is replaced by the file name
};

constexpr KindInfo kKinds[] = {
    {"case", "a simulation case",
     "`bfsi run {}` (or `bfsi modes`, `bfsi mesh`, `bfsi flow` for its [strip], [mesh], [fluid.fv])"},
    {"study", "a study file", "`bfsi study {}`"},
    {"campaign", "a campaign file", "`bfsi doe run {}`"},
    {"surrogate", "a surrogate model file", "`bfsi doe predict --surrogate {}` (or solve, optimize)"},
    {"factor", "a factor list", "`bfsi doe design --factors-file {}`"},
};

const KindInfo& info(const std::string& kind) {
  for (const auto& k : kKinds) {
    if (kind == k.kind) return k;
  }
  return kKinds[0];
}

/// True if `root` has the table at the dotted `path`, or an override sets a key under it.
bool has_section(const toml::table& root, const std::vector<std::string>& overrides, const std::string& path) {
  if (root.at_path(path).is_table()) return true;
  for (const auto& assignment : overrides) {
    const std::string key = core::trim(assignment.substr(0, assignment.find('=')));
    if (key.rfind(path + ".", 0) == 0) return true;
  }
  return false;
}

}  // namespace

std::string file_kind(const std::string& file) {
  try {
    const toml::table root = toml::parse_file(file);
    for (const auto& k : kKinds) {
      if (std::string(k.kind) != "case" && root.contains(k.kind)) return k.kind;
    }
  } catch (const std::exception&) {
  }
  return "case";
}

void require_file_kind(const std::string& file, const std::string& expected, const std::string& command) {
  const std::string kind = file_kind(file);
  if (kind == expected) return;
  throw core::InputError(fmt::format("{}: this is {}, not {}: `{}` cannot run it; run it with {}", file,
                                     info(kind).noun, info(expected).noun, command,
                                     fmt::format(fmt::runtime(info(kind).command), file)));
}

void require_case_sections(const std::string& file, const std::vector<std::string>& overrides,
                           const std::vector<std::string>& sections, const std::string& command) {
  require_file_kind(file, "case", command);
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const std::exception&) {
    return;  // the loader reports the syntax error (or the missing file) with its line
  }
  std::vector<std::string> missing;
  for (const auto& section : sections) {
    if (!has_section(root, overrides, section)) missing.push_back("[" + section + "]");
  }
  if (missing.empty()) return;
  throw core::InputError(
      fmt::format("{}: this case has no {}: `{}` needs {}{}", file, fmt::join(missing, " and no "), command,
                  fmt::join(missing, " and "),
                  root.contains("simulation") || root.contains("vacuum") || root.contains("added_mass")
                      ? fmt::format("; run this case with `bfsi run {}`", file)
                      : std::string()));
}

void require_flow_case(const std::string& file, const std::vector<std::string>& overrides) {
  require_case_sections(file, overrides, {"mesh", "fluid.fv"}, "bfsi flow");
}

}  // namespace bfsi::cli
