// Access to the values of a validated case.
#include <fmt/format.h>

#include "core/error.hpp"
#include "io/schema.hpp"

namespace bfsi::io {

const Value& Case::value(const std::string& path) const {
  const auto it = values_.find(path);
  if (it == values_.end()) throw core::LogicError("case: no key '" + path + "' in the schema of " + source_);
  return it->second;
}

namespace {
template <class T>
const T& typed(const Case& c, const std::string& path) {
  const auto* v = std::get_if<T>(&c.value(path));
  if (v == nullptr) throw core::LogicError("case: key '" + path + "' read with the wrong type");
  return *v;
}
}  // namespace

bool Case::boolean(const std::string& path) const {
  return typed<bool>(*this, path);
}
std::int64_t Case::integer(const std::string& path) const {
  return typed<std::int64_t>(*this, path);
}
double Case::real(const std::string& path) const {
  return typed<double>(*this, path);
}
const std::string& Case::string(const std::string& path) const {
  return typed<std::string>(*this, path);
}
const std::vector<double>& Case::reals(const std::string& path) const {
  return typed<std::vector<double>>(*this, path);
}
const std::vector<std::string>& Case::strings(const std::string& path) const {
  return typed<std::vector<std::string>>(*this, path);
}
const std::vector<Case>& Case::tables(const std::string& path) const {
  const auto it = tables_.find(path);
  if (it == tables_.end()) throw core::LogicError("case: no table array '" + path + "' in the schema of " + source_);
  return it->second;
}

bool Case::contains(const std::string& path) const {
  return values_.count(path) > 0 || tables_.count(path) > 0;
}
bool Case::is_set(const std::string& path) const {
  return lines_.count(path) > 0;
}
int Case::line(const std::string& path) const {
  const auto it = lines_.find(path);
  return it == lines_.end() ? 0 : it->second;
}

std::string Case::describe(const std::string& path, const std::string& message) const {
  const int at = line(path);
  const std::string location = at > 0 ? fmt::format("{}:{}", source_, at) : source_;
  const auto it = values_.find(path);
  if (it == values_.end()) return fmt::format("{}: {}: {}", location, path, message);
  return fmt::format("{}: {} = {}: {}", location, path, format_value(it->second), message);
}

}  // namespace bfsi::io
