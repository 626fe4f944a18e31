// Studies and DOE campaigns with the finite-volume fluid (fluid.model = "fv"): the shipped FV study and
// campaign of cases/capsule run through `bfsi study` and `bfsi doe run`, shortened (two coupled steps on
// a coarse capsule mesh), with every run finished and its responses collected; and a coupled run's flow
// fields and re-meshings as files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/bfsi_process.hpp"

namespace {

namespace fs = std::filesystem;

/// Two coupled steps on a coarse mesh, for every run of the study or campaign.
const std::string kShort =
    "\"simulation.end_time=0.002\", \"fluid.fv.threads=1\", \"mesh.capsule_strip.body_size=0.02\", "
    "\"mesh.capsule_strip.plate_size=0.008\", \"mesh.capsule_strip.size=1.0\", \"fluid.fv.time.max_iterations=40\"";

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_fv_campaigns_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int lines(const fs::path& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

TEST(FvCampaigns, StudyRunsTheFiniteVolumeFluid) {
  const fs::path out = scratch("study");
  const auto r = bfsi::testing::run_process(BFSI_EXECUTABLE,
                                            "-q study " + std::string(BFSI_SOURCE_DIR) +
                                                "/cases/capsule/study_stiffness_fv.toml -j 2 --out " + out.string() +
                                                " --set 'study.set=[" + kShort + "]'",
                                            out.parent_path() / "study.err");
  ASSERT_EQ(r.code, 0) << r.err;
  int summaries = 0;
  for (const auto& run : fs::recursive_directory_iterator(out)) {
    if (run.path().filename() != "summary.json") continue;
    const std::string s = slurp(run.path());
    if (s.find("\"strip_tip_amplitude_m\"") == std::string::npos) continue;  // the study's own summary
    EXPECT_NE(s.find("\"status\": \"ok\""), std::string::npos) << run.path();
    ++summaries;
  }
  EXPECT_EQ(summaries, 2);
  EXPECT_EQ(lines(out / "results.csv"), 1 + 2);
  EXPECT_EQ(slurp(out / "results.csv").find("nan"), std::string::npos);
}

TEST(FvCampaigns, CampaignRunsTheFiniteVolumeFluid) {
  const fs::path out = scratch("doe");
  const auto r = bfsi::testing::run_process(BFSI_EXECUTABLE,
                                            "-q doe run " + std::string(BFSI_SOURCE_DIR) +
                                                "/cases/capsule/doe_strip_fv.toml -j 2 --out " + out.string() +
                                                " --set 'campaign.set=[" + kShort + "]'",
                                            out.parent_path() / "doe.err");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_EQ(lines(out / "results.csv"), 1 + 4);  // header and the four runs of the 2^2 design
  EXPECT_EQ(slurp(out / "results.csv").find("nan"), std::string::npos);
}

}  // namespace

TEST(FvCampaigns, CoupledRunWritesFlowFieldsAndItsRemeshings) {
  // The flap, three coupled steps on a coarse mesh, re-meshed before each step after the first: the
  // flow fields of every step (the initial flow too) in a ParaView collection, the re-meshings listed.
  const fs::path out = scratch("flap");
  const auto r = bfsi::testing::run_process(
      BFSI_EXECUTABLE,
      "-q run " + std::string(BFSI_SOURCE_DIR) + "/cases/fsi/flap_square.toml --out " + out.string() +
          " --set fluid.fv.threads=1 --set simulation.end_time=0.006 --set mesh.square_flap.size=0.016"
          " --set mesh.square_flap.plate_size=0.0012 --set mesh.square_flap.body_size=0.002"
          " --set fluid.fv.time.max_iterations=40 --set fluid.fv.time.first_order_iterations=40"
          " --set fluid.fv.time.inner_iterations=5 --set fluid.fv.remesh.every=1",
      out.parent_path() / "flap.err");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pvd = slurp(out / "fields" / "flow.pvd");
  for (int step = 0; step <= 3; ++step) {
    const std::string name = "flow_00000" + std::to_string(step) + ".vtu";
    EXPECT_NE(pvd.find(name), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(out / "fields" / name)) << name;
  }
  EXPECT_EQ(lines(out / "remesh.csv"), 1 + 2);
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"count\": 2"), std::string::npos) << summary;
}
