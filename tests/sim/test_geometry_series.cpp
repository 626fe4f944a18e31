// Unit tests of the body and strip frames' geometry: the outline from the case's keys, turned by the
// pitch about the CG, and the mesh frame of the finite-volume fluid (mirrored in x about its CG).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/case_schema.hpp"
#include "sim/geometry_series.hpp"

namespace bfsi::sim {
namespace {

io::Case capsule(const std::vector<std::string>& overrides) {
  return case_schema().load_text("[body]\nlength = 0.5\ncg_from_nose = 0.1\n", "case.toml", overrides);
}

TEST(GeometrySeries, OutlineFromTheBodyKeysTurnsAboutTheCg) {
  const GeometryOutput output = geometry_output_from_case(capsule({}), "simulation.geometry_frames");
  EXPECT_EQ(output.frames, 100);
  EXPECT_DOUBLE_EQ(output.nose, 0.1);
  EXPECT_DOUBLE_EQ(output.base, -0.4);
  // body.diameter 0: the circle of the quasi-steady reference area, 0.1 m by default.
  EXPECT_NEAR(output.half_width, 0.05, 1e-12);
  EXPECT_FALSE(output.mesh_frame);
  const double pitch = 0.3;
  const Vector2 cg(1.0, 2.0);
  const auto corners = body_outline(output, cg, pitch);
  ASSERT_EQ(corners.size(), 4u);
  const Vector2 nose_bottom(0.1 * std::cos(pitch) + 0.05 * std::sin(pitch),
                            0.1 * std::sin(pitch) - 0.05 * std::cos(pitch));
  EXPECT_NEAR((corners[0] - cg - nose_bottom).norm(), 0.0, 1e-15);
  EXPECT_NEAR((corners[1] - corners[0]).norm(), 0.1, 1e-15);  // the diameter
  EXPECT_NEAR((corners[2] - corners[1]).norm(), 0.5, 1e-15);  // the length
}

TEST(GeometrySeries, DiameterAndFrameOfTheFiniteVolumeFluid) {
  const GeometryOutput given =
      geometry_output_from_case(capsule({"body.diameter=0.2", "vacuum.geometry_frames=0"}), "vacuum.geometry_frames");
  EXPECT_EQ(given.frames, 0);
  EXPECT_DOUBLE_EQ(given.half_width, 0.1);
  const GeometryOutput fv = geometry_output_from_case(
      capsule({"fluid.model=\"fv\"", "mesh.source=\"capsule_strip\"", "mesh.capsule_strip.body_diameter=0.12",
               "fluid.fv.coupling.cg=[0.1, 0.0, 0.0]"}),
      "simulation.geometry_frames");
  EXPECT_DOUBLE_EQ(fv.half_width, 0.06);
  EXPECT_TRUE(fv.mesh_frame);
  EXPECT_DOUBLE_EQ(fv.origin.x(), 0.1);
}

}  // namespace
}  // namespace bfsi::sim
