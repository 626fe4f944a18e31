// The Markdown reference of a schema (bfsi doc, docs/case-file.md).
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "io/schema.hpp"

namespace bfsi::io {

using core::InputError;

namespace {

std::string escape_cell(std::string text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

/// The doc of a key, then the doc of each of its choices that has one.
std::string described(const KeySpec& key) {
  std::string text = key.doc;
  std::string choices;
  for (const auto& choice : key.choices.choices) {
    if (choice.doc.empty()) continue;
    choices +=
        fmt::format("{}`{}`: {}", choices.empty() ? "" : "; ", choice.name.empty() ? "\"\"" : choice.name, choice.doc);
  }
  if (!choices.empty()) text += (text.empty() ? "" : ". ") + choices;
  return text;
}

void reference_of(const Schema& schema, const std::string& filter, const std::string& prefix, std::string& out) {
  std::vector<std::pair<std::string, std::string>> sections = {{"", ""}};
  for (const auto& s : schema.sections()) sections.push_back(s);
  for (const auto& [section, doc] : sections) {
    if (!filter.empty() && section != filter && section.rfind(filter + ".", 0) != 0) continue;
    std::vector<const KeySpec*> keys;
    for (const auto& key : schema.keys()) {
      const auto dot = key.path.rfind('.');
      const std::string parent = dot == std::string::npos ? "" : key.path.substr(0, dot);
      if (parent == section) keys.push_back(&key);
    }
    if (keys.empty()) continue;
    // The keys of a table array's own table go under its [[...]] heading, written by the caller.
    const std::string title = prefix.empty() ? section : (section.empty() ? "" : prefix + "." + section);
    out += title.empty() ? "\n" : fmt::format("\n## [{}]\n\n", title);
    if (!doc.empty()) out += doc + "\n\n";
    out += "| key | type | default | allowed | unit | description |\n|---|---|---|---|---|---|\n";
    for (const KeySpec* key : keys) {
      const auto leaf = key->path.substr(key->path.rfind('.') == std::string::npos ? 0 : key->path.rfind('.') + 1);
      const std::string def = key->type == ValueType::table_array ? "-"
                              : key->default_value                ? format_value(*key->default_value)
                                                                  : "required";
      out += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", leaf, to_string(key->type), escape_cell(def),
                         escape_cell(key->allowed()), key->unit.empty() ? "" : key->unit, escape_cell(described(*key)));
    }
    for (const KeySpec* key : keys) {
      if (key->type != ValueType::table_array) continue;
      const std::string element_prefix = prefix.empty() ? key->path : prefix + "." + key->path;
      out += fmt::format("\n## [[{}]]\n\n{}\n", element_prefix, key->doc);
      reference_of(*key->element, "", element_prefix, out);
    }
  }
}

}  // namespace

std::string Schema::reference_markdown(const std::string& filter) const {
  if (!filter.empty() && !has_section(filter)) {
    std::vector<std::string> names;
    for (const auto& [name, doc] : sections()) names.push_back(name);
    const auto guess = core::closest_match(filter, names);
    throw InputError(fmt::format("doc: unknown section '{}'{}", filter, core::did_you_mean(guess)));
  }
  std::string out;
  reference_of(*this, filter, "", out);
  return out;
}

}  // namespace bfsi::io
