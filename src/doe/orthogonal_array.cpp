// Orthogonal arrays: Taguchi's L4 ... L32 with factor-to-column assignment and interaction columns, and
// Plackett-Burman.
#include "doe/orthogonal_array.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {
namespace {

// Two-level array of 2^m runs and 2^m - 1 columns in Taguchi's column order: column c (1-based)
// is the product of the basic columns in the bits of c, basic column 2^b using bit m-1-b of the row
// number, so that column 1 changes slowest and a x b sits on column a XOR b.
OrthogonalArray two_level_array(int m) {
  const int n = 1 << m, columns = n - 1;
  OrthogonalArray array;
  array.name = fmt::format("L{}", n);
  array.levels.resize(n, columns);
  array.column_levels.assign(static_cast<std::size_t>(columns), 2);
  for (int r = 0; r < n; ++r) {
    for (int c = 1; c <= columns; ++c) {
      int reversed = 0;
      for (int b = 0; b < m; ++b) {
        if (c & (1 << b)) reversed |= 1 << (m - 1 - b);
      }
      array.levels(r, c - 1) = std::popcount(static_cast<unsigned>(r & reversed)) % 2;
    }
  }
  return array;
}

// Arrays over a prime field GF(s): rows are (a, b[, c]) and each column is a linear form with the
// last basic coefficient 1, in Taguchi's order (L9: a, b, a+b, 2a+b; L25: a, b, a+b, ..., 4a+b).
OrthogonalArray prime_array(int s, int basics, const std::vector<std::vector<int>>& forms, std::string name) {
  int n = 1;
  for (int b = 0; b < basics; ++b) n *= s;
  OrthogonalArray array;
  array.name = std::move(name);
  array.levels.resize(n, static_cast<Eigen::Index>(forms.size()));
  array.column_levels.assign(forms.size(), s);
  for (int r = 0; r < n; ++r) {
    std::vector<int> digits(static_cast<std::size_t>(basics));
    int rest = r;
    for (int b = basics - 1; b >= 0; --b) {
      digits[static_cast<std::size_t>(b)] = rest % s;
      rest /= s;
    }
    for (std::size_t c = 0; c < forms.size(); ++c) {
      int value = 0;
      for (int b = 0; b < basics; ++b)
        value += forms[c][static_cast<std::size_t>(b)] * digits[static_cast<std::size_t>(b)];
      array.levels(r, static_cast<Eigen::Index>(c)) = value % s;
    }
  }
  return array;
}

// L16(4^5) over GF(4) = {0, 1, x, x+1} coded 0..3: addition is XOR, multiplication by table.
OrthogonalArray four_level_l16() {
  static const int mul[4][4] = {{0, 0, 0, 0}, {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}};
  OrthogonalArray array;
  array.name = "L16(4^5)";
  array.levels.resize(16, 5);
  array.column_levels.assign(5, 4);
  for (int r = 0; r < 16; ++r) {
    const int a = r / 4, b = r % 4;
    array.levels(r, 0) = a;
    array.levels(r, 1) = b;
    for (int c = 1; c <= 3; ++c) array.levels(r, c + 1) = mul[c][a] ^ b;
  }
  return array;
}

// L18 (2^1 x 3^7) as tabulated by Taguchi (levels 1-based in the table).
OrthogonalArray l18() {
  static const char* rows[18] = {"11111111", "11222222", "11333333", "12112233", "12223311", "12331122",
                                 "13121323", "13232131", "13313212", "21133221", "21211332", "21322113",
                                 "22123132", "22231213", "22312321", "23132312", "23213123", "23321231"};
  OrthogonalArray array;
  array.name = "L18";
  array.levels.resize(18, 8);
  array.column_levels = {2, 3, 3, 3, 3, 3, 3, 3};
  for (int r = 0; r < 18; ++r) {
    for (int c = 0; c < 8; ++c) array.levels(r, c) = rows[r][c] - '1';
  }
  return array;
}

std::string normalise(const std::string& name) {
  std::string text;
  for (char c : name) text += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (text == "L16B" || text == "L16(4^5)" || text == "L16-4") return "L16(4^5)";
  return text;
}

}  // namespace

