// A run's output folder: case.resolved.toml, log.txt, history.csv, summary.json, plots/.
#pragma once

#include <filesystem>
#include <string>

#include "io/schema.hpp"

namespace bfsi::io {

/// The folder of one run. Creating it makes the folder and plots/, writes the resolved case and
/// starts copying every log message to log.txt; destroying it stops the copy.
class RunFolder {
public:
  RunFolder(std::filesystem::path root, const Case& resolved_case);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path file(const std::string& name) const { return root_ / name; }
  std::filesystem::path plots() const { return root_ / "plots"; }

private:
  std::filesystem::path root_;
};

/// out/<case file stem>, or `out_override` when given (the CLI's --out).
std::filesystem::path default_run_folder(const std::filesystem::path& case_file, const std::string& out_override);

}  // namespace bfsi::io
