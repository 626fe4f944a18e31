// The TOML writer of a case: the fully resolved case (case.resolved.toml).
#include <toml++/toml.h>

#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/strings.hpp"
#include "io/schema.hpp"

namespace bfsi::io {

namespace {

toml::table& subtable(toml::table& root, const std::string& path, std::string& leaf) {
  toml::table* table = &root;
  const auto parts = core::split(path, '.');
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* next = table->get_as<toml::table>(parts[i]);
    if (next == nullptr) next = table->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    table = next;
  }
  leaf = parts.back();
  return *table;
}

toml::table to_table(const Case& c) {
  toml::table root;
  for (const auto& key : c.schema().keys()) {
    std::string leaf;
    toml::table& table = subtable(root, key.path, leaf);
    if (key.type == ValueType::table_array) {
      toml::array array;
      for (const auto& child : c.tables(key.path)) array.push_back(to_table(child));
      if (!array.empty()) table.insert_or_assign(leaf, std::move(array));
      continue;
    }
    const auto it = c.values().find(key.path);
    if (it == c.values().end()) continue;
    // A real that is not finite can only be its default ("not given", as a distribution's mean): a file
    // cannot set it, so the resolved text leaves it out and reads back to the same value.
    if (const double* real = std::get_if<double>(&it->second); real != nullptr && !std::isfinite(*real)) continue;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
            toml::array array;
            for (const auto& element : v) array.push_back(element);
            table.insert_or_assign(leaf, std::move(array));
          } else {
            table.insert_or_assign(leaf, v);
          }
        },
        it->second);
  }
  return root;
}

}  // namespace

std::string Case::to_toml() const {
  std::ostringstream out;
  out << "# Fully resolved case (every default filled in), from " << source_ << "\n";
  out << toml::toml_formatter(to_table(*this)) << "\n";
  return out.str();
}

}  // namespace bfsi::io
