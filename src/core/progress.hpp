// Progress display for long loops: a live bar on a terminal, periodic plain lines otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace bfsi::core {

/// Shows how far a loop of `total` units has come, with elapsed time and an ETA.
/// On a terminal it redraws one line at most ten times a second; otherwise (a pipe, CI) it writes
/// a plain line at every tenth of the work or every `plain_interval_s` seconds, whichever is sooner.
class Progress {
 public:
  Progress(std::string label, std::size_t total, std::FILE* stream = stderr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records that `done` of `total` units are finished; `detail` is shown after the bar.
  void update(std::size_t done, const std::string& detail = "");
  /// Closes the bar (called by the destructor if not before).
  void finish();

  /// Disables every progress display (the CLI's --quiet).
  static void set_enabled(bool enabled);
  /// Renders the bar text for `done` of `total` after `elapsed_s` seconds (exposed for tests).
  static std::string render(const std::string& label, std::size_t done, std::size_t total, double elapsed_s,
                            const std::string& detail, int bar_width);

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::size_t total_;
  std::FILE* stream_;
  bool terminal_;
  bool finished_ = false;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  std::size_t last_plain_decile_ = 0;
  std::size_t last_done_ = 0;
  double plain_interval_s_ = 30.0;
};

/// Formats seconds as "12.3s", "4m05s" or "1h02m".
std::string format_duration(double seconds);

}  // namespace bfsi::core
