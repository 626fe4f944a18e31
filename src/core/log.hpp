// Logging with levels and module names (spdlog), to the terminal and to a run's log.txt.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <string>

namespace bfsi::core {

enum class Verbosity { quiet, normal, verbose };

/// Sets the level of terminal output for every logger (quiet: warnings and errors only).
void set_verbosity(Verbosity verbosity);

/// Also writes every message of every logger, at debug level and above, to `path` (a run's log.txt),
/// after its earlier lines with `append` (a continued run).
void add_log_file(const std::filesystem::path& path, bool append = false);

/// Stops writing to the log file added last.
void close_log_file();

/// The logger of one module ("strip", "coupling", "doe", ...), created on first use.
std::shared_ptr<spdlog::logger> logger(const std::string& module);

}  // namespace bfsi::core