bool OrthogonalArray::two_level() const {
  return std::all_of(column_levels.begin(), column_levels.end(), [](int s) { return s == 2; });
}

int OrthogonalArray::interaction_column(int a, int b) const {
  const bool power_of_two = std::has_single_bit(n_runs()) && n_runs() >= 4;
  if (!two_level() || !power_of_two || name.rfind("PB", 0) == 0) {
    throw core::InputError(
        fmt::format("{} has no triangular interaction table (only the two-level L4, L8, L16, "
                    "L32 have one)",
                    name));
  }
  const int columns = static_cast<int>(n_columns());
  if (a < 1 || b < 1 || a > columns || b > columns || a == b) {
    throw core::InputError(
        fmt::format("{}: interaction of columns {} and {}: need two different columns in 1..{}", name, a, b, columns));
  }
  return a ^ b;
}

std::vector<std::string> taguchi_array_names() {
  return {"L4", "L8", "L9", "L12", "L16", "L16(4^5)", "L18", "L25", "L27", "L32"};
}

OrthogonalArray taguchi_array(const std::string& name) {
  const std::string key = normalise(name);
  if (key == "L4") return two_level_array(2);
  if (key == "L8") return two_level_array(3);
  if (key == "L16") return two_level_array(4);
  if (key == "L32") return two_level_array(5);
  if (key == "L9") return prime_array(3, 2, {{1, 0}, {0, 1}, {1, 1}, {2, 1}}, "L9");
  if (key == "L25") return prime_array(5, 2, {{1, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}}, "L25");
  if (key == "L27") {
    // Basic columns 1, 2 and 5, as in Taguchi's L27; the others are their GF(3) combinations.
    return prime_array(3, 3,
                       {{1, 0, 0},
                        {0, 1, 0},
                        {1, 1, 0},
                        {2, 1, 0},
                        {0, 0, 1},
                        {1, 0, 1},
                        {2, 0, 1},
                        {0, 1, 1},
                        {1, 1, 1},
                        {2, 1, 1},
                        {0, 2, 1},
                        {1, 2, 1},
                        {2, 2, 1}},
                       "L27");
  }
  if (key == "L16(4^5)") return four_level_l16();
  if (key == "L18") return l18();
  if (key == "L12") {
    OrthogonalArray array = plackett_burman_array(12);
    array.name = "L12";
    return array;
  }
  const auto names = taguchi_array_names();
  const auto guess = core::closest_match(name, names);
  throw core::InputError(
      fmt::format("unknown Taguchi array '{}': one of {}{}", name, fmt::join(names, ", "), core::did_you_mean(guess)));
}

OrthogonalArray plackett_burman_array(std::size_t n_runs) {
  // Generating rows of Plackett & Burman (1946), '+' high, '-' low.
  const char* generator = nullptr;
  switch (n_runs) {
    case 8:
      generator = "+++-+--";
      break;
    case 12:
      generator = "++-+++---+-";
      break;
    case 16:
      generator = "++++-+-++--+---";
      break;
    case 20:
      generator = "++--++++-+-+----++-";
      break;
    case 24:
      generator = "+++++-+-++--++--+-+----";
      break;
    default:
      throw core::InputError(fmt::format("Plackett-Burman designs have 8, 12, 16, 20 or 24 runs, not {}", n_runs));
  }
  const auto n = static_cast<int>(n_runs), columns = n - 1;
  OrthogonalArray array;
  array.name = fmt::format("PB{}", n);
  array.levels.resize(n, columns);
  array.column_levels.assign(static_cast<std::size_t>(columns), 2);
  for (int r = 0; r < n - 1; ++r) {
    for (int c = 0; c < columns; ++c) array.levels(r, c) = generator[(c - r + columns) % columns] == '+' ? 1 : 0;
  }
  for (int c = 0; c < columns; ++c) array.levels(n - 1, c) = 0;
  return array;
}

