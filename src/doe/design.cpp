// An experimental design: its runs in coded and natural units, run and standard order, and what it aliases.
#include "doe/design.hpp"

#include <fmt/format.h>

#include <limits>
#include <random>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/text_table.hpp"

namespace bfsi::doe {

nlohmann::json to_json(const Design& design) {
  nlohmann::json doc;
  doc["type"] = design.type;
  doc["n_runs"] = design.n_runs();
  doc["notes"] = design.notes;
  doc["factors"] = nlohmann::json::array();
  for (const auto& f : design.factors)
    doc["factors"].push_back({{"name", f.name}, {"unit", f.unit}, {"low", f.low}, {"high", f.high}});
  doc["std_order"] = design.std_order;
  doc["point_type"] = design.point_type;
  nlohmann::json coded = nlohmann::json::array(), natural = nlohmann::json::array();
  for (Eigen::Index i = 0; i < design.coded.rows(); ++i) {
    std::vector<double> c, v;
    for (Eigen::Index j = 0; j < design.coded.cols(); ++j) {
      c.push_back(design.coded(i, j));
      v.push_back(design.natural(i, j));
    }
    coded.push_back(c);
    natural.push_back(v);
  }
  doc["coded"] = coded;
  doc["natural"] = natural;
  doc["fraction"] = nullptr;
  if (design.fraction) {
    doc["fraction"] = {{"generators", design.fraction->generators},
                       {"defining_relation", design.fraction->defining_relation},
                       {"resolution", design.fraction->resolution},
                       {"aliases", design.fraction->aliases},
                       {"word_length_pattern", design.fraction->word_length_pattern}};
  }
  return doc;
}

std::vector<std::size_t> seeded_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  // Fisher-Yates with a rejection-sampled index: std::shuffle and the std distributions differ
  // between standard libraries, and a design must be reproducible from its seed everywhere.
  std::mt19937_64 engine(seed);
  for (std::size_t i = n; i > 1; --i) {
    const std::uint64_t bound = i;
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
    std::uint64_t draw = engine();
    while (draw >= limit) draw = engine();
    std::swap(order[i - 1], order[draw % bound]);
  }
  return order;
}

Design finish_design(std::string type, std::vector<Factor> factors, const Matrix& coded_base,
                     std::vector<std::string> point_type, const DesignOptions& options, const Matrix* natural_base) {
  if (options.replicates < 1)
    throw core::InputError(fmt::format("replicates = {}: must be at least 1", options.replicates));
  if (options.replicates > 10000 || options.center_points > 100000) {
    throw core::InputError(fmt::format("replicates = {}, center points = {}: at most 10000 and 100000",
                                       options.replicates, options.center_points));
  }
  if (options.center_points < 0) {
    throw core::InputError(fmt::format("center points = {}: must be 0 or more", options.center_points));
  }
  for (const auto& factor : factors) {
    if (!factor.has_range()) {
      throw core::InputError(
          fmt::format("factor '{}' needs a range (NAME=LOW:HIGH) or levels to build a design", factor.name));
    }
  }
  if (static_cast<double>(coded_base.rows()) * options.replicates * static_cast<double>(factors.size()) > 5e7) {
    throw core::InputError(fmt::format("{} runs x {} replicates x {} factors is too large a design", coded_base.rows(),
                                       options.replicates, factors.size()));
  }
  const auto k = static_cast<Eigen::Index>(factors.size());
  const Eigen::Index base = coded_base.rows();
  const Eigen::Index n = base * options.replicates + options.center_points;
  Matrix coded(n, k), natural(n, k);
  std::vector<int> std_order(static_cast<std::size_t>(n));
  std::vector<std::string> types(static_cast<std::size_t>(n));
  for (int r = 0; r < options.replicates; ++r) {
    for (Eigen::Index i = 0; i < base; ++i) {
      const Eigen::Index row = r * base + i;
      coded.row(row) = coded_base.row(i);
      for (Eigen::Index j = 0; j < k; ++j) {
        natural(row, j) =
            natural_base ? (*natural_base)(i, j) : factors[static_cast<std::size_t>(j)].to_natural(coded_base(i, j));
      }
      std_order[static_cast<std::size_t>(row)] = static_cast<int>(row + 1);
      types[static_cast<std::size_t>(row)] = point_type.at(static_cast<std::size_t>(i));
    }
  }
  for (Eigen::Index c = 0; c < options.center_points; ++c) {
    const Eigen::Index row = base * options.replicates + c;
    for (Eigen::Index j = 0; j < k; ++j) {
      coded(row, j) = 0.0;
      natural(row, j) = factors[static_cast<std::size_t>(j)].to_natural(0.0);
    }
    std_order[static_cast<std::size_t>(row)] = static_cast<int>(row + 1);
    types[static_cast<std::size_t>(row)] = "center";
  }
  Design design;
  design.type = std::move(type);
  design.factors = std::move(factors);
  if (options.randomize) {
    const auto order = seeded_permutation(static_cast<std::size_t>(n), options.seed);
    design.coded.resize(n, k);
    design.natural.resize(n, k);
    design.std_order.resize(order.size());
    design.point_type.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto from = static_cast<Eigen::Index>(order[i]);
      design.coded.row(static_cast<Eigen::Index>(i)) = coded.row(from);
      design.natural.row(static_cast<Eigen::Index>(i)) = natural.row(from);
      design.std_order[i] = std_order[order[i]];
      design.point_type[i] = types[order[i]];
    }
    design.notes.push_back(fmt::format("run order randomised with seed {}", options.seed));
  } else {
    design.coded = std::move(coded);
    design.natural = std::move(natural);
    design.std_order = std::move(std_order);
    design.point_type = std::move(types);
  }
  return design;
}

