// Runs many cases in parallel, each as its own `bfsi run` process in its own run folder.
#include "cli/batch.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstring>
#include <fstream>
#include <map>
#include <thread>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "io/files.hpp"
#include "sim/case_schema.hpp"
#include "sim/run_checkpoint.hpp"

extern char** environ;

namespace bfsi::cli {
namespace {

std::filesystem::path self_executable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw core::RuntimeError("cannot find the bfsi executable (/proc/self/exe)");
  return path;
}

nlohmann::json read_summary(const std::filesystem::path& folder) {
  const auto path = folder / "summary.json";
  if (!std::filesystem::exists(path)) return {};
  try {
    return io::read_json(path);
  } catch (const core::InputError&) {
    return {};
  }
}

std::string last_error_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0) last = line.substr(7);
  }
  return last;
}

pid_t spawn(const std::filesystem::path& exe, const BatchJob& job, bool resume) {
  // The folder belongs to the batch and holds no finished run of this job (those are skipped): an
  // unfinished run with a checkpoint of this job continues from it (bfsi run --restart); any other
  // earlier attempt is cleared so that its results cannot mix with the new run's.
  std::error_code ec;
  if (!resume) std::filesystem::remove_all(job.folder, ec);
  std::filesystem::create_directories(job.folder, ec);
  std::vector<std::string> args = {exe.string(), "--quiet", "run", job.case_file};
  for (const char* option : {resume ? "--restart" : "--out"}) {
    args.emplace_back(option);
    args.push_back(job.folder.string());
  }
  for (const auto& o : job.overrides) {
    args.emplace_back("--set");
    args.push_back(o);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string output = (job.folder / "output.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int status = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) throw core::RuntimeError(fmt::format("cannot start a run: {}", std::strerror(status)));
  return pid;
}

}  // namespace

bool continues_from_checkpoint(const BatchJob& job) {
  std::error_code ec;
  if (!std::filesystem::exists(job.folder / sim::kRunCheckpoint, ec)) return false;
  try {
    const io::Case config = sim::case_schema().load_file(job.case_file, job.overrides);
    const std::string refusal = sim::restart_refusal(config, job.folder);
    if (!refusal.empty()) core::logger("batch")->info("{}: starts again: {}", job.folder.string(), refusal);
    return refusal.empty();
  } catch (const std::exception&) {
    return false;  // the run itself reports a bad case
  }
}

bool finished_before(const BatchJob& job) {
  const auto summary = read_summary(job.folder);
  if (!summary.is_object() || summary.value("status", "") != "ok") return false;
  if (summary.value("case_file", "") != job.case_file) return false;
  return summary.value("overrides", std::vector<std::string>{}) == job.overrides;
}

std::vector<BatchResult> run_batch(const std::vector<BatchJob>& batch, int jobs, const std::string& label) {
  auto log = core::logger("batch");
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto exe = self_executable();
  std::vector<BatchResult> results(batch.size());
  std::vector<std::size_t> pending;
  std::size_t done = 0;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (finished_before(batch[i])) {
      results[i] = {true, true, "", read_summary(batch[i].folder)};
      ++done;
    } else {
      pending.push_back(i);
    }
  }
  if (done > 0) log->info("{}: {} of {} runs finished before, skipped", label, done, batch.size());

  core::Progress progress(label, batch.size());
  progress.update(done);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::size_t failed = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t index = pending[next++];
      const bool resume = continues_from_checkpoint(batch[index]);
      if (resume) log->info("{}: continues from its checkpoint", batch[index].folder.string());
      running[spawn(exe, batch[index], resume)] = index;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw core::RuntimeError("batch: waiting for runs failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t index = it->second;
    running.erase(it);
    BatchResult& result = results[index];
    result.summary = read_summary(batch[index].folder);
    result.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && result.summary.value("status", "") == "ok";
    if (!result.ok) {
      ++failed;
      result.error = last_error_line(batch[index].folder / "output.txt");
      if (result.error.empty()) {
        result.error = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                                           : fmt::format("exit code {}", WEXITSTATUS(status));
      }
      log->warn("{}: run {} failed: {}", label, batch[index].folder.string(), result.error);
    }
    progress.update(++done, failed ? fmt::format("{} failed", failed) : "");
  }
  progress.finish();
  return results;
}

std::string resolved_for_folder(const io::Case& loaded, const std::string& file, const std::string& name_key,
                                const std::string& base_key, const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  const auto quoted = [](const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  };
  const fs::path base = fs::path(loaded.string(base_key));
  fs::path shown = base;
  if (base.is_relative()) {
    const fs::path absolute = fs::absolute(fs::path(file).parent_path() / base).lexically_normal();
    shown = absolute.lexically_relative(fs::absolute(root).lexically_normal());
    if (shown.empty()) shown = absolute;
  }
  std::vector<std::string> sets = {base_key + "=" + quoted(shown.generic_string())};
  if (loaded.string(name_key).empty()) sets.push_back(name_key + "=" + quoted(fs::path(file).stem().string()));
  return loaded.schema().load_text(loaded.to_toml(), file, sets).to_toml();
}

}  // namespace bfsi::cli
