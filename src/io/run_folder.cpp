// A run's output folder: case.resolved.toml, log.txt, history.csv, summary.json, plots/.
#include "io/run_folder.hpp"

#include <fmt/format.h>

#include <atomic>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/files.hpp"

namespace bfsi::io {
namespace {

// Library callers (benchmarks, tests) re-run into one folder: replace. The bfsi command sets refuse
// unless --force is given.
std::atomic<ExistingRun> g_policy{ExistingRun::replace};

}  // namespace

void set_existing_run_policy(ExistingRun policy) {
  g_policy = policy;
}
ExistingRun existing_run_policy() {
  return g_policy;
}

bool holds_run(const std::filesystem::path& root) {
  std::error_code ec;
  return std::filesystem::exists(root / "case.resolved.toml", ec) || std::filesystem::exists(root / "summary.json", ec);
}

void check_run_folder(const std::filesystem::path& root, ExistingRun policy) {
  std::error_code ec;
  if (std::filesystem::exists(root, ec) && !std::filesystem::is_directory(root, ec)) {
    throw core::InputError(
        fmt::format("{}: the run folder is a file; choose another folder with --out DIR", root.string()));
  }
  if (policy == ExistingRun::refuse && holds_run(root)) {
    throw core::InputError(fmt::format(
        "{}: the folder holds the results of an earlier run (summary.json, case.resolved.toml); they are kept: "
        "choose another folder with --out DIR, or replace them with --force",
        root.string()));
  }
}

RunFolder::RunFolder(std::filesystem::path root, const Case& resolved_case, ExistingRun policy)
    : root_(std::move(root)), resumed_(policy == ExistingRun::resume) {
  check_run_folder(root_, policy);
  std::error_code ec;
  // Only a folder that holds a bfsi run is removed: --force never deletes a folder of other files.
  if (policy == ExistingRun::replace && holds_run(root_)) {
    std::filesystem::remove_all(root_, ec);
    if (ec)
      throw core::RuntimeError(fmt::format("{}: cannot remove the earlier run: {}", root_.string(), ec.message()));
  }
  std::filesystem::create_directories(root_ / "plots", ec);
  if (ec) throw core::RuntimeError(fmt::format("{}: cannot create the run folder: {}", root_.string(), ec.message()));
  write_atomic(root_ / "case.resolved.toml", resolved_case.to_toml());
  core::add_log_file(root_ / "log.txt", resumed_);
}

RunFolder::~RunFolder() {
  core::close_log_file();
}

std::filesystem::path default_run_folder(const std::filesystem::path& case_file, const std::string& out_override) {
  if (!out_override.empty()) return out_override;
  return std::filesystem::path("out") / case_file.stem();
}

}  // namespace bfsi::io
