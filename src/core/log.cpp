// Logging with levels and module names (spdlog), to the terminal and to a run's log.txt.
#include "core/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <mutex>

namespace bfsi::core {
namespace {

struct LogState {
  std::mutex mutex;
  std::shared_ptr<spdlog::sinks::dist_sink_mt> sinks = std::make_shared<spdlog::sinks::dist_sink_mt>();
  std::shared_ptr<spdlog::sinks::sink> terminal;
  std::shared_ptr<spdlog::sinks::sink> file;

  LogState() {
    terminal = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    terminal->set_pattern("%^[%n] %v%$");
    terminal->set_level(spdlog::level::info);
    sinks->add_sink(terminal);
  }
};

LogState& state() {
  static LogState instance;
  return instance;
}

}  // namespace

void set_verbosity(Verbosity verbosity) {
  const auto level = verbosity == Verbosity::quiet     ? spdlog::level::warn
                     : verbosity == Verbosity::verbose ? spdlog::level::debug
                                                       : spdlog::level::info;
  state().terminal->set_level(level);
}

void add_log_file(const std::filesystem::path& path, bool append) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.file) s.sinks->remove_sink(s.file);
  s.file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path.string(), !append);
  s.file->set_pattern("%Y-%m-%d %H:%M:%S.%e %-7l [%n] %v");
  s.file->set_level(spdlog::level::debug);
  s.sinks->add_sink(s.file);
}

void close_log_file() {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (!s.file) return;
  s.file->flush();
  s.sinks->remove_sink(s.file);
  s.file.reset();
}

std::shared_ptr<spdlog::logger> logger(const std::string& module) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (auto existing = spdlog::get(module)) return existing;
  auto created = std::make_shared<spdlog::logger>(module, s.sinks);
  created->set_level(spdlog::level::debug);
  created->flush_on(spdlog::level::info);
  spdlog::register_logger(created);
  return created;
}

}  // namespace bfsi::core
