// Case-file schemas: every key with its type, default, allowed values, unit and doc string.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "io/enum_registry.hpp"

namespace bfsi::io {

class Case;

enum class ValueType { boolean, integer, real, string, real_array, string_array, table_array };

/// Name of a type as the reference and the error messages spell it ("real", "array of reals", ...).
std::string to_string(ValueType type);

using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

/// Formats a value as TOML would write it.
std::string format_value(const Value& value);

class Schema;

/// One key of a case file.
struct KeySpec {
  std::string path;  ///< dotted path from the file's root, "strip.length"
  ValueType type = ValueType::real;
  std::optional<Value> default_value;  ///< empty for a required key or a table array
  std::optional<double> min;           ///< inclusive lower bound (numbers, and each element of arrays)
  std::optional<double> max;           ///< inclusive upper bound
  bool min_exclusive = false;
  bool max_exclusive = false;
  ChoiceList choices;                     ///< allowed strings with their docs and old spellings (empty: any)
  std::optional<std::size_t> min_size;    ///< arrays: least number of elements
  std::string unit;                       ///< SI unit, "-" for dimensionless, "" for none
  std::string doc;                        ///< one line
  std::shared_ptr<const Schema> element;  ///< table arrays: the schema of each table

  /// "real in [0.01, 100]", "one of roe, hllc", ... for the reference and the errors.
  std::string allowed() const;
};

/// A set of keys, grouped in sections. Each part of bfsi declares its own keys next to the code
/// that reads them (a `declare_schema(Schema&)` function) and the CLI composes them.
/// A Schema shares its declarations with its copies (copy on write): copying one, and loading a case
/// (whose Case keeps its schema), costs a reference count, not a copy of every key.
class Schema {
 public:
  /// Fluent setter of the optional parts of one key.
  class KeyBuilder {
   public:
    explicit KeyBuilder(KeySpec& spec) : spec_(&spec) {}
    KeyBuilder& range(double lo, double hi);
    KeyBuilder& min(double lo);
    KeyBuilder& max(double hi);
    KeyBuilder& positive();  ///< > 0
    KeyBuilder& non_negative();
    KeyBuilder& choices(ChoiceList allowed);
    /// The spellings, docs and old spellings of an enumerated value.
    template <class E>
    KeyBuilder& choices(const EnumRegistry<E>& registry) {
      return choices(registry.choices());
    }
    KeyBuilder& min_size(std::size_t n);
    KeyBuilder& unit(std::string unit);
    KeyBuilder& doc(std::string doc);
    KeyBuilder& required();  ///< no default: the file must set it

   private:
    KeySpec* spec_;
  };

  /// Declares a section (a TOML table) with a one-line description.
  void section(const std::string& path, const std::string& doc);

  KeyBuilder add_bool(const std::string& path, bool default_value);
  KeyBuilder add_integer(const std::string& path, std::int64_t default_value);
  KeyBuilder add_real(const std::string& path, double default_value);
  KeyBuilder add_string(const std::string& path, std::string default_value);
  KeyBuilder add_reals(const std::string& path, std::vector<double> default_value);
  KeyBuilder add_strings(const std::string& path, std::vector<std::string> default_value);
  /// An array of tables ([[path]] in TOML), each validated by `element`.
  KeyBuilder add_table_array(const std::string& path, Schema element);

  /// A check across keys (a step count from end_time and time_step, ...), run on every loaded case
  /// after its overrides: it throws core::InputError naming the keys, their values and the fix.
  void add_check(std::function<void(const Case&)> check);

  const KeySpec* find(const std::string& path) const;
  const std::vector<KeySpec>& keys() const { return data_->keys; }
  const std::vector<std::pair<std::string, std::string>>& sections() const { return data_->sections; }
  const std::vector<std::function<void(const Case&)>>& checks() const { return data_->checks; }
  /// True if `other` shares this schema's declarations (a copy not modified since).
  bool shares_with(const Schema& other) const { return data_ == other.data_; }
  bool has_section(const std::string& path) const;

  /// Reads and validates a case file; `overrides` are "key=value" strings (--set).
  /// Throws core::InputError naming the file, line, key, value and what is allowed.
  Case load_file(const std::filesystem::path& file, std::span<const std::string> overrides = {}) const;
  /// Same from text; `source` names it in errors.
  Case load_text(const std::string& text, const std::string& source, std::span<const std::string> overrides = {}) const;

  /// The reference of every key (or those under `section`) as Markdown tables.
  std::string reference_markdown(const std::string& section = "") const;

 private:
  struct Data {
    std::vector<KeySpec> keys;
    std::unordered_map<std::string, std::size_t> index;  ///< path -> position in keys
    std::vector<std::pair<std::string, std::string>> sections;
    std::vector<std::function<void(const Case&)>> checks;
  };
  KeyBuilder add(const std::string& path, ValueType type, std::optional<Value> default_value);
  /// The declarations, unshared first if a copy shares them.
  Data& data();
  std::shared_ptr<Data> data_ = std::make_shared<Data>();
};

/// A validated case: every key of its schema with its value (set in the file or the default).
class Case {
 public:
  Case() = default;

  bool boolean(const std::string& path) const;
  std::int64_t integer(const std::string& path) const;
  double real(const std::string& path) const;
  const std::string& string(const std::string& path) const;
  const std::vector<double>& reals(const std::string& path) const;
  const std::vector<std::string>& strings(const std::string& path) const;
  /// The tables of a table array, each a Case of its own.
  const std::vector<Case>& tables(const std::string& path) const;

  const Value& value(const std::string& path) const;
  bool contains(const std::string& path) const;
  /// True if the file or an override set the key (not its default).
  bool is_set(const std::string& path) const;
  /// The line of the file that set the key, 0 if it came from a default or an override.
  int line(const std::string& path) const;
  const std::string& source() const { return source_; }
  const Schema& schema() const { return schema_; }

  /// An input error about one key: "FILE:LINE: key = value: message".
  std::string describe(const std::string& path, const std::string& message) const;

  /// The fully resolved case (every default filled in) as TOML text.
  std::string to_toml() const;

  const std::map<std::string, Value>& values() const { return values_; }
  const std::map<std::string, std::vector<Case>>& table_arrays() const { return tables_; }

 private:
  friend class Schema;
  friend struct CaseBuilder;
  Schema schema_;  ///< shares the declarations of the schema that loaded it
  std::string source_;
  std::map<std::string, Value> values_;
  std::map<std::string, std::vector<Case>> tables_;
  std::map<std::string, int> lines_;  ///< set keys; 0 for overrides
};

}  // namespace bfsi::io