namespace {

Design from_array(std::vector<Factor> factors, const OrthogonalArray& array, std::vector<int> columns,
                  const DesignOptions& options, const std::string& type) {
  const std::size_t k = factors.size();
  if (k == 0) throw core::InputError(type + " needs at least one factor");
  if (columns.empty()) {
    for (std::size_t j = 0; j < k; ++j) columns.push_back(static_cast<int>(j + 1));
  }
  if (columns.size() != k) {
    throw core::InputError(fmt::format("{}: {} columns given for {} factors", type, columns.size(), k));
  }
  if (k > array.n_columns()) {
    throw core::InputError(fmt::format("{} has {} columns, too few for {} factors", array.name, array.n_columns(), k));
  }
  std::vector<int> sorted = columns;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw core::InputError(fmt::format("{}: a column is assigned to two factors", type));
  }
  for (std::size_t j = 0; j < k; ++j) {
    const int c = columns[j];
    if (c < 1 || static_cast<std::size_t>(c) > array.n_columns()) {
      throw core::InputError(
          fmt::format("{}: column {} for factor '{}' is not in 1..{}", type, c, factors[j].name, array.n_columns()));
    }
    const auto needed = static_cast<std::size_t>(array.column_levels[static_cast<std::size_t>(c - 1)]);
    if (factors[j].n_levels() != needed) {
      throw core::InputError(fmt::format("{}: factor '{}' has {} levels but column {} has {} (give {}=V1,...,V{})",
                                         type, factors[j].name, factors[j].n_levels(), c, needed, factors[j].name,
                                         needed));
    }
  }
  const auto n = static_cast<Eigen::Index>(array.n_runs());
  Matrix coded(n, static_cast<Eigen::Index>(k)), natural(n, static_cast<Eigen::Index>(k));
  for (Eigen::Index r = 0; r < n; ++r) {
    for (std::size_t j = 0; j < k; ++j) {
      const auto level = static_cast<std::size_t>(array.levels(r, columns[j] - 1));
      const double value = factors[j].level(level);
      natural(r, static_cast<Eigen::Index>(j)) = value;
      coded(r, static_cast<Eigen::Index>(j)) = factors[j].to_coded(value);
    }
  }
  std::vector<std::string> notes;
  std::string assignment;
  for (std::size_t j = 0; j < k; ++j) {
    assignment += fmt::format("{}{} -> column {}", j ? ", " : "", factors[j].name, columns[j]);
  }
  notes.push_back(fmt::format("array {}: {}", array.name, assignment));
  if (array.two_level() && array.name.rfind("PB", 0) != 0 && array.name != "L12") {
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = a + 1; b < k; ++b) {
        const int column = array.interaction_column(columns[a], columns[b]);
        std::string clash;
        for (std::size_t j = 0; j < k; ++j) {
          if (columns[j] == column) clash = fmt::format(" (confounded with factor {})", factors[j].name);
        }
        notes.push_back(
            fmt::format("interaction {} x {} -> column {}{}", factors[a].name, factors[b].name, column, clash));
      }
    }
  }
  Design design = finish_design(type, std::move(factors), coded,
                                std::vector<std::string>(static_cast<std::size_t>(n), "array"), options, &natural);
  design.notes.insert(design.notes.begin(), notes.begin(), notes.end());
  return design;
}

}  // namespace

Design taguchi(std::vector<Factor> factors, const std::string& array_name, std::vector<int> columns,
               const DesignOptions& options) {
  const OrthogonalArray array = taguchi_array(array_name);
  return from_array(std::move(factors), array, std::move(columns), options, "taguchi_" + array.name);
}

Design plackett_burman(std::vector<Factor> factors, std::size_t n_runs, const DesignOptions& options) {
  const std::size_t k = factors.size();
  if (n_runs == 0) {
    for (std::size_t candidate : {8u, 12u, 16u, 20u, 24u}) {
      if (candidate > k) {
        n_runs = candidate;
        break;
      }
    }
    if (n_runs == 0)
      throw core::InputError(fmt::format("Plackett-Burman designs here take up to 23 factors, not {}", k));
  }
  const OrthogonalArray array = plackett_burman_array(n_runs);
  return from_array(std::move(factors), array, {}, options, fmt::format("plackett_burman {}", n_runs));
}

}  // namespace bfsi::doe
