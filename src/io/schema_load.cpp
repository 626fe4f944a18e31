// Validation and loading of TOML case files (toml++) against a schema, with "did you mean" for unknown keys.
#include <toml++/toml.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "io/schema.hpp"
#include "io/utf8.hpp"

namespace bfsi::io {

using core::InputError;

namespace {

std::string node_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](const auto& value) { out << value; });
  std::string text = out.str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string where(const std::string& source, const toml::node& node) {
  const auto line = node.source().begin.line;
  return line > 0 ? fmt::format("{}:{}", source, line) : source;
}

std::string with_unit(const KeySpec& spec) {
  std::string text = spec.allowed();
  if (!spec.unit.empty() && spec.unit != "-") text += " (" + spec.unit + ")";
  return text;
}

bool outside_range(const KeySpec& spec, double v) {
  if (spec.min && (spec.min_exclusive ? !(v > *spec.min) : !(v >= *spec.min))) return true;
  if (spec.max && (spec.max_exclusive ? !(v < *spec.max) : !(v <= *spec.max))) return true;
  return false;
}

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const toml::node& node, const KeySpec& spec, const std::string& reason) const {
    throw InputError(fmt::format("{}: {} = {}: {}; allowed: {}", where(source, node), spec.path, node_text(node),
                                 reason, with_unit(spec)));
  }

  double number(const toml::node& node, const KeySpec& spec) const {
    double v = 0.0;
    if (const auto* f = node.as_floating_point()) {
      v = f->get();
    } else if (const auto* i = node.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      fail(node, spec, "not a number");
    }
    if (!std::isfinite(v)) fail(node, spec, "not a finite number");
    if (outside_range(spec, v)) fail(node, spec, "out of range");
    return v;
  }

  std::string text(const toml::node& node, const KeySpec& spec) const {
    const auto* s = node.as_string();
    if (s == nullptr) fail(node, spec, "not a string");
    const std::string& v = s->get();
    if (spec.choices.empty()) return v;
    const std::string* name = spec.choices.resolve(v);
    if (name == nullptr) {
      const auto names = spec.choices.names();
      const auto guess = core::closest_match(v, names);
      fail(node, spec, guess ? fmt::format("not a known choice (did you mean '{}'?)", *guess) : "not a known choice");
    }
    // An old spelling reads as the value it stands for (a resolved case writes the new one).
    if (*name != v) warn_alias(fmt::format("{}: {}", where(source, node), spec.path), v, *name);
    return *name;
  }

  Value convert(const toml::node& node, const KeySpec& spec) const {
    switch (spec.type) {
      case ValueType::boolean: {
        const auto* b = node.as_boolean();
        if (b == nullptr) fail(node, spec, "not a boolean (write true or false)");
        return b->get();
      }
      case ValueType::integer: {
        const auto* i = node.as_integer();
        if (i == nullptr) fail(node, spec, "not an integer");
        if (outside_range(spec, static_cast<double>(i->get()))) fail(node, spec, "out of range");
        return i->get();
      }
      case ValueType::real:
        return number(node, spec);
      case ValueType::string:
        return text(node, spec);
      case ValueType::real_array:
      case ValueType::string_array: {
        const auto* array = node.as_array();
        if (array == nullptr) fail(node, spec, "not an array");
        if (spec.min_size && array->size() < *spec.min_size) fail(node, spec, "too few elements");
        if (spec.type == ValueType::real_array) {
          std::vector<double> values;
          for (const auto& element : *array) values.push_back(number(element, spec));
          return values;
        }
        std::vector<std::string> values;
        for (const auto& element : *array) values.push_back(text(element, spec));
        return values;
      }
      case ValueType::table_array:
        break;
    }
    throw core::LogicError("schema: convert called on a table array: " + spec.path);
  }
};

std::vector<std::string> all_names(const Schema& schema) {
  std::vector<std::string> names;
  for (const auto& key : schema.keys()) names.push_back(key.path);
  for (const auto& [name, doc] : schema.sections()) names.push_back(name);
  return names;
}

