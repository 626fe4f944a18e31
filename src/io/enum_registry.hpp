// One table per enumerated case value: its C++ enum values, their spellings and one-line docs, and
// the old spellings still read. The schema takes its choices from it, the reference its docs, the
// code that reads the case its `parse`, and writers its `name`: each list is written once.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bfsi::io {

class Case;

/// The allowed spellings of a string key, each with its doc, and the old spellings still accepted.
struct ChoiceList {
  struct Choice {
    std::string name;
    std::string doc;  ///< one line; may be empty
  };
  struct Alias {
    std::string old_name;  ///< an earlier spelling (read with a warning)
    std::string name;      ///< the spelling it stands for
  };
  std::vector<Choice> choices;
  std::vector<Alias> aliases;

  std::vector<std::string> names() const;
  bool empty() const { return choices.empty(); }
  /// The current spelling of `text`: itself for a choice, the new spelling for an alias, null otherwise.
  const std::string* resolve(std::string_view text) const;
  /// "a, b, c".
  std::string joined() const;
};

/// Throws core::InputError "WHAT 'TEXT': expected one of a, b, c (did you mean 'b'?)".
[[noreturn]] void throw_unknown_choice(std::string_view what, std::string_view text, const ChoiceList& list);
/// The one-line warning for an old spelling ("WHERE: 'old' is the old spelling of 'new'; write 'new'").
void warn_alias(std::string_view where, std::string_view old_name, std::string_view name);
/// The string of `path` in `config`, checked against `list` (InputError naming file, line and key otherwise).
const std::string& checked_choice(const Case& config, const std::string& path, const ChoiceList& list);

/// The registry of one enumerated value: {enum value, spelling, doc} per entry, plus old spellings.
/// Declare it once, next to the enum (a function returning a static), and use it everywhere.
template <class E>
class EnumRegistry {
 public:
  struct Entry {
    E value;
    std::string name;
    std::string doc;
  };
  struct Alias {
    std::string old_name;
    E value;
  };

  /// `what` names the value in errors ("coupling scheme").
  EnumRegistry(std::string what, std::initializer_list<Entry> entries, std::initializer_list<Alias> aliases = {})
      : what_(std::move(what)), entries_(entries) {
    for (const auto& entry : entries_) list_.choices.push_back({entry.name, entry.doc});
    for (const auto& alias : aliases) list_.aliases.push_back({alias.old_name, name(alias.value)});
  }

  const std::string& what() const { return what_; }
  const ChoiceList& choices() const { return list_; }
  const std::vector<Entry>& entries() const { return entries_; }

  /// The spelling of a value (as case files and resolved cases write it).
  const std::string& name(E value) const {
    for (const auto& entry : entries_) {
      if (entry.value == value) return entry.name;
    }
    static const std::string unknown = "?";
    return unknown;
  }

  /// The value of a spelling; an old spelling gives it with a warning; anything else throws
  /// core::InputError naming `what`, the text, the allowed spellings and the closest one.
  E parse(std::string_view text) const {
    if (const auto* entry = find(text)) return entry->value;
    for (const auto& alias : list_.aliases) {
      if (alias.old_name == text) {
        warn_alias(what_, alias.old_name, alias.name);
        return find(alias.name)->value;
      }
    }
    throw_unknown_choice(what_, text, list_);
  }

  /// The value of the string key `path` of a loaded case (the schema has resolved old spellings;
  /// an error names the file, line and key).
  E parse(const Case& config, const std::string& path) const {
    return find(checked_choice(config, path, list_))->value;
  }

  /// The entry of a current spelling (no old spellings, no warning), null for any other text.
  const Entry* find(std::string_view text) const {
    const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == text; });
    return it == entries_.end() ? nullptr : &*it;
  }

 private:
  std::string what_;
  std::vector<Entry> entries_;
  ChoiceList list_;
};

}  // namespace bfsi::io
