// Restart of `bfsi run` with the finite-volume fluid (capsule with its strip in a coarse 2D mesh, the
// regression case capsule_strip_fv_short; the flap behind a square, scenario fsi): 2N steps equal N steps
// + restart + N steps bitwise; a run that has re-meshed is refused with one line.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/bfsi_process.hpp"

namespace {

namespace fs = std::filesystem;
using Result = bfsi::testing::ProcessResult;

const std::string kCase = std::string(BFSI_SOURCE_DIR) + "/cases/capsule/with_strip_fv.toml";
const std::string kShort =
    " --set fluid.fv.threads=1 --set mesh.capsule_strip.body_size=0.02 --set mesh.capsule_strip.plate_size=0.008"
    " --set mesh.capsule_strip.size=1.0 --set fluid.fv.time.max_iterations=60 --set simulation.flow_fields=2"
    " --set simulation.snapshots=0 --set simulation.analysis_start=0";

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_restart_fv_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Result run(const fs::path& dir, const std::string& arguments) {
  return bfsi::testing::run_process(BFSI_EXECUTABLE, "-q " + arguments, dir / "stderr.txt");
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// `base` run to `end` in one go (dir/full) and to `half`, then restarted to `end` (dir/split): the same
/// history, coupling statistics and responses, bitwise.
void expect_split_equals_whole(const fs::path& dir, const std::string& base, const std::string& half,
                               const std::string& end) {
  ASSERT_EQ(run(dir, base + " --set simulation.end_time=" + end + " --out " + (dir / "full").string()).code, 0)
      << slurp(dir / "stderr.txt");
  ASSERT_EQ(run(dir, base + " --set simulation.end_time=" + half + " --out " + (dir / "split").string()).code, 0);
  const Result rest = run(dir, base + " --set simulation.end_time=" + end + " --restart " + (dir / "split").string());
  ASSERT_EQ(rest.code, 0) << rest.err;
  for (const char* file : {"history.csv", "coupling.csv"}) {
    EXPECT_TRUE(slurp(dir / "full" / file) == slurp(dir / "split" / file)) << file;
  }
  const auto responses = [](const fs::path& f) {
    return nlohmann::json::parse(slurp(f / "summary.json"))["responses"];
  };
  EXPECT_EQ(responses(dir / "full").dump(), responses(dir / "split").dump());
}

TEST(RestartFv, CapsuleWithStripIsBitwise) {
  const auto dir = scratch("capsule");
  const std::string base = "run " + kCase + kShort;
  expect_split_equals_whole(dir, base, "0.002", "0.004");
  EXPECT_TRUE(fs::exists(dir / "split" / "fields" / "flow.pvd"));
}

TEST(RestartFv, FlapBehindASquareIsBitwise) {
  // Scenario fsi: the nonlinear plate in the channel flow (the regression case flap_fsi_short), 4 + 4 steps.
  const auto dir = scratch("flap");
  const std::string base =
      "run " + std::string(BFSI_SOURCE_DIR) +
      "/cases/fsi/flap_square.toml --set fluid.fv.threads=1 --set mesh.square_flap.size=0.016"
      " --set mesh.square_flap.plate_size=0.0012 --set mesh.square_flap.body_size=0.002"
      " --set fluid.fv.time.max_iterations=60 --set fluid.fv.time.first_order_iterations=60"
      " --set simulation.flow_fields=0 --set simulation.snapshots=0 --set simulation.analysis_start=0";
  expect_split_equals_whole(dir, base, "0.008", "0.016");
}

TEST(RestartFv, ARemeshedRunIsRefused) {
  const auto dir = scratch("remeshed");
  const std::string base = "run " + kCase + kShort + " --set fluid.fv.remesh.every=1";
  const auto folder = dir / "run";
  ASSERT_EQ(run(dir, base + " --set simulation.end_time=0.002 --out " + folder.string()).code, 0)
      << slurp(dir / "stderr.txt");
  const Result r = run(dir, base + " --set simulation.end_time=0.004 --restart " + folder.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("re-meshed run cannot be continued"), std::string::npos) << r.err;
}

}  // namespace