/// The words of a dotted key, split at '.' and '_', with the abbreviations users type for the
/// words bfsi spells out ("dt" is a time step).
std::vector<std::string> key_words(const std::string& path) {
  static const std::map<std::string, std::vector<std::string>> abbreviations = {
      {"dt", {"time", "step"}}, {"tend", {"end", "time"}}, {"tmax", {"end", "time"}}, {"nsteps", {"steps"}},
      {"len", {"length"}},      {"rho", {"density"}},      {"ma", {"mach"}},
  };
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (word.empty()) return;
    std::string lower = word;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto it = abbreviations.find(lower);
    if (it != abbreviations.end()) {
      words.insert(words.end(), it->second.begin(), it->second.end());
    } else {
      words.push_back(lower);
    }
    word.clear();
  };
  for (const char c : path) {
    if (c == '.' || c == '_') {
      flush();
    } else {
      word += c;
    }
  }
  flush();
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  return words;
}

std::string leaf_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string section_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

/// The key a user most likely meant by the unknown `path`: a typo of a whole key (edit distance);
/// else the key sharing most words with it (its last component and its section, abbreviations
/// expanded: "time.dt" -> simulation.time_step), preferring sections the file already uses
/// (`used`) and fewer extra words; a close last component alone counts only if it is not tiny.
std::optional<std::string> suggest_key(const std::string& path, const std::vector<std::string>& names,
                                       const std::set<std::string>& used) {
  if (auto guess = core::closest_match(path, names)) return guess;
  const auto query = key_words(path);
  const std::string leaf = leaf_of(path);
  std::optional<std::string> best;
  int best_score = std::numeric_limits<int>::min();
  for (const auto& name : names) {
    const auto words = key_words(name);
    std::vector<std::string> shared;
    std::set_intersection(query.begin(), query.end(), words.begin(), words.end(), std::back_inserter(shared));
    const std::string candidate_leaf = leaf_of(name);
    const bool leaf_close = leaf.size() >= 3 && core::closest_match(leaf, std::span(&candidate_leaf, 1)).has_value();
    if (shared.empty() && !leaf_close) continue;
    const int extra = static_cast<int>(words.size() - shared.size());
    const int score = 10 * static_cast<int>(shared.size()) + (leaf_close ? 5 : 0) +
                      (used.count(section_of(name)) > 0 ? 3 : 0) - extra;
    if (score > best_score) {
      best_score = score;
      best = name;
    }
  }
  return best;
}

[[noreturn]] void unknown(const Schema& schema, const std::string& location, const std::string& path, bool is_table,
                          const std::set<std::string>& used = {}) {
  // An unknown key is most likely a misspelt key, an unknown table a misspelt section.
  std::vector<std::string> names;
  if (is_table) {
    names = all_names(schema);
  } else {
    for (const auto& key : schema.keys()) names.push_back(key.path);
  }
  const auto guess = suggest_key(path, names, used);
  throw InputError(
      fmt::format("{}: unknown {} '{}'{}", location, is_table ? "section" : "key", path, core::did_you_mean(guess)));
}

/// The sections of the keys set so far, for suggest_key.
std::set<std::string> used_sections(const std::map<std::string, int>& lines) {
  std::set<std::string> used;
  for (const auto& [path, line] : lines) used.insert(section_of(path));
  return used;
}

}  // namespace

namespace {

void set_defaults(const Schema& schema, std::map<std::string, Value>& values,
                  std::map<std::string, std::vector<Case>>& tables) {
  for (const auto& key : schema.keys()) {
    if (key.type == ValueType::table_array) {
      tables[key.path];
    } else if (key.default_value) {
      values[key.path] = *key.default_value;
    }
  }
}

}  // namespace

