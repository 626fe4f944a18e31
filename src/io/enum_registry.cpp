// The non-template parts of the enum registries: the choice lists, their errors and the alias warning.
#include "io/enum_registry.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "io/schema.hpp"

namespace bfsi::io {

std::vector<std::string> ChoiceList::names() const {
  std::vector<std::string> out;
  out.reserve(choices.size());
  for (const auto& choice : choices) out.push_back(choice.name);
  return out;
}

const std::string* ChoiceList::resolve(std::string_view text) const {
  for (const auto& choice : choices) {
    if (choice.name == text) return &choice.name;
  }
  for (const auto& alias : aliases) {
    if (alias.old_name == text) return &alias.name;
  }
  return nullptr;
}

std::string ChoiceList::joined() const {
  std::string text;
  for (std::size_t i = 0; i < choices.size(); ++i)
    text += (i ? ", " : "") + (choices[i].name.empty() ? std::string("\"\"") : choices[i].name);
  return text;
}

void throw_unknown_choice(std::string_view what, std::string_view text, const ChoiceList& list) {
  const auto names = list.names();
  const auto guess = core::closest_match(text, names);
  throw core::InputError(
      fmt::format("{} '{}': expected one of {}{}", what, text, list.joined(), core::did_you_mean(guess)));
}

void warn_alias(std::string_view where, std::string_view old_name, std::string_view name) {
  core::logger("io")->warn("{}: '{}' is the old spelling of '{}'; write '{}'", where, old_name, name, name);
}

const std::string& checked_choice(const Case& config, const std::string& path, const ChoiceList& list) {
  const std::string& text = config.string(path);
  if (const auto* name = list.resolve(text); name != nullptr && *name == text) return text;
  const auto names = list.names();
  const auto guess = core::closest_match(text, names);
  throw core::InputError(config.describe(
      path, fmt::format("not a known choice{}; allowed: one of {}", core::did_you_mean(guess), list.joined())));
}

}  // namespace bfsi::io
