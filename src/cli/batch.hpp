// Runs many cases in parallel, each as its own `bfsi run` process in its own run folder: one
// failing or crashing run cannot take the others down, each keeps its log, and a batch that is
// interrupted resumes by skipping the runs whose folder already holds a finished summary and by
// continuing unfinished runs from their checkpoints.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "io/schema.hpp"

namespace bfsi::cli {

/// One run of a batch: `bfsi run case_file --set overrides... --out folder`.
struct BatchJob {
  std::string case_file;
  std::vector<std::string> overrides;
  std::filesystem::path folder;
};

struct BatchResult {
  bool ok = false;         ///< summary.json says status ok
  bool skipped = false;    ///< finished before (resumed batch): not run again
  std::string error;       ///< the run's error line when it failed
  nlohmann::json summary;  ///< the run's summary.json (empty if it wrote none)
};

/// Runs the jobs, at most `jobs` at a time (0: one per core), with a progress display.
std::vector<BatchResult> run_batch(const std::vector<BatchJob>& batch, int jobs, const std::string& label);

/// True if `folder` holds a summary of a finished run of exactly this job (same case file and overrides).
bool finished_before(const BatchJob& job);

/// The resolved text (every default filled in) of a study or campaign file `loaded` from `file`, as
/// kept in its output folder `root`: `name_key` set to the file's stem when empty, and `base_key` (the
/// base case, relative to `file`) rewritten relative to `root`, so that the report shows the base case
/// as seen from its folder and the resolved file runs again from there.
std::string resolved_for_folder(const io::Case& loaded, const std::string& file, const std::string& name_key,
                                const std::string& base_key, const std::filesystem::path& root);
/// True if `folder` holds a checkpoint from which this job's run can continue (bfsi run --restart):
/// an unfinished run (interrupted, killed) of the same case and overrides.
bool continues_from_checkpoint(const BatchJob& job);

}  // namespace bfsi::cli
