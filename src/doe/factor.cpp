// A factor of an experiment: name, unit, range or explicit levels, and the coding between natural and coded units.
#include "doe/factor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {
namespace {

double parse_number(std::string_view text, std::string_view spec) {
  const std::string trimmed = core::trim(text);
  double value = 0.0;
  const char* first = trimmed.data();
  const char* last = first + trimmed.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (trimmed.empty() || ec != std::errc() || end != last || !std::isfinite(value)) {
    throw core::InputError(fmt::format("factor '{}': '{}' is not a number", spec, trimmed));
  }
  return value;
}

void check_factor(Factor& factor, const std::string& where) {
  if (factor.name.empty()) throw core::InputError(fmt::format("{}: a factor needs a name", where));
  for (char c : factor.name) {
    if (c == ',' || c == ':' || c == '+' || c == '=' || c == '^' || c == '*' ||
        std::isspace(static_cast<unsigned char>(c))) {
      throw core::InputError(
          fmt::format("{}: factor name '{}' may not hold spaces or any of , : + = ^ *", where, factor.name));
    }
  }
  if (!factor.levels.empty()) {
    std::set<double> distinct(factor.levels.begin(), factor.levels.end());
    if (distinct.size() != factor.levels.size() || factor.levels.size() < 2) {
      throw core::InputError(fmt::format("{}: factor '{}' needs at least two distinct levels", where, factor.name));
    }
    const auto [lo, hi] = std::minmax_element(factor.levels.begin(), factor.levels.end());
    if (!factor.has_range()) {
      factor.low = *lo;
      factor.high = *hi;
    }
  }
  const bool given_low = std::isfinite(factor.low), given_high = std::isfinite(factor.high);
  if (given_low != given_high) {
    throw core::InputError(fmt::format("{}: factor '{}' needs both low and high", where, factor.name));
  }
  if (given_low && !(factor.high != factor.low)) {
    throw core::InputError(fmt::format("{}: factor '{}': low and high must differ (both {})", where, factor.name,
                                       core::format_number(factor.low)));
  }
  if (factor.coding == Coding::log) {
    const bool positive = (!given_low || (factor.low > 0 && factor.high > 0)) &&
                          std::all_of(factor.levels.begin(), factor.levels.end(), [](double v) { return v > 0; });
    if (!positive) {
      throw core::InputError(
          fmt::format("{}: factor '{}' has log coding, so its values must be > 0", where, factor.name));
    }
  }
}

}  // namespace

const io::EnumRegistry<Coding>& codings() {
  static const io::EnumRegistry<Coding> registry(
      "coding", {{Coding::linear, "linear", "x = (v - centre) / half_range"},
                 {Coding::log, "log", "linear in log v (positive ranges spanning decades)"}});
  return registry;
}

std::string to_string(Coding coding) {
  return codings().name(coding);
}

Coding parse_coding(std::string_view text) {
  return codings().parse(text);
}

bool Factor::has_range() const {
  return std::isfinite(low) && std::isfinite(high);
}

std::size_t Factor::n_levels() const {
  return levels.empty() ? 2 : levels.size();
}

double Factor::level(std::size_t index) const {
  if (!levels.empty()) return levels.at(index);
  return index == 0 ? low : high;
}

double Factor::to_coded(double natural) const {
  if (coding == Coding::log) {
    const double centre = 0.5 * (std::log(high) + std::log(low)), half = 0.5 * (std::log(high) - std::log(low));
    return (std::log(natural) - centre) / half;
  }
  return (natural - 0.5 * (high + low)) / (0.5 * (high - low));
}

double Factor::to_natural(double coded) const {
  if (coding == Coding::log) {
    const double centre = 0.5 * (std::log(high) + std::log(low)), half = 0.5 * (std::log(high) - std::log(low));
    return std::exp(centre + coded * half);
  }
  return 0.5 * (high + low) + coded * 0.5 * (high - low);
}

Factor coded_factor(const std::string& name) {
  Factor factor;
  factor.name = name;
  factor.low = -1.0;
  factor.high = 1.0;
  return factor;
}

