// Case-file schemas: the declaration of keys and sections (Schema, KeyBuilder).
#include "io/schema.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::io {

using core::InputError;

std::string to_string(ValueType type) {
  switch (type) {
    case ValueType::boolean:
      return "boolean";
    case ValueType::integer:
      return "integer";
    case ValueType::real:
      return "real";
    case ValueType::string:
      return "string";
    case ValueType::real_array:
      return "array of reals";
    case ValueType::string_array:
      return "array of strings";
    case ValueType::table_array:
      return "array of tables";
  }
  return "?";
}

std::string format_value(const Value& value) {
  struct Formatter {
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(double v) const { return core::format_number(v); }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const std::vector<double>& v) const {
      std::string text = "[";
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + core::format_number(v[i]);
      return text + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string text = "[";
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", \"" : "\"") + v[i] + "\"";
      return text + "]";
    }
  };
  return std::visit(Formatter{}, value);
}

std::string KeySpec::allowed() const {
  std::string text = to_string(type);
  if (!choices.empty()) text = "one of " + choices.joined();
  if (min && max) {
    text += fmt::format(" in {}{}, {}{}", min_exclusive ? "(" : "[", core::format_number(*min),
                        core::format_number(*max), max_exclusive ? ")" : "]");
  } else if (min) {
    text += fmt::format(" {} {}", min_exclusive ? ">" : ">=", core::format_number(*min));
  } else if (max) {
    text += fmt::format(" {} {}", max_exclusive ? "<" : "<=", core::format_number(*max));
  }
  if (min_size) text += fmt::format(", at least {} element{}", *min_size, *min_size == 1 ? "" : "s");
  return text;
}

Schema::KeyBuilder& Schema::KeyBuilder::range(double lo, double hi) {
  spec_->min = lo;
  spec_->max = hi;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::min(double lo) {
  spec_->min = lo;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::max(double hi) {
  spec_->max = hi;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::positive() {
  spec_->min = 0.0;
  spec_->min_exclusive = true;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::non_negative() {
  spec_->min = 0.0;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::choices(ChoiceList allowed) {
  spec_->choices = std::move(allowed);
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::min_size(std::size_t n) {
  spec_->min_size = n;
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::unit(std::string unit) {
  spec_->unit = std::move(unit);
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::doc(std::string doc) {
  spec_->doc = std::move(doc);
  return *this;
}
Schema::KeyBuilder& Schema::KeyBuilder::required() {
  spec_->default_value.reset();
  return *this;
}

Schema::Data& Schema::data() {
  if (data_.use_count() > 1) data_ = std::make_shared<Data>(*data_);
  return *data_;
}

void Schema::section(const std::string& path, const std::string& doc) {
  auto& sections = data().sections;
  for (auto& [name, text] : sections) {
    if (name == path) {
      text = doc;
      return;
    }
  }
  sections.emplace_back(path, doc);
}

bool Schema::has_section(const std::string& path) const {
  const auto& sections = data_->sections;
  return std::any_of(sections.begin(), sections.end(), [&](const auto& s) { return s.first == path; });
}

Schema::KeyBuilder Schema::add(const std::string& path, ValueType type, std::optional<Value> default_value) {
  if (find(path) != nullptr) throw core::LogicError("schema: key declared twice: " + path);
  Data& d = data();
  // Every enclosing table becomes a section, so that the reader accepts it.
  for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1)) {
    const std::string parent = path.substr(0, dot);
    if (!has_section(parent)) d.sections.emplace_back(parent, "");
  }
  KeySpec spec;
  spec.path = path;
  spec.type = type;
  spec.default_value = std::move(default_value);
  d.index[path] = d.keys.size();
  d.keys.push_back(std::move(spec));
  return KeyBuilder(d.keys.back());
}

Schema::KeyBuilder Schema::add_bool(const std::string& path, bool value) {
  return add(path, ValueType::boolean, value);
}
Schema::KeyBuilder Schema::add_integer(const std::string& path, std::int64_t value) {
  return add(path, ValueType::integer, value);
}
Schema::KeyBuilder Schema::add_real(const std::string& path, double value) {
  return add(path, ValueType::real, value);
}
Schema::KeyBuilder Schema::add_string(const std::string& path, std::string value) {
  return add(path, ValueType::string, std::move(value));
}
Schema::KeyBuilder Schema::add_reals(const std::string& path, std::vector<double> value) {
  return add(path, ValueType::real_array, std::move(value));
}
Schema::KeyBuilder Schema::add_strings(const std::string& path, std::vector<std::string> value) {
  return add(path, ValueType::string_array, std::move(value));
}
Schema::KeyBuilder Schema::add_table_array(const std::string& path, Schema element) {
  auto builder = add(path, ValueType::table_array, std::nullopt);
  data_->keys.back().element = std::make_shared<const Schema>(std::move(element));
  return builder;
}

const KeySpec* Schema::find(const std::string& path) const {
  const auto it = data_->index.find(path);
  return it == data_->index.end() ? nullptr : &data_->keys[it->second];
}

void Schema::add_check(std::function<void(const Case&)> check) {
  data().checks.push_back(std::move(check));
}

}  // namespace bfsi::io
