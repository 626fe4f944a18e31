// Checkpoints of `bfsi run`: the whole state of a coupled run (body, strips, fluid, coupling scheme,
// the scenario's running responses), written every N steps or T seconds of wall time, at the end and
// at an interruption, and read back by `bfsi run CASE --restart DIR` (docs/coupling.md, section 7).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "io/schema.hpp"

namespace bfsi::sim {

/// The checkpoint of a run, in its run folder.
inline constexpr const char* kRunCheckpoint = "checkpoint.bin";

/// Declares [simulation.checkpoint].
void declare_checkpoint_schema(io::Schema& schema);

/// The running responses of a scenario (peaks, sums, the series it analyses at the end), by reference:
/// listed once, saved and restored together.
class RunState {
 public:
  RunState& add(double& value) { return push(&value); }
  RunState& add(long& value) { return push(&value); }
  RunState& add(std::vector<double>& values) { return push(&values); }
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  using Item = std::variant<double*, long*, std::vector<double>*>;
  RunState& push(Item item) {
    items_.push_back(item);
    return *this;
  }
  std::vector<Item> items_;
};

/// The keys of a case as `key = value` lines, without those a restart may change (any *.end_time and
/// simulation.checkpoint.*): what a checkpoint records to recognise its case.
std::string case_fingerprint(const io::Case& config);

/// Why the checkpoint `file` cannot continue a run of `config` ("" if it can): another case (the first
/// key that differs), another kind of file, a corrupt or truncated one.
std::string checkpoint_mismatch(const io::Case& config, const std::filesystem::path& file);

/// Why `bfsi run` cannot continue a run of `config` from the checkpoint in `folder` ("" if it can): its
/// scenario writes none, there is none, it is of another case or not a checkpoint, or it is at or past
/// the case's last step (end_time not raised). Reads only the checkpoint's header.
std::string restart_refusal(const io::Case& config, const std::filesystem::path& folder);

/// The checkpoints of one run. The outputs it is given (history.csv, ...) are streamed by the run;
/// a checkpoint records their sizes, and a restart cuts them back to those sizes (rows a killed run
/// wrote after its last checkpoint) before the run appends to them.
class RunCheckpoints {
 public:
  using Save = std::function<void(io::CheckpointWriter&)>;
  using Load = std::function<void(io::CheckpointReader&)>;

  /// A folder opened to be continued (io::ExistingRun::resume: bfsi run --restart) is restarted from.
  RunCheckpoints(const io::Case& config, const io::RunFolder& folder, std::vector<std::string> outputs);

  bool restarting() const { return restart_; }
  /// Reads the checkpoint (throws core::InputError naming the file and the reason if it is not one of
  /// this case, or if it is at or past the last step), cuts the outputs back and calls `load` with the
  /// state; returns the step it holds.
  long restore(long n_steps, const Load& load);
  /// After step `step`: writes a checkpoint when one is due (simulation.checkpoint.every_steps, or
  /// every_seconds of wall time since the last) or `always` (the last step, an interruption).
  void after_step(long step, double time, bool always, const Save& save);
  /// Writes one now.
  void write(long step, double time, const Save& save);
  /// Why a checkpoint written now could not be continued from ("" if it can): recorded in its header,
  /// so that `bfsi run --restart` refuses it before it touches the run folder. (No model needs it now: a
  /// re-meshed finite-volume run saves its mesh.)
  void set_refusal(std::function<std::string()> why) { refusal_ = std::move(why); }

 private:
  const io::Case& config_;
  std::filesystem::path file_;
  std::filesystem::path root_;
  std::vector<std::string> outputs_;
  bool restart_ = false;
  long every_steps_ = 0;
  double every_seconds_ = 0.0;
  std::function<std::string()> refusal_;
  long last_step_ = -1;
  std::chrono::steady_clock::time_point last_time_;
};

}  // namespace bfsi::sim
