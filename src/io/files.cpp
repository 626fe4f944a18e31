// Plain result files: atomic writes, CSV tables (streamed and read back) and JSON documents.
#include "io/files.hpp"

#include <fmt/format.h>

#include <unistd.h>
#include <atomic>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "io/utf8.hpp"

namespace bfsi::io {

void write_atomic(const std::filesystem::path& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const auto temporary = std::filesystem::path(path.string() + fmt::format(".tmp{}.{}", getpid(), counter++));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw core::RuntimeError(fmt::format("{}: cannot be written", path.string()));
    out << content;
    out.flush();
    if (!out) throw core::RuntimeError(fmt::format("{}: write failed (disk full?)", path.string()));
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw core::RuntimeError(fmt::format("{}: cannot be renamed into place", path.string()));
  }
}

void write_json(const std::filesystem::path& path, const nlohmann::json& document) {
  write_atomic(path, document.dump(2) + "\n");
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(fmt::format("{}: cannot be read", path.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(fmt::format("{}: not valid JSON: {}", path.string(), e.what()));
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : CsvWriter(path, std::move(columns), false) {}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, bool append)
    : path_(path), columns_(std::move(columns)) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const bool continued = append && std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0;
  out_.open(path, continued ? std::ios::app : std::ios::trunc);
  if (!out_) throw core::RuntimeError(fmt::format("{}: cannot be written", path.string()));
  if (continued) return;
  for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << csv_field(columns_[i]);
  out_ << '\n';
  out_.flush();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw core::LogicError(
        fmt::format("{}: row of {} values for {} columns", path_.string(), values.size(), columns_.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << core::format_number(values[i]);
  out_ << '\n';
  out_.flush();
}

// ---- CsvTable ----------------------------------------------------------------------------------
namespace {

/// Splits one CSV record (RFC 4180 quoting within a line).
std::vector<std::string> split_record(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(core::trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw core::InputError(where + ": unterminated quote");
  fields.push_back(core::trim(field));
  return fields;
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> header, std::vector<std::vector<std::string>> rows, std::string source)
    : header_(std::move(header)), rows_(std::move(rows)), source_(std::move(source)) {
  for (std::size_t i = 0; i < rows_.size(); ++i) lines_.push_back(static_cast<int>(i + 2));
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(fmt::format("{}: cannot be read", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos) throw core::InputError(source + ": not a text file");
  CsvTable table;
  table.source_ = source;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = core::trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    // Column names and cells go into JSON (--json, summary files), which holds only UTF-8.
    if (!is_utf8(line)) throw core::InputError(fmt::format("{}:{}: not UTF-8 text", source, number));
    auto fields = split_record(line, fmt::format("{}:{}", source, number));
    if (table.header_.empty()) {
      for (const auto& name : fields) {
        if (name.empty()) throw core::InputError(fmt::format("{}:{}: empty column name in the header", source, number));
      }
      table.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != table.header_.size()) {
      throw core::InputError(
          fmt::format("{}:{}: {} fields, the header has {}", source, number, fields.size(), table.header_.size()));
    }
    table.rows_.push_back(std::move(fields));
    table.lines_.push_back(number);
  }
  if (table.header_.empty()) throw core::InputError(source + ": no header row");
  return table;
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it != header_.end()) return static_cast<std::size_t>(it - header_.begin());
  const auto guess = core::closest_match(name, header_);
  throw core::InputError(fmt::format("{}: no column '{}'{}", source_, name, core::did_you_mean(guess)));
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t index = column(name);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const std::string& text = rows_[r][index];
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value)) {
      throw core::InputError(
          fmt::format("{}:{}: column '{}': '{}' is not a finite number", source_, lines_[r], name, text));
    }
    values.push_back(value);
  }
  return values;
}

std::string CsvTable::to_csv() const {
  std::string out;
  for (std::size_t i = 0; i < header_.size(); ++i) out += (i ? "," : "") + csv_field(header_[i]);
  out += '\n';
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csv_field(row[i]);
    out += '\n';
  }
  return out;
}

}  // namespace bfsi::io
