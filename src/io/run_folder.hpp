// A run's output folder: case.resolved.toml, log.txt, history.csv, summary.json, plots/.
#pragma once

#include <filesystem>
#include <string>

#include "io/schema.hpp"

namespace bfsi::io {

/// What a new run does with a folder that already holds another run's results.
enum class ExistingRun {
  refuse,   ///< stop with an input error naming --force and --out; the old results stay intact
  replace,  ///< delete the old run's folder first (--force)
  resume,   ///< keep it: the same run continues there (bfsi flow --restart DIR)
};

/// The process-wide choice for folders that hold an earlier run, like the verbosity a command-line
/// flag sets once for the whole process. The default is replace (library callers re-running into
/// one folder); every bfsi command sets refuse, or replace with --force.
void set_existing_run_policy(ExistingRun policy);
ExistingRun existing_run_policy();

/// True if `root` holds the results of a run (its case.resolved.toml or summary.json).
bool holds_run(const std::filesystem::path& root);

/// Throws core::InputError if `root` holds another run and `policy` is refuse: call it before a long
/// preparation so that a refused run costs nothing. A folder without a run (absent, empty, or with
/// other files only) is fine.
void check_run_folder(const std::filesystem::path& root, ExistingRun policy = existing_run_policy());

/// The folder of one run. Creating it checks the folder (check_run_folder; with replace, removes the
/// old run), makes it and plots/, writes the resolved case and starts copying every log message to
/// log.txt; destroying it stops the copy. Campaigns and studies, which resume by re-running only
/// unfinished runs, empty an unfinished run's folder themselves before running it again.
class RunFolder {
 public:
  RunFolder(std::filesystem::path root, const Case& resolved_case, ExistingRun policy = existing_run_policy());
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path file(const std::string& name) const { return root_ / name; }
  std::filesystem::path plots() const { return root_ / "plots"; }
  /// True if the folder was opened to continue the run in it (ExistingRun::resume): its log.txt is
  /// appended to, and a `bfsi run` restarts from its checkpoint.
  bool resumed() const { return resumed_; }

 private:
  std::filesystem::path root_;
  bool resumed_ = false;
};

/// out/<case file stem>, or `out_override` when given (the CLI's --out).
std::filesystem::path default_run_folder(const std::filesystem::path& case_file, const std::string& out_override);

}  // namespace bfsi::io
