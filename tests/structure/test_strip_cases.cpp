// Every example case in cases/strip/ loads, builds its model and runs a few steps (the shortened
// form of `bfsi modes` and of a run), and the [strip] schema rejects bad input with its key.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "structure/cantilever_modes.hpp"
#include "structure/strip_case.hpp"

namespace bfsi::structure {
namespace {

io::Schema strip_schema() {
  io::Schema schema;
  schema.section("case", "What the case is");
  schema.add_string("case.name", "").doc("Name");
  schema.add_string("case.description", "").doc("Description");
  declare_schema(schema);
  return schema;
}

TEST(StripCases, EveryExampleBuildsAndSteps) {
  const std::filesystem::path folder = std::filesystem::path(BFSI_SOURCE_DIR) / "cases" / "strip";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const io::Case config = strip_schema().load_file(entry.path());
    const StripConfig strip = strip_config_from_case(config);
    const ModeSet modes = compute_modes(strip);
    EXPECT_EQ(modes.n_modes(), strip.n_modes);
    EXPECT_GT(modes.omega[0], 0.0);
    auto model = make_strip_model(strip);
    const std::size_t n = model->stations().size();
    StripLoads loads{std::vector<double>(n, 0.0), std::vector<double>(n, 1e-3)};
    const double dt = 0.01 * 2.0 * M_PI / modes.omega[0];
    for (int k = 0; k < 5; ++k) {
      model->solve(dt, loads, BaseMotion{});
      model->accept();
    }
    EXPECT_GT(model->positions().back().y(), 0.0);
  }
  EXPECT_GE(count, 3);
}

TEST(StripCases, DefaultsGiveAValidStrip) {
  const io::Case config = strip_schema().load_text("[case]\nname = \"defaults\"\n", "defaults.toml");
  const StripConfig strip = strip_config_from_case(config);
  EXPECT_DOUBLE_EQ(strip.length, 0.45);
  EXPECT_NEAR(strip.bending_stiffness, 4e9 * 0.02 * 1e-9 / 12.0, 1e-15);
  EXPECT_NEAR(strip.mass_per_length, 1390.0 * 0.02 * 1e-3, 1e-15);
  EXPECT_EQ(strip.model, StripModelKind::modal);
}

TEST(StripCases, DirectSectionPropertiesOverrideTheMaterial) {
  const io::Case config = strip_schema().load_text("[strip]\nEI = 2.0\nrhoA = 0.5\n", "direct.toml");
  const StripConfig strip = strip_config_from_case(config);
  EXPECT_DOUBLE_EQ(strip.bending_stiffness, 2.0);
  EXPECT_DOUBLE_EQ(strip.mass_per_length, 0.5);
}

TEST(StripCases, InconsistentChoicesAreInputErrors) {
  const auto error = [](const std::string& text) {
    try {
      strip_config_from_case(strip_schema().load_text(text, "bad.toml"));
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[strip]\nmodel = \"modal\"\ntip_width_ratio = 0.5\n").find("fe_modal"), std::string::npos);
  EXPECT_NE(error("[strip]\nmodel = \"nonlinear\"\nintegrator = \"exact\"\n").find("strip.integrator"),
            std::string::npos);
  EXPECT_NE(error("[strip]\nmodel = \"fe_modal\"\nmodes = 20\nsegments = 4\n").find("strip.modes"), std::string::npos);
  EXPECT_THROW(strip_schema().load_text("[strip]\nmodes = 0\n", "bad.toml"), core::InputError);
  EXPECT_THROW(strip_schema().load_text("[strip]\nlenght = 0.3\n", "bad.toml"), core::InputError);
}

}  // namespace
}  // namespace bfsi::structure
