// Every case of cases/fv runs through `bfsi flow`, shortened; a continued unsteady run (--restart) equals
// the uninterrupted one; an interrupted run (SIGINT) keeps its results and a checkpoint and continues.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../support/bfsi_process.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bfsi_fv_cases_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json summary_of(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  return nlohmann::json::parse(in);
}

bfsi::testing::ProcessResult flow(const std::string& args, const fs::path& dir) {
  return bfsi::testing::run_process(BFSI_EXECUTABLE, "--quiet flow " + args, dir / "err.txt");
}

std::string source(const std::string& file) {
  return std::string(BFSI_SOURCE_DIR) + "/" + file;
}

}  // namespace

TEST(FvCases, EveryShippedCaseRunsShortened) {
  const fs::path dir = scratch("all");
  // Shortened: a few iterations (steady) or steps (unsteady), and the coarse level of the NACA family.
  const std::string shorten = " --set fluid.fv.time.max_iterations=4 --set fluid.fv.time.first_order_iterations=2";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(source("cases/fv"))) {
    if (entry.path().extension() != ".toml") continue;
    const std::string name = entry.path().stem().string();
    std::ifstream text(entry.path());
    const std::string content((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
    if (content.find("[fluid.fv") == std::string::npos) {
      // A mesh case (bfsi mesh).
      const auto r =
          bfsi::testing::run_process(BFSI_EXECUTABLE, "--quiet mesh " + entry.path().string(), dir / "err.txt");
      EXPECT_EQ(r.code, 0) << name << ": " << r.err;
      ++n;
      continue;
    }
    std::string extra = shorten;
    // Unsteady cases (a physical time step) run two steps, steady ones four iterations.
    const bool unsteady = content.find("\ntime_step") != std::string::npos;
    if (unsteady) extra += " --set fluid.fv.time.steps=2";
    if (name.rfind("naca0012", 0) == 0) extra += " --set mesh.naca0012.refinement=0";
    if (name.rfind("schaefer_turek", 0) == 0)
      extra += " --set mesh.channel_cylinder.size=0.04 --set mesh.channel_cylinder.cylinder_size=0.01";
    const fs::path out = dir / name;
    const auto r = flow(entry.path().string() + " --out " + out.string() + extra, dir);
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    const auto s = summary_of(out);
    EXPECT_EQ(s["status"], "completed") << name;
    EXPECT_TRUE(std::isfinite(s["cd"].get<double>())) << name;
    EXPECT_TRUE(fs::exists(out / "checkpoint.bin")) << name;
    EXPECT_TRUE(fs::exists(out / "fields" / "flow.pvd")) << name;
    ++n;
  }
  EXPECT_GE(n, 6);
  fs::remove_all(dir);
}

TEST(FvCases, RestartContinuesTheRunBitwise) {
  // 2 + 2 dual-time steps with --restart equal 4 steps in one run (same thread count).
  const fs::path dir = scratch("restart");
  const std::string base = source("cases/fv/cylinder_low_mach.toml") +
                           " --set fluid.fv.time.scheme=bdf2 --set fluid.fv.time.time_step=2e-4"
                           " --set fluid.fv.time.inner_iterations=4 --set fluid.fv.threads=1"
                           " --set fluid.fv.output.probes=[0.3,0.2,0.0]";
  ASSERT_EQ(flow(base + " --set fluid.fv.time.steps=4 --out " + (dir / "whole").string(), dir).code, 0);
  ASSERT_EQ(flow(base + " --set fluid.fv.time.steps=2 --out " + (dir / "split").string(), dir).code, 0);
  // At its last step already: asking for no more steps is an input error.
  const auto again = flow(base + " --set fluid.fv.time.steps=2 --restart " + (dir / "split").string(), dir);
  EXPECT_EQ(again.code, 2) << again.err;
  EXPECT_NE(again.err.find("raise fluid.fv.time.steps"), std::string::npos) << again.err;
  const auto r = flow(base + " --set fluid.fv.time.steps=4 --restart " + (dir / "split").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto whole = summary_of(dir / "whole"), split = summary_of(dir / "split");
  EXPECT_EQ(split["steps"], 4);
  EXPECT_EQ(whole["cl"].get<double>(), split["cl"].get<double>());
  EXPECT_EQ(whole["cd"].get<double>(), split["cd"].get<double>());
  EXPECT_EQ(whole["probes"][0]["p"].get<double>(), split["probes"][0]["p"].get<double>());
  // The continued run appended its steps to the history of the first part: a header and 4 rows.
  std::ifstream history(dir / "split" / "history.csv");
  int lines = 0;
  for (std::string line; std::getline(history, line);) ++lines;
  EXPECT_EQ(lines, 5);
  // A folder without a checkpoint is an input error naming it.
  const auto missing = flow(base + " --set fluid.fv.time.steps=4 --restart " + (dir / "nothing").string(), dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("checkpoint.bin"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

TEST(FvCases, SigintStopsAFlowRunWithFieldsSummaryAndCheckpoint) {
  // A long unsteady run, interrupted once a few steps are in its history; it continues with --restart.
  const fs::path dir = scratch("interrupt");
  const fs::path out = dir / "run";
  const pid_t pid = bfsi::testing::start_process(
      BFSI_EXECUTABLE,
      {"-q", "flow", source("cases/fv/cylinder_low_mach.toml"), "--set", "fluid.fv.time.scheme=bdf2", "--set",
       "fluid.fv.time.time_step=2e-4", "--set", "fluid.fv.time.inner_iterations=3", "--set",
       "fluid.fv.time.steps=100000", "--out", out.string()},
      dir / "output.txt");
  ASSERT_GT(pid, 0);
  auto rows = [&] {
    std::ifstream in(out / "history.csv");
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  };
  for (int i = 0; i < 1200 && rows() < 4; ++i) usleep(50000);
  kill(pid, SIGINT);
  EXPECT_EQ(bfsi::testing::wait_process(pid), 128 + SIGINT);
  const auto s = summary_of(out);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["signal"], SIGINT);
  const int steps = s["steps"];
  EXPECT_GE(steps, 3);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_TRUE(fs::exists(out / "fields" / "flow.pvd"));
  EXPECT_EQ(rows(), steps + 1);  // every finished step is in the history
  // The interrupted run continues where it stopped.
  const auto r = flow(source("cases/fv/cylinder_low_mach.toml") +
                          " --set fluid.fv.time.scheme=bdf2 --set fluid.fv.time.time_step=2e-4"
                          " --set fluid.fv.time.inner_iterations=3 --set fluid.fv.time.steps=" +
                          std::to_string(steps + 2) + " --restart " + out.string(),
                      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(summary_of(out)["steps"], steps + 2);
  EXPECT_EQ(rows(), steps + 3);
  fs::remove_all(dir);
}
