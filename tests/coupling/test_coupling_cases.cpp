// The cases of cases/vacuum and cases/coupling run through `bfsi run`, shortened, with their
// key responses checked: conservation in vacuum, the weak-coupling instability and its diagnosis,
// strong coupling equal to the monolithic solution.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/bfsi_process.hpp"

namespace {

const std::filesystem::path kScratch = std::filesystem::temp_directory_path() / "bfsi_test_coupling_cases";

struct CaseRun {
  int code = -1;
  nlohmann::json summary;
};

CaseRun run(const std::string& case_file, const std::string& name, const std::string& overrides) {
  const auto out = kScratch / name;
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(kScratch);
  const auto process = bfsi::testing::run_process(BFSI_EXECUTABLE,
                                                  "--quiet run " + std::string(BFSI_SOURCE_DIR) + "/cases/" +
                                                      case_file + " --out " + out.string() + " " + overrides,
                                                  kScratch / (name + ".err"));
  CaseRun result;
  result.code = process.code;
  std::ifstream in(out / "summary.json");
  if (in) result.summary = nlohmann::json::parse(in);
  return result;
}

TEST(CouplingCases, VacuumPitchRateConservesAngularMomentum) {
  const CaseRun r = run("vacuum/pitch_rate.toml", "pitch", "--set vacuum.end_time=0.5");
  ASSERT_EQ(r.code, 0);
  EXPECT_LT(r.summary["responses"]["angular_momentum_drift"].get<double>(), 1e-10);
  EXPECT_LT(r.summary["responses"]["energy_drift"].get<double>(), 1e-6);
  EXPECT_TRUE(std::filesystem::exists(kScratch / "pitch" / "history.csv"));
}

TEST(CouplingCases, VacuumPlanarTwoNonlinearStripsConservesMomentum) {
  const CaseRun r = run("vacuum/planar_two_strips.toml", "planar", "--set vacuum.end_time=0.1");
  ASSERT_EQ(r.code, 0);
  EXPECT_LT(r.summary["responses"]["linear_momentum_drift"].get<double>(), 1e-10);
  EXPECT_LT(r.summary["responses"]["angular_momentum_drift"].get<double>(), 1e-10);
}

TEST(CouplingCases, WeakCouplingStableBelowAndStoppedAboveTheCriticalRatio) {
  const CaseRun below = run("coupling/added_mass_weak.toml", "weak", "--set added_mass.end_time=1.0");
  ASSERT_EQ(below.code, 0);
  EXPECT_LT(below.summary["responses"]["max_growth"].get<double>(), 1.01);
  EXPECT_NEAR(below.summary["responses"]["critical_mass_ratio"].get<double>(), 1.0, 1e-3);
  const CaseRun above = run("coupling/added_mass_weak.toml", "weak_above",
                            "--set added_mass.end_time=2.0 --set added_mass.mass_ratio=1.05");
  EXPECT_EQ(above.code, 1);
  EXPECT_EQ(above.summary["status"], "failed");
  EXPECT_NE(above.summary["error"].get<std::string>().find("critical"), std::string::npos);
}

TEST(CouplingCases, StrongCouplingEqualsMonolithic) {
  const CaseRun r = run("coupling/added_mass_strong.toml", "strong", "--set added_mass.end_time=0.1");
  ASSERT_EQ(r.code, 0);
  EXPECT_LT(r.summary["responses"]["max_error_vs_monolithic"].get<double>(), 1e-8);
  EXPECT_LT(r.summary["responses"]["coupling_iterations_mean"].get<double>(), 5.0);
  EXPECT_TRUE(std::filesystem::exists(kScratch / "strong" / "coupling.csv"));
}

}  // namespace
