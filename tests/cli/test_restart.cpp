// Restart of `bfsi run` from its checkpoint, as a user meets it: 2N steps equal N steps + restart + N
// steps bitwise (history, coupling statistics, responses), a run killed while it writes a checkpoint
// continues from the previous one and still ends bitwise equal, a checkpoint of another case is refused
// with one line, and a campaign continues its unfinished runs from their checkpoints.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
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

const std::string kCases = std::string(BFSI_SOURCE_DIR) + "/cases/";
const std::string kKill = "BFSI_TEST_KILL_IN_CHECKPOINT";

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_restart_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs bfsi with `arguments`; `environment` ("NAME=value ") goes before the executable.
Result run(const fs::path& dir, const std::string& arguments, const std::string& environment = "") {
  return bfsi::testing::run_process(environment + BFSI_EXECUTABLE, "-q " + arguments, dir / "stderr.txt");
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json responses(const fs::path& folder) {
  return nlohmann::json::parse(slurp(folder / "summary.json"))["responses"];
}

std::string sets(const std::vector<std::string>& keys) {
  std::string text;
  for (const auto& k : keys) text += " --set " + k;
  return text;
}

/// A case to split in two: its file, the keys of the variant tested, its end_time key and the two ends.
struct Split {
  std::string file;
  std::vector<std::string> keys;
  std::string end_key;
  std::string half, full;
  std::vector<std::string> outputs;
};

void expect_same_run(const fs::path& a, const fs::path& b, const Split& s) {
  for (const auto& file : s.outputs) {
    const std::string x = slurp(a / file), y = slurp(b / file);
    EXPECT_FALSE(x.empty()) << file;
    EXPECT_TRUE(x == y) << file << " differs between " << a << " and " << b;
  }
  EXPECT_EQ(responses(a).dump(), responses(b).dump());
}

/// The names of the files in `folder`/fields, sorted.
std::vector<std::string> field_files(const fs::path& folder) {
  std::vector<std::string> names;
  if (!fs::exists(folder / "fields")) return names;
  for (const auto& e : fs::directory_iterator(folder / "fields")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The geometry frames (fields/body.pvd, strip.pvd and their frames) of `a` and `b` are the same files.
void expect_same_frames(const fs::path& a, const fs::path& b) {
  const std::vector<std::string> names = field_files(a);
  EXPECT_FALSE(names.empty());
  EXPECT_EQ(names, field_files(b));
  for (const auto& name : names) {
    EXPECT_TRUE(slurp(a / "fields" / name) == slurp(b / "fields" / name)) << "fields/" << name << " differs";
  }
}

/// The <DataSet .../> lines of a .pvd.
std::vector<std::string> pvd_entries(const fs::path& file) {
  std::vector<std::string> lines;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<DataSet", 0) == 0) lines.push_back(line);
  }
  return lines;
}

/// A geometry frame's file name: body_000060.vtu.
std::string fmt_frame(const std::string& series, long step) {
  std::string digits = std::to_string(step);
  return series + "_" + std::string(6 - digits.size(), '0') + digits + ".vtu";
}

/// The step of a frame's .pvd line (file="body_000012.vtu": 12).
long frame_step(const std::string& entry) {
  const auto underscore = entry.rfind('_');
  return std::stol(entry.substr(underscore + 1, 6));
}

/// 2N steps in one run == N steps, then --restart with end_time raised, N more.
void expect_restart_is_bitwise(const std::string& name, const Split& s) {
  const auto dir = scratch(name);
  const std::string base = s.file + sets(s.keys);
  const Result full =
      run(dir, "run " + base + " --set " + s.end_key + "=" + s.full + " --out " + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.err;
  const Result half =
      run(dir, "run " + base + " --set " + s.end_key + "=" + s.half + " --out " + (dir / "split").string());
  ASSERT_EQ(half.code, 0) << half.err;
  ASSERT_TRUE(fs::exists(dir / "split" / "checkpoint.bin"));
  const Result rest =
      run(dir, "run " + base + " --set " + s.end_key + "=" + s.full + " --restart " + (dir / "split").string());
  ASSERT_EQ(rest.code, 0) << rest.err;
  expect_same_run(dir / "full", dir / "split", s);
  // With a frame at every step of either part (100 frames over at most 200 steps), the series are one.
  expect_same_frames(dir / "full", dir / "split");
  EXPECT_NE(slurp(dir / "split" / "log.txt").find("continuing from"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir / "split" / "summary.json")).value("restarted", false));
}

const std::vector<std::string> kCapsuleOutputs = {"history.csv", "coupling.csv", "strip_shapes.csv"};

Split capsule(std::vector<std::string> keys = {}) {
  // Strip shapes are spread evenly over a run's own steps: none, so that the two parts match one run.
  keys.push_back("simulation.snapshots=0");
  keys.push_back("simulation.analysis_start=0.01");
  return {kCases + "capsule/with_strip.toml", keys, "simulation.end_time", "0.06", "0.12", kCapsuleOutputs};
}

TEST(Restart, CapsuleWithModalStripAndIqnIlsIsBitwise) {
  expect_restart_is_bitwise("capsule", capsule());
}

TEST(Restart, CapsuleWithNonlinearStripAndAitkenIsBitwise) {
  expect_restart_is_bitwise(
      "nonlinear", capsule({"strip.model=nonlinear", "coupling.acceleration=aitken", "coupling.predictor=linear"}));
}

TEST(Restart, CapsuleBodyAloneIsBitwise) {
  expect_restart_is_bitwise("body_alone", {kCases + "capsule/body_alone.toml",
                                           {"simulation.snapshots=0", "simulation.analysis_start=0.01"},
                                           "simulation.end_time",
                                           "0.05",
                                           "0.1",
                                           {"history.csv", "coupling.csv"}});
}

TEST(Restart, VacuumIsBitwise) {
  expect_restart_is_bitwise("vacuum",
                            {kCases + "vacuum/pitch_rate.toml", {}, "vacuum.end_time", "0.05", "0.1", {"history.csv"}});
  expect_restart_is_bitwise(
      "vacuum_planar",
      {kCases + "vacuum/planar_two_strips.toml", {}, "vacuum.end_time", "0.02", "0.04", {"history.csv"}});
}

TEST(Restart, FsiPlateUnderItsWeightIsBitwise) {
  // The Turek-Hron CSM test (scenario fsi, fluid none): the nonlinear plate with a fixed body.
  expect_restart_is_bitwise("csm1", {kCases + "fsi/turek_hron_csm1.toml",
                                     {"simulation.snapshots=0", "simulation.analysis_start=0.01"},
                                     "simulation.end_time",
                                     "0.1",
                                     "0.2",
                                     kCapsuleOutputs});
}

TEST(Restart, KilledWhileWritingACheckpointContinuesFromThePreviousOne) {
  const auto dir = scratch("killed");
  const Split s = capsule();
  const std::string base = kCases + "capsule/with_strip.toml" + sets(s.keys) + " --set simulation.end_time=0.12";
  ASSERT_EQ(run(dir, "run " + base + " --out " + (dir / "full").string()).code, 0);
  // Checkpoints at steps 30, 60, 90: the third write is cut half-way by SIGKILL.
  const auto folder = dir / "killed";
  const std::string periodic = " --set simulation.checkpoint.every_steps=30 --out " + folder.string();
  const Result killed = run(dir, "run " + base + periodic, kKill + "=3 ");
  ASSERT_EQ(killed.code, 128 + 9) << killed.err;
  EXPECT_FALSE(fs::exists(folder / "summary.json"));
  ASSERT_TRUE(fs::exists(folder / "checkpoint.bin.tmp")) << "the write that was cut";
  ASSERT_TRUE(fs::exists(folder / "checkpoint.bin")) << "the previous checkpoint";
  // The cut file is no checkpoint; the previous one is, and the rows the run wrote after it go.
  const Result resumed =
      run(dir, "run " + base + " --set simulation.checkpoint.every_steps=30 --restart " + folder.string());
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(slurp(folder / "log.txt").find("at step 60"), std::string::npos) << slurp(folder / "log.txt");
  expect_same_run(dir / "full", folder, s);
  expect_same_frames(dir / "full", folder);
}

TEST(Restart, GeometryFramesGoOnAtTheCadenceOfAnUninterruptedRun) {
  // 10 frames: every 5 steps over the first part's 50, every 10 over the whole run's 100. The continued
  // run lists the first part's frames and adds the whole run's after step 50, with the same files.
  const auto dir = scratch("frames");
  const std::string base = kCases + "vacuum/pitch_rate.toml --set vacuum.geometry_frames=10";
  ASSERT_EQ(run(dir, "run " + base + " --set vacuum.end_time=0.1 --out " + (dir / "full").string()).code, 0);
  ASSERT_EQ(run(dir, "run " + base + " --set vacuum.end_time=0.05 --out " + (dir / "split").string()).code, 0);
  for (const char* series : {"body", "strip"}) {
    const std::vector<std::string> first = pvd_entries(dir / "split" / "fields" / (std::string(series) + ".pvd"));
    ASSERT_EQ(first.size(), 11u) << series;
    ASSERT_EQ(frame_step(first.back()), 50) << first.back();
  }
  ASSERT_EQ(run(dir, "run " + base + " --set vacuum.end_time=0.1 --restart " + (dir / "split").string()).code, 0);
  for (const char* series : {"body", "strip"}) {
    const std::string pvd = std::string(series) + ".pvd";
    std::vector<std::string> expected;
    for (const auto& e : pvd_entries(dir / "split" / "fields" / pvd)) {
      if (frame_step(e) <= 50) expected.push_back(e);
    }
    EXPECT_EQ(expected.size(), 11u) << "the first part's frames stay listed";
    for (const auto& e : pvd_entries(dir / "full" / "fields" / pvd)) {
      if (frame_step(e) <= 50) continue;
      expected.push_back(e);
      const std::string name = fmt_frame(series, frame_step(e));
      EXPECT_TRUE(slurp(dir / "full" / "fields" / name) == slurp(dir / "split" / "fields" / name)) << name;
    }
    EXPECT_EQ(pvd_entries(dir / "split" / "fields" / pvd), expected) << pvd;
  }
}

TEST(Restart, SigtermWritesACheckpointToContinueFrom) {
  const auto dir = scratch("sigterm");
  const Split s = capsule();
  const std::string base = kCases + "capsule/with_strip.toml" + sets(s.keys);
  const auto folder = dir / "stopped";
  const pid_t pid = bfsi::testing::start_process(
      BFSI_EXECUTABLE,
      {"-q", "run", kCases + "capsule/with_strip.toml", "--set", "simulation.snapshots=0", "--set",
       "simulation.analysis_start=0.01", "--set", "simulation.end_time=60", "--out", folder.string()},
      dir / "output.txt");
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 600 && (!fs::exists(folder / "history.csv") || fs::file_size(folder / "history.csv") < 40000);
       ++i) {
    usleep(20000);
  }
  kill(pid, SIGTERM);
  ASSERT_EQ(bfsi::testing::wait_process(pid), 128 + SIGTERM);
  ASSERT_TRUE(fs::exists(folder / "checkpoint.bin"));
  const auto steps = nlohmann::json::parse(slurp(folder / "summary.json"))["responses"]["steps"].get<long>();
  // Continue to a little beyond where it stopped, and compare with one run to the same end.
  const std::string end = " --set simulation.end_time=" + std::to_string((steps + 20) * 1e-3);
  ASSERT_EQ(run(dir, "run " + base + end + " --restart " + folder.string()).code, 0);
  ASSERT_EQ(run(dir, "run " + base + end + " --out " + (dir / "full").string()).code, 0);
  expect_same_run(dir / "full", folder, s);
  EXPECT_EQ(responses(folder)["steps"].get<long>(), steps + 20);
}

TEST(Restart, ACheckpointOfAnotherCaseIsRefusedWithOneLine) {
  const auto dir = scratch("refused");
  const Split s = capsule();
  const std::string base = kCases + "capsule/with_strip.toml" + sets(s.keys);
  const auto folder = dir / "run";
  ASSERT_EQ(run(dir, "run " + base + " --set simulation.end_time=0.02 --out " + folder.string()).code, 0);
  const std::string summary = slurp(folder / "summary.json"), history = slurp(folder / "history.csv");
  const auto expect_refusal = [&](const std::string& arguments, const std::string& fragment) {
    const Result r = run(dir, arguments);
    EXPECT_EQ(r.code, 2) << arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  };
  const std::string restart = " --restart " + folder.string();
  expect_refusal("run " + base + " --set simulation.end_time=0.04 --set strip.length=0.5" + restart, "strip.length");
  expect_refusal("run " + base + " --set simulation.end_time=0.04 --set strip.length=0.5" + restart, "checkpoint.bin");
  expect_refusal("run " + base + " --set simulation.end_time=0.04 --set simulation.time_step=5e-4" + restart,
                 "simulation.time_step");
  expect_refusal("run " + base + " --set simulation.end_time=0.02" + restart, "raise simulation.end_time");
  expect_refusal("run " + kCases + "vacuum/pitch_rate.toml" + restart, "case.scenario");
  expect_refusal("run " + base + " --set simulation.end_time=0.04 --restart " + (dir / "nowhere").string(),
                 "no checkpoint there");
  {
    // A checkpoint of the first format (before re-meshed runs saved their mesh): refused as such.
    fs::copy_file(folder / "checkpoint.bin", dir / "checkpoint.bin");
    std::fstream file(folder / "checkpoint.bin", std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(14);
    file.put('1');
  }
  expect_refusal("run " + base + " --set simulation.end_time=0.04" + restart, "in format 1");
  expect_refusal("run " + base + " --set simulation.end_time=0.04" + restart, "run the case again from the start");
  fs::copy_file(dir / "checkpoint.bin", folder / "checkpoint.bin", fs::copy_options::overwrite_existing);
  {
    std::ofstream(folder / "checkpoint.bin", std::ios::binary | std::ios::app) << "";
    fs::resize_file(folder / "checkpoint.bin", fs::file_size(folder / "checkpoint.bin") / 2);
  }
  expect_refusal("run " + base + " --set simulation.end_time=0.04" + restart, "checkpoint");
  // A refused restart leaves the run as it was.
  EXPECT_EQ(slurp(folder / "summary.json"), summary);
  EXPECT_EQ(slurp(folder / "history.csv"), history);
}

fs::path write_campaign(const fs::path& dir) {
  std::ofstream(dir / "campaign.toml")
      << "[campaign]\nbase = \"" << kCases << "capsule/with_strip.toml\"\n"
      << "set = [\"simulation.end_time=0.12\", \"simulation.analysis_start=0.02\", \"simulation.snapshots=0\", "
         "\"simulation.checkpoint.every_steps=30\"]\nresponses = [\"theta_max_deg\"]\nmodel = \"linear\"\n"
         "nominal = false\n[[campaign.factor]]\nname = \"L\"\nkey = \"strip.length\"\nlow = 0.36\nhigh = 0.54\n";
  return dir / "campaign.toml";
}

TEST(Restart, ACampaignContinuesItsUnfinishedRunsFromTheirCheckpoints) {
  const auto dir = scratch("campaign");
  const auto file = write_campaign(dir);
  const std::string reference = "doe run " + file.string() + " --jobs 1 --out " + (dir / "reference").string();
  ASSERT_EQ(run(dir, reference).code, 0) << slurp(dir / "stderr.txt");
  // Every run is killed while it writes its third checkpoint; the campaign run again continues them.
  const std::string campaign = "doe run " + file.string() + " --jobs 1 --out " + (dir / "out").string();
  run(dir, campaign, kKill + "=3 ");
  const Result again = run(dir, campaign);
  ASSERT_EQ(again.code, 0) << again.err;
  int runs = 0;
  for (const auto& entry : fs::directory_iterator(dir / "reference" / "runs")) {
    const auto other = dir / "out" / "runs" / entry.path().filename();
    EXPECT_NE(slurp(other / "log.txt").find("continuing from"), std::string::npos) << other;
    expect_same_run(entry.path(), other, capsule());
    ++runs;
  }
  EXPECT_EQ(runs, 2);
}

}  // namespace
