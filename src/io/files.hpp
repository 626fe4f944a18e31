// Plain result files: atomic writes, CSV tables (streamed and read back) and JSON documents.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace bfsi::io {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so that a
/// reader never sees a half-written file. Creates missing parent folders. Throws core::RuntimeError.
void write_atomic(const std::filesystem::path& path, const std::string& content);

/// Writes a JSON document atomically, indented by two spaces.
void write_json(const std::filesystem::path& path, const nlohmann::json& document);

/// Reads a JSON document; throws core::InputError naming the file and the parse error.
nlohmann::json read_json(const std::filesystem::path& path);

/// Appends rows to a CSV file as a run goes, flushing each row, so that a run that stops early keeps
/// every row it wrote and a reader can follow it (history.csv).
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  /// With `append`, rows go after the existing ones of a non-empty file (a continued run) and no header
  /// is written again.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, bool append);
  void row(const std::vector<double>& values);
  std::size_t n_columns() const { return columns_.size(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

/// A table read from a CSV file: a header row and cells kept as text, with numeric access.
class CsvTable {
 public:
  /// Parses a CSV file with a header (comma separated; '#' lines are comments; quotes allowed; UTF-8).
  /// Throws core::InputError naming the file, the line and what is wrong.
  static CsvTable read(const std::filesystem::path& path);
  static CsvTable parse(const std::string& text, const std::string& source);

  /// Builds a table from columns (for writers and tests).
  CsvTable(std::vector<std::string> header, std::vector<std::vector<std::string>> rows, std::string source = "");
  CsvTable() = default;

  const std::vector<std::string>& header() const { return header_; }
  std::size_t n_rows() const { return rows_.size(); }
  std::size_t n_columns() const { return header_.size(); }
  bool has_column(const std::string& name) const;
  /// Index of a column; throws core::InputError with a "did you mean" when it is missing.
  std::size_t column(const std::string& name) const;
  const std::string& cell(std::size_t row, std::size_t column) const { return rows_.at(row).at(column); }
  /// A whole column as numbers; throws core::InputError naming the line of a cell that is not a number.
  std::vector<double> numbers(const std::string& name) const;
  const std::string& source() const { return source_; }

  /// The table as CSV text.
  std::string to_csv() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
  std::string source_;
};

/// Quotes a CSV field if it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace bfsi::io
