// Campaigns and studies as a user runs them: a campaign killed half way resumes without losing or
// repeating finished runs, a failing run is recorded with its error and does not stop the others.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/bfsi_process.hpp"
#include "io/files.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_campaign_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Writes a 2^2 campaign over the capsule with short runs; `extra` is appended to [campaign].
fs::path write_campaign(const fs::path& dir, const std::string& factor_b, const std::string& extra = "") {
  const std::string base = std::string(BFSI_SOURCE_DIR) + "/cases/capsule/with_strip.toml";
  std::ofstream(dir / "campaign.toml")
      << "[campaign]\nbase = \"" << base << "\"\n"
      << "set = [\"simulation.end_time=0.3\", \"simulation.analysis_start=0.1\"]\nresponses = [\"theta_max_deg\"]\n"
      << "model = \"linear\"\nnominal = false\n"
      << extra << "[[campaign.factor]]\nname = \"L\"\nkey = \"strip.length\"\nlow = 0.36\nhigh = 0.54\n"
      << factor_b;
  return dir / "campaign.toml";
}

pid_t spawn(const std::vector<std::string>& arguments, const fs::path& output) {
  const pid_t pid = bfsi::testing::start_process(BFSI_EXECUTABLE, arguments, output);
  EXPECT_GT(pid, 0);
  return pid;
}

int wait_for(pid_t pid) {
  return bfsi::testing::wait_process(pid);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int finished_runs(const fs::path& out) {
  int n = 0;
  if (!fs::exists(out / "runs")) return 0;
  for (const auto& run : fs::directory_iterator(out / "runs")) n += fs::exists(run.path() / "summary.json") ? 1 : 0;
  return n;
}

TEST(Campaign, KilledHalfWayResumesWithoutLosingRuns) {
  const auto dir = scratch("resume");
  const auto file = write_campaign(
      dir, "[[campaign.factor]]\nname = \"W\"\nkey = \"strip.width\"\nlow = 0.016\nhigh = 0.024\n", "replicates = 2\n");
  const auto out = dir / "out";
  const pid_t first = spawn({"doe", "run", file.string(), "--out", out.string(), "--jobs", "1"}, dir / "first.txt");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (finished_runs(out) < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(-first, SIGKILL);
  wait_for(first);
  const int before = finished_runs(out);
  ASSERT_GE(before, 3);
  ASSERT_LT(before, 8) << "the campaign finished before it could be interrupted";
  EXPECT_FALSE(fs::exists(out / "results.csv"));

  const pid_t second = spawn({"doe", "run", file.string(), "--out", out.string(), "--jobs", "2"}, dir / "second.txt");
  ASSERT_EQ(wait_for(second), 0) << slurp(dir / "second.txt");
  EXPECT_NE(slurp(dir / "second.txt").find("finished before, skipped"), std::string::npos) << slurp(dir / "second.txt");
  const auto results = bfsi::io::CsvTable::read(out / "results.csv");
  ASSERT_EQ(results.n_rows(), 8u);
  for (std::size_t r = 0; r < results.n_rows(); ++r) EXPECT_EQ(results.cell(r, results.column("status")), "ok");
  EXPECT_TRUE(fs::exists(out / "analysis" / "theta_max_deg" / "analysis.txt"));
  EXPECT_TRUE(fs::exists(out / "report.md"));
}

TEST(Campaign, AFailedRunIsRecordedAndTheOthersGoOn) {
  const auto dir = scratch("failure");
  // body.max_iterations = 1 cannot converge the body-strip step: those runs fail at run time.
  const auto file =
      write_campaign(dir, "[[campaign.factor]]\nname = \"N\"\nkey = \"body.max_iterations\"\nlevels = [1, 30]\n",
                     "design = \"general_factorial\"\n");
  const auto out = dir / "out";
  const pid_t pid = spawn({"doe", "run", file.string(), "--out", out.string()}, dir / "output.txt");
  EXPECT_EQ(wait_for(pid), 1) << slurp(dir / "output.txt");
  const auto results = bfsi::io::CsvTable::read(out / "results.csv");
  ASSERT_EQ(results.n_rows(), 4u);
  int ok = 0, failed = 0;
  for (std::size_t r = 0; r < results.n_rows(); ++r) {
    const std::string& status = results.cell(r, results.column("status"));
    ok += status == "ok" ? 1 : 0;
    failed += status.rfind("failed: ", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(ok, 2);
  EXPECT_EQ(failed, 2);
}

}  // namespace
