// A factor of an experiment: name, unit, range or explicit levels, and the coding between natural and coded units.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "io/schema.hpp"

namespace bfsi::doe {

/// How natural values map onto the coded interval [-1, +1].
enum class Coding { linear, log };

/// The spellings of the codings ([[factor]] coding).
const io::EnumRegistry<Coding>& codings();
std::string to_string(Coding coding);
/// Parses "linear" or "log"; throws core::InputError otherwise.
Coding parse_coding(std::string_view text);

/// One factor. Coded value x and natural value v are related by x = (v - centre) / half_range (linear)
/// or x = (ln v - ln centre) / half_range (log), so that `low` is coded -1 and `high` is +1.
struct Factor {
  std::string name;
  std::string unit;
  double low = std::numeric_limits<double>::quiet_NaN();   ///< natural value at coded -1 (NaN: from the data)
  double high = std::numeric_limits<double>::quiet_NaN();  ///< natural value at coded +1
  std::vector<double> levels;  ///< explicit natural levels (mixed-level and Taguchi designs); empty: two levels
  Coding coding = Coding::linear;

  /// True when low and high are known (given, or set from the levels or the data).
  bool has_range() const;
  /// Number of levels a level-based design uses: the explicit levels, or 2 (low, high).
  std::size_t n_levels() const;
  /// Natural value of level `index` (0-based) of a level-based design.
  double level(std::size_t index) const;
  double to_coded(double natural) const;
  double to_natural(double coded) const;
};

/// A factor named `name` spanning [-1, 1] in both units (for data already coded).
Factor coded_factor(const std::string& name);

/// Parses one factor from the command line:
///   `NAME` (range from the data), `NAME=LOW:HIGH`, `NAME=LOW:HIGH:log`, `NAME=V1,V2,V3` (levels),
///   with an optional unit in brackets after the name: `L[m]=0.36:0.54`.
/// Throws core::InputError naming the spec and what is wrong.
Factor parse_factor(std::string_view spec);

/// Parses each spec; names must be distinct.
std::vector<Factor> parse_factors(const std::vector<std::string>& specs);

/// The schema of a factors file: [[factor]] tables with name, unit, low, high, levels, coding.
io::Schema factors_schema();
/// The keys of one [[factor]] table (name, unit, low, high, levels, coding), for files that embed factors.
io::Schema factor_schema();
/// One factor from a table validated by factor_schema() (or a schema extending it).
Factor factor_from_table(const io::Case& table);

/// Reads the [[factor]] tables of a TOML file (validated by factors_schema()).
std::vector<Factor> load_factors(const std::filesystem::path& file);
/// Reads factors from the [[factor]] tables of an already loaded case (names the file and line in errors).
std::vector<Factor> factors_from_case(const io::Case& loaded);

/// Labels A, B, C, ... used in generators and alias strings (I is skipped, as in the textbooks).
std::string factor_letter(std::size_t index);

}  // namespace bfsi::doe