Factor parse_factor(std::string_view spec) {
  const std::string where = fmt::format("factor '{}'", spec);
  Factor factor;
  const auto equals = spec.find('=');
  std::string head = core::trim(spec.substr(0, equals));
  const auto bracket = head.find('[');
  if (bracket != std::string::npos) {
    if (head.back() != ']')
      throw core::InputError(where + ": the unit goes in brackets after the name, L[m]=0.36:0.54");
    factor.unit = head.substr(bracket + 1, head.size() - bracket - 2);
    head = core::trim(head.substr(0, bracket));
  }
  factor.name = head;
  if (equals != std::string_view::npos) {
    const std::string_view body = spec.substr(equals + 1);
    if (body.find(',') != std::string_view::npos) {
      for (const auto& part : core::split(body, ',')) factor.levels.push_back(parse_number(part, spec));
    } else {
      const auto parts = core::split(body, ':');
      if (parts.size() < 2 || parts.size() > 3) {
        throw core::InputError(where + ": expected NAME=LOW:HIGH, NAME=LOW:HIGH:log or NAME=V1,V2,...");
      }
      factor.low = parse_number(parts[0], spec);
      factor.high = parse_number(parts[1], spec);
      if (parts.size() == 3) factor.coding = parse_coding(core::trim(parts[2]));
    }
  }
  check_factor(factor, where);
  return factor;
}

std::vector<Factor> parse_factors(const std::vector<std::string>& specs) {
  std::vector<Factor> factors;
  std::set<std::string> names;
  for (const auto& spec : specs) {
    // "A,B,C" without '=' lists several names at once.
    if (spec.find('=') == std::string::npos && spec.find(',') != std::string::npos) {
      std::vector<std::string> parts = core::split(spec, ',');
      for (const auto& part : parts) factors.push_back(parse_factor(part));
    } else {
      factors.push_back(parse_factor(spec));
    }
  }
  for (const auto& factor : factors) {
    if (!names.insert(factor.name).second)
      throw core::InputError(fmt::format("factor '{}' is given twice", factor.name));
  }
  return factors;
}

io::Schema factor_schema() {
  io::Schema element;
  element.add_string("name", "").required().doc("Name of the factor: the CSV column that holds it");
  element.add_string("unit", "").doc("Unit of the natural values, for tables and plots");
  // NaN: not given (a resolved file, where every key is written, reads back the same).
  element.add_real("low", std::nan("")).doc("Natural value at coded -1 (with levels: their smallest if not given)");
  element.add_real("high", std::nan("")).doc("Natural value at coded +1 (with levels: their largest if not given)");
  element.add_reals("levels", {}).doc("Explicit natural levels (mixed-level and Taguchi designs)");
  element.add_string("coding", to_string(Coding::linear))
      .choices(codings())
      .doc("Map between natural and coded values");
  return element;
}

io::Schema factors_schema() {
  io::Schema schema;
  schema.section("factor", "The factors of an experiment, one [[factor]] table each.");
  schema.add_table_array("factor", factor_schema()).min_size(1).doc("One factor");
  return schema;
}

Factor factor_from_table(const io::Case& table) {
  Factor factor;
  factor.name = table.string("name");
  factor.unit = table.string("unit");
  factor.levels = table.reals("levels");
  factor.coding = codings().parse(table, "coding");
  factor.low = table.real("low");
  factor.high = table.real("high");
  const std::string where = table.describe("name", "");
  check_factor(factor, where.substr(0, where.size() > 2 ? where.size() - 2 : where.size()));
  return factor;
}

std::vector<Factor> factors_from_case(const io::Case& loaded) {
  std::vector<Factor> factors;
  std::set<std::string> names;
  for (const auto& table : loaded.tables("factor")) {
    Factor factor = factor_from_table(table);
    if (!names.insert(factor.name).second) {
      throw core::InputError(table.describe("name", "this factor is given twice"));
    }
    factors.push_back(std::move(factor));
  }
  return factors;
}

std::vector<Factor> load_factors(const std::filesystem::path& file) {
  return factors_from_case(factors_schema().load_file(file));
}

std::string factor_letter(std::size_t index) {
  static const std::string letters = "ABCDEFGHJKLMNOPQRSTUVWXYZ";
  if (index < letters.size()) return std::string(1, letters[index]);
  return fmt::format("X{}", index + 1);
}

}  // namespace bfsi::doe
