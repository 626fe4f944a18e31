// A run's output folder: case.resolved.toml, log.txt, history.csv, summary.json, plots/.
#include "io/run_folder.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/files.hpp"

namespace bfsi::io {

RunFolder::RunFolder(std::filesystem::path root, const Case& resolved_case) : root_(std::move(root)) {
  std::error_code ec;
  std::filesystem::create_directories(root_ / "plots", ec);
  if (ec) throw core::RuntimeError(fmt::format("{}: cannot create the run folder: {}", root_.string(), ec.message()));
  write_atomic(root_ / "case.resolved.toml", resolved_case.to_toml());
  core::add_log_file(root_ / "log.txt");
}

RunFolder::~RunFolder() { core::close_log_file(); }

std::filesystem::path default_run_folder(const std::filesystem::path& case_file, const std::string& out_override) {
  if (!out_override.empty()) return out_override;
  return std::filesystem::path("out") / case_file.stem();
}

}  // namespace bfsi::io