io::CsvTable Design::to_table() const {
  std::vector<std::string> header{"run", "std_order", "point_type"};
  for (const auto& f : factors) header.push_back(f.name);
  for (const auto& f : factors) header.push_back(f.name + "_coded");
  std::vector<std::vector<std::string>> rows;
  rows.reserve(n_runs());
  for (std::size_t i = 0; i < n_runs(); ++i) {
    std::vector<std::string> row{std::to_string(i + 1), std::to_string(std_order[i]), point_type[i]};
    const auto r = static_cast<Eigen::Index>(i);
    for (Eigen::Index j = 0; j < natural.cols(); ++j) row.push_back(core::format_number(natural(r, j)));
    for (Eigen::Index j = 0; j < coded.cols(); ++j) row.push_back(core::format_number(coded(r, j)));
    rows.push_back(std::move(row));
  }
  return io::CsvTable(std::move(header), std::move(rows), type);
}

std::string Design::to_text() const {
  std::string text = fmt::format("design: {} ({} runs, {} factors)\n", type, n_runs(), n_factors());
  for (const auto& note : notes) text += "  " + note + "\n";
  if (fraction) {
    text += "  generators: " + fmt::format("{}", fmt::join(fraction->generators, ", ")) + "\n";
    text += "  defining relation: I = " + fmt::format("{}", fmt::join(fraction->defining_relation, " = ")) + "\n";
    text += fmt::format("  resolution: {}\n", fraction->resolution);
    text += "  alias structure (up to order 3):\n";
    for (const auto& chain : fraction->aliases) text += "    " + chain + "\n";
  }
  std::vector<std::string> header{"run", "std", "type"};
  for (std::size_t j = 0; j < factors.size(); ++j) {
    header.push_back(factors[j].unit.empty() ? factors[j].name
                                             : fmt::format("{} [{}]", factors[j].name, factors[j].unit));
  }
  for (const auto& f : factors) header.push_back(f.name + " (coded)");
  TextTable table(header);
  for (std::size_t i = 0; i < n_runs(); ++i) {
    std::vector<std::string> row{std::to_string(i + 1), std::to_string(std_order[i]), point_type[i]};
    const auto r = static_cast<Eigen::Index>(i);
    for (Eigen::Index j = 0; j < natural.cols(); ++j) row.push_back(cell(natural(r, j)));
    for (Eigen::Index j = 0; j < coded.cols(); ++j) row.push_back(cell(coded(r, j), 4));
    table.row(std::move(row));
  }
  return text + table.str();
}

}  // namespace bfsi::doe
