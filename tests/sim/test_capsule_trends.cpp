// The paper's qualitative results (Sections 4.2-4.5) reproduced with the quasi-steady model on the
// capsule cases: each test runs the case with one change and asserts the trend the paper reports,
// or, where the physics of the model contradicts the paper, the trend the model gives (documented
// in docs/validation.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/log.hpp"
#include "core/progress.hpp"
#include "io/run_folder.hpp"
#include "sim/case_schema.hpp"
#include "sim/scenario.hpp"

namespace bfsi::sim {
namespace {

nlohmann::json run(const std::string& case_name, const std::vector<std::string>& overrides) {
  const std::string file = std::string(BFSI_SOURCE_DIR) + "/cases/capsule/" + case_name;
  core::Progress::set_enabled(false);
  core::set_verbosity(core::Verbosity::quiet);
  const io::Case config = case_schema().load_file(file, overrides);
  std::string tag = case_name;
  for (const auto& o : overrides) tag += "_" + o;
  for (char& c : tag) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const io::RunFolder folder(std::filesystem::temp_directory_path() / "bfsi_trends" / tag, config,
                             io::ExistingRun::replace);
  return find_scenario("capsule").run(config, folder);
}

double response(const nlohmann::json& r, const char* name) {
  return r.at(name).get<double>();
}

TEST(CapsuleTrends, BodyAloneDiverges) {
  // Fig. 15: the body alone leaves its initial 10 degrees and does not come back.
  const auto r = run("body_alone.toml", {});
  EXPECT_GT(response(r, "theta_max_deg"), 25.0);
  EXPECT_GT(response(r, "theta_mean_deg"), 15.0);
}

TEST(CapsuleTrends, StripKeepsTheOscillationBoundedAboutASmallAngle) {
  // Figs. 15-16: with the strip the body oscillates about a small angle, its amplitude not growing.
  const auto r = run("with_strip.toml", {});
  EXPECT_LE(response(r, "theta_max_history_deg"), 10.5);  // started at 10 degrees, never beyond
  EXPECT_LT(response(r, "theta_max_deg"), 10.0);          // the peaks after the release transient
  EXPECT_LT(std::abs(response(r, "theta_mean_deg")), 2.0);
  EXPECT_LT(response(r, "theta_amplitude_deg"), 10.0);
  EXPECT_GT(response(r, "frequency_hz"), 0.5);
  // (The strip's +0.31 on C_A is its calibration, checked by QuasiSteady.CalibratedFlutterDrag...)
}

TEST(CapsuleTrends, AftCgGivesALargerAmplitude) {
  // Fig. 18: moving the CG aft (0.10 -> 0.15 m) increases the amplitude. The paper also reports a
  // higher frequency; the model gives a lower one, as static stability theory does (the
  // destabilizing arm grows, the strip's restoring arm shrinks): docs/validation.md.
  const auto forward = run("with_strip.toml", {"body.cg_from_nose=0.10"});
  const auto aft = run("with_strip.toml", {"body.cg_from_nose=0.15"});
  EXPECT_GT(response(aft, "theta_amplitude_deg"), response(forward, "theta_amplitude_deg"));
  EXPECT_LT(response(aft, "frequency_hz"), response(forward, "frequency_hz"));
}

TEST(CapsuleTrends, WiderStripGivesASmallerAngle) {
  // Fig. 20: a wider strip keeps the body at smaller angles.
  const auto narrow = run("with_strip.toml", {"strip.width=0.016"});
  const auto wide = run("with_strip.toml", {"strip.width=0.024"});
  EXPECT_LT(response(wide, "theta_amplitude_deg"), response(narrow, "theta_amplitude_deg"));
}

TEST(CapsuleTrends, HigherMachGivesAHigherFrequency) {
  // Fig. 21: the frequency rises with the Mach number (the aerodynamic stiffness grows with q).
  const auto slow = run("with_strip.toml", {"fluid.mach=0.3"});
  const auto fast = run("with_strip.toml", {"fluid.mach=0.5"});
  EXPECT_GT(response(fast, "frequency_hz"), response(slow, "frequency_hz"));
}

}  // namespace
}  // namespace bfsi::sim
