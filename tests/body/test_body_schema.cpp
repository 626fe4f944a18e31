// Unit tests of the [body] section: defaults, the rigid body and clamps a case builds.
#include <gtest/gtest.h>

#include <numbers>

#include "body/body_schema.hpp"
#include "core/error.hpp"

namespace bfsi::body {
namespace {

io::Case load(const std::string& text) {
  io::Schema schema;
  declare_schema(schema);
  return schema.load_text(text, "case.toml");
}

TEST(BodySchema, DefaultsBuildAPitchingBody) {
  const io::Case config = load("[body]\ninitial_pitch_rate = 0.5\n");
  const RigidBody body = rigid_body_from_case(config);
  EXPECT_EQ(body.motion(), BodyMotion::pitch);
  EXPECT_DOUBLE_EQ(body.state().pitch_rate(), 0.5);
  const auto clamps = clamps_from_case(config, 2);
  ASSERT_EQ(clamps.size(), 2u);
  EXPECT_DOUBLE_EQ(clamps[0].point.x(), -(0.3 - 0.1));
  EXPECT_DOUBLE_EQ(clamps[1].direction, std::numbers::pi);
}

TEST(BodySchema, ClampTablesAndSixDofTensor) {
  const io::Case config = load(
      "[body]\nmotion = \"6dof\"\ninertia_tensor = [1, 2, 3, 0.1, 0, 0]\n"
      "[[body.clamp]]\npoint = [-0.2, 0.01]\ndirection = 3.0\n");
  const RigidBody body = rigid_body_from_case(config);
  EXPECT_EQ(body.motion(), BodyMotion::six_dof);
  EXPECT_DOUBLE_EQ(body.properties().inertia(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(body.properties().inertia(2, 2), 3.0);
  const auto clamps = clamps_from_case(config, 1);
  EXPECT_DOUBLE_EQ(clamps[0].point.y(), 0.01);
  EXPECT_THROW(clamps_from_case(config, 2), core::InputError);
}

TEST(BodySchema, BadValuesAreInputErrors) {
  EXPECT_THROW(load("[body]\nmass = -1\n"), core::InputError);
  EXPECT_THROW(load("[body]\nmotion = \"3dof\"\n"), core::InputError);
  EXPECT_THROW(rigid_body_from_case(load("[body]\ninertia_tensor = [1, 2]\n")), core::InputError);
  EXPECT_THROW(clamps_from_case(load("[body]\ncg_from_nose = 0.5\n"), 1), core::InputError);
}

}  // namespace
}  // namespace bfsi::body
