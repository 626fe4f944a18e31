// Test support: runs the bfsi executable as a user would, capturing its exit code, standard output
// and standard error, or starts it in the background to interrupt it; writes input files for it.
// The one runner of test processes: tests do not spawn bfsi by other means.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern char** environ;

namespace bfsi::testing {

struct ProcessResult {
  int code = -1;    ///< exit code; a crash shows as 128 + signal, never 0, 1 or 2
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs `executable arguments` through the shell; standard error goes through `err_file`, which must
/// be private to the calling process (ctest runs tests of one executable in parallel).
inline ProcessResult run_process(const std::string& executable, const std::string& arguments,
                                 const std::filesystem::path& err_file) {
  const std::string command = executable + " " + arguments + " 2>" + err_file.string();
  ProcessResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.out += buffer.data();
  const int status = pclose(pipe);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(err_file);
  result.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return result;
}

/// Starts `executable arguments...` in the background with standard output and error into `output`,
/// in a process group of its own (so that a signal to -pid reaches the runs it starts too); returns
/// its pid, or -1 if it could not be started.
inline pid_t start_process(const std::string& executable, const std::vector<std::string>& arguments,
                           const std::filesystem::path& output) {
  std::vector<std::string> args = {executable};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  const int status = posix_spawn(&pid, executable.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return status == 0 ? pid : -1;
}

/// Waits for a process of start_process; its exit code, or 128 + signal.
inline int wait_process(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Writes `content` byte for byte to dir / name and returns the path.
inline std::string write_file(const std::filesystem::path& dir, const std::string& name, const std::string& content) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << content;
  return path.string();
}

}  // namespace bfsi::testing
