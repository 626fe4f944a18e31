// Restart of `bfsi run` with the finite-volume fluid (capsule with its strip in a coarse 2D mesh, the
// regression case capsule_strip_fv_short; the flap behind a square, scenario fsi): 2N steps equal N steps
// + restart + N steps bitwise, also for a run that re-meshes before and after its checkpoint (the mesh of
// the last re-meshing is in the checkpoint), with the same series of flow and geometry frames.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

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

/// The lines of a CSV without its last column (remesh.csv: the wall time of each re-meshing).
std::string without_last_column(const std::string& text) {
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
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

/// Scenario fsi: the nonlinear plate in the channel flow (the regression case flap_fsi_short).
const std::string kFlap =
    "run " + std::string(BFSI_SOURCE_DIR) +
    "/cases/fsi/flap_square.toml --set fluid.fv.threads=1 --set mesh.square_flap.size=0.016"
    " --set mesh.square_flap.plate_size=0.0012 --set mesh.square_flap.body_size=0.002"
    " --set fluid.fv.time.max_iterations=60 --set fluid.fv.time.first_order_iterations=60"
    " --set simulation.flow_fields=0 --set simulation.snapshots=0 --set simulation.analysis_start=0";

TEST(RestartFv, FlapBehindASquareIsBitwise) {
  // 4 + 4 steps.
  const auto dir = scratch("flap");
  expect_split_equals_whole(dir, kFlap, "0.008", "0.016");
}

TEST(RestartFv, ARemeshedFlapIsBitwise) {
  // Re-meshed every 3 steps (the regression case flap_remesh_short re-meshes every step): before step 4,
  // one step before the checkpoint at step 4, and before step 7, 3 steps after the last re-meshing,
  // counted across the restart.
  const auto dir = scratch("flap_remeshed");
  expect_split_equals_whole(dir, kFlap + " --set fluid.fv.remesh.every=3", "0.008", "0.016");
  for (const char* run : {"full", "split"}) {
    EXPECT_EQ(nlohmann::json::parse(slurp(dir / run / "summary.json"))["responses"]["remeshing"]["count"], 2) << run;
  }
  EXPECT_EQ(without_last_column(slurp(dir / "full" / "remesh.csv")),
            without_last_column(slurp(dir / "split" / "remesh.csv")));
}

/// Every file of `a`/fields equals its namesake in `b`/fields (the same names): the series' .pvd, the
/// frames and frames.csv. Returns how many files there are.
std::size_t expect_same_fields(const fs::path& a, const fs::path& b) {
  std::vector<std::string> names, others;
  for (const auto& e : fs::directory_iterator(a / "fields")) names.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(b / "fields")) others.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::sort(others.begin(), others.end());
  EXPECT_EQ(names, others);
  for (const auto& name : names) {
    EXPECT_TRUE(slurp(a / "fields" / name) == slurp(b / "fields" / name)) << "fields/" << name << " differs";
  }
  return names.size();
}

TEST(RestartFv, ARemeshedRunIsBitwise) {
  // Re-meshed before every step from the second on: once before the checkpoint at step 2, twice after it
  // (the first of those from the checkpoint's mesh). Every step has its frames (4 flow fields over 4
  // steps, 100 geometry frames): the split run's series equal the whole run's.
  const auto dir = scratch("remeshed");
  const std::string base = "run " + kCase + kShort + " --set fluid.fv.remesh.every=1 --set simulation.flow_fields=4";
  expect_split_equals_whole(dir, base, "0.002", "0.004");
  const auto remeshings = [](const fs::path& f) {
    return nlohmann::json::parse(slurp(f / "summary.json"))["responses"]["remeshing"]["count"].get<int>();
  };
  EXPECT_EQ(remeshings(dir / "full"), 3);
  EXPECT_EQ(remeshings(dir / "split"), 3);
  EXPECT_EQ(without_last_column(slurp(dir / "full" / "remesh.csv")),
            without_last_column(slurp(dir / "split" / "remesh.csv")));
  EXPECT_NE(slurp(dir / "split" / "log.txt").find("continuing from"), std::string::npos);
  // flow, body and strip: a .pvd and 5 frames each, and frames.csv.
  EXPECT_EQ(expect_same_fields(dir / "full", dir / "split"), 3u * 6u + 1u);
}

}  // namespace