namespace {

void read_table(const Schema& schema, const std::string& source, const toml::table& table, const std::string& prefix,
                std::map<std::string, Value>& values, std::map<std::string, std::vector<Case>>& tables,
                std::map<std::string, int>& lines,
                const std::function<Case(const Schema&, const toml::table&)>& nested) {
  const Reader reader{source};
  for (const auto& [name, node] : table) {
    const std::string path = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const KeySpec* spec = schema.find(path);
    if (spec == nullptr) {
      if (node.is_table() && schema.has_section(path)) {
        read_table(schema, source, *node.as_table(), path, values, tables, lines, nested);
        continue;
      }
      unknown(schema, where(source, node), path, node.is_table(), used_sections(lines));
    }
    lines[path] = static_cast<int>(node.source().begin.line);
    if (spec->type == ValueType::table_array) {
      const auto* array = node.as_array();
      if (array == nullptr || !array->is_array_of_tables()) {
        throw InputError(
            fmt::format("{}: {}: expected an array of tables ([[{}]] blocks)", where(source, node), path, path));
      }
      auto& list = tables[path];
      list.clear();
      for (const auto& element : *array) list.push_back(nested(*spec->element, *element.as_table()));
      if (spec->min_size && list.size() < *spec->min_size) {
        throw InputError(
            fmt::format("{}: {}: needs at least {} [[{}]] tables", where(source, node), path, *spec->min_size, path));
      }
      continue;
    }
    values[path] = reader.convert(node, *spec);
  }
}

void check_required(const Schema& schema, const std::string& source, const std::map<std::string, Value>& values,
                    const std::map<std::string, int>& lines) {
  for (const auto& key : schema.keys()) {
    const bool missing =
        key.type == ValueType::table_array ? (key.min_size && !lines.count(key.path)) : !values.count(key.path);
    if (missing) {
      throw InputError(fmt::format("{}: missing required key '{}' ({}{})", source, key.path, key.doc,
                                   key.unit.empty() || key.unit == "-" ? "" : ", " + key.unit));
    }
  }
}

}  // namespace

Case Schema::load_file(const std::filesystem::path& file, std::span<const std::string> overrides) const {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(fmt::format("{}: no such file", file.string()));
  if (std::filesystem::is_directory(file, ec))
    throw InputError(fmt::format("{}: is a folder, not a case file", file.string()));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be read", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return load_text(text.str(), file.string(), overrides);
}

Case Schema::load_text(const std::string& text, const std::string& source,
                       std::span<const std::string> overrides) const {
  if (core::trim(text).empty()) throw InputError(fmt::format("{}: the file is empty", source));
  if (text.find('\0') != std::string::npos)
    throw InputError(fmt::format("{}: not a text file (contains NUL bytes)", source));
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }

  std::function<Case(const Schema&, const toml::table&)> nested;
  nested = [&](const Schema& element, const toml::table& table) {
    Case child;
    child.schema_ = element;  // shares the declarations, copies nothing
    child.source_ = source;
    set_defaults(element, child.values_, child.tables_);
    read_table(element, source, table, "", child.values_, child.tables_, child.lines_, nested);
    check_required(element, source, child.values_, child.lines_);
    return child;
  };

  Case result;
  result.schema_ = *this;
  result.source_ = source;
  set_defaults(*this, result.values_, result.tables_);
  read_table(*this, source, root, "", result.values_, result.tables_, result.lines_, nested);
  if (result.lines_.empty()) throw InputError(fmt::format("{}: no keys: the file sets nothing", source));

  for (const auto& assignment : overrides) {
    const auto equal = assignment.find('=');
    const std::string origin = "--set " + assignment;
    if (equal == std::string::npos) throw InputError(fmt::format("{}: expected key=value", origin));
    const std::string path = core::trim(assignment.substr(0, equal));
    const std::string raw = core::trim(assignment.substr(equal + 1));
    const KeySpec* spec = find(path);
    if (spec == nullptr) unknown(*this, origin, path, false, used_sections(result.lines_));
    if (spec->type == ValueType::table_array) {
      throw InputError(fmt::format("{}: {} is an array of tables and cannot be set with --set", origin, path));
    }
    toml::table parsed;
    try {
      parsed = toml::parse("value = " + raw, origin);
    } catch (const toml::parse_error&) {
      if (spec->type != ValueType::string) {
        throw InputError(fmt::format("{}: '{}' is not a valid {}; allowed: {}", origin, raw, to_string(spec->type),
                                     with_unit(*spec)));
      }
      // A bare word is taken as the string itself; TOML holds only UTF-8 (case.resolved.toml re-reads it).
      if (!is_utf8(raw)) throw InputError(fmt::format("{}: not UTF-8 text", origin));
      parsed.insert_or_assign("value", raw);
    }
    const toml::node* node = parsed.get("value");
    const Reader override_reader{origin};
    result.values_[path] = override_reader.convert(*node, *spec);
    result.lines_[path] = 0;
  }
  check_required(*this, source, result.values_, result.lines_);
  for (const auto& check : checks()) check(result);
  return result;
}

}  // namespace bfsi::io
