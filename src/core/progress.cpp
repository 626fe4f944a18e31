// Progress display for long loops: a live bar on a terminal, periodic plain lines otherwise.
#include "core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace bfsi::core {
namespace {
std::atomic<bool> g_enabled{true};
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  if (seconds < 60) return fmt::format("{:.1f}s", seconds);
  const auto total = static_cast<long>(seconds + 0.5);
  if (total < 3600) return fmt::format("{}m{:02d}s", total / 60, total % 60);
  return fmt::format("{}h{:02d}m", total / 3600, (total % 3600) / 60);
}

Progress::Progress(std::string label, std::size_t total, std::FILE* stream)
    : label_(std::move(label)),
      total_(std::max<std::size_t>(total, 1)),
      stream_(stream),
      terminal_(stream != nullptr && isatty(fileno(stream)) != 0),
      start_(Clock::now()),
      last_draw_(start_) {
  if (!g_enabled) finished_ = true;
}

Progress::~Progress() {
  finish();
}

void Progress::set_enabled(bool enabled) {
  g_enabled = enabled;
}

std::string Progress::render(const std::string& label, std::size_t done, std::size_t total, double elapsed_s,
                             const std::string& detail, int bar_width) {
  total = std::max<std::size_t>(total, 1);
  done = std::min(done, total);
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const double eta = done > 0 ? elapsed_s * (1.0 - fraction) / fraction : NAN;
  std::string bar;
  if (bar_width > 0) {
    const int filled = static_cast<int>(fraction * bar_width);
    bar.reserve(static_cast<std::size_t>(bar_width) + 3);
    bar.push_back('[');
    bar.append(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(bar_width - filled), '.');
    bar.append("] ");
  }
  std::string text = fmt::format("{} {}{:3.0f}% {}/{} elapsed {} eta {}", label, bar, 100.0 * fraction, done, total,
                                 format_duration(elapsed_s), format_duration(eta));
  if (!detail.empty()) text.append("  ").append(detail);
  return text;
}

void Progress::update(std::size_t done, const std::string& detail) {
  if (finished_) return;
  last_done_ = done;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  if (terminal_) {
    if (since_draw < 0.1 && done < total_) return;
    std::fprintf(stream_, "\r\033[K%s", render(label_, done, total_, elapsed, detail, 30).c_str());
    std::fflush(stream_);
    last_draw_ = now;
    return;
  }
  const std::size_t decile = std::min<std::size_t>(10, 10 * done / total_);
  if (decile > last_plain_decile_ || since_draw >= plain_interval_s_) {
    std::fprintf(stream_, "%s\n", render(label_, done, total_, elapsed, detail, 0).c_str());
    std::fflush(stream_);
    last_plain_decile_ = decile;
    last_draw_ = now;
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    std::fprintf(stream_, "\r\033[K%s\n", render(label_, last_done_, total_, elapsed, "", 30).c_str());
    std::fflush(stream_);
  }
}

}  // namespace bfsi::core
