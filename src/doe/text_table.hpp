// A plain-text table with aligned columns, for the readable output of the doe commands.
#pragma once

#include <string>
#include <vector>

namespace bfsi::doe {

/// Columns of text, right-aligned except the first; rendered with a rule under the header.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);
  TextTable& row(std::vector<std::string> cells);
  std::size_t n_rows() const { return rows_.size(); }
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A number for a table: `digits` significant digits, "-" for NaN, "inf" for infinities.
std::string cell(double value, int digits = 6);
/// A p-value for a table: 4 decimals, "<0.0001" below that, "-" for NaN.
std::string p_cell(double p);

}  // namespace bfsi::doe
