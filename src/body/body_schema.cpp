// The [body] section of a case file and the builders of a rigid / flying body from a case.
#include "body/body_schema.hpp"

#include <fmt/format.h>

#include <numbers>

#include "core/error.hpp"

namespace bfsi::body {

void declare_schema(io::Schema& schema) {
  schema.section("body", "The flying rigid body: motion, mass properties, initial state, gravity.");
  schema.add_string("body.motion", to_string(BodyMotion::pitch)).choices(body_motions()).doc("Degrees of freedom");
  schema.add_real("body.mass", 1.0).positive().unit("kg").doc("Mass of the body without its strips");
  schema.add_real("body.inertia", 0.01).positive().unit("kg m^2").doc("Moment of inertia about the CG, pitch axis (z)");
  schema.add_reals("body.inertia_tensor", {})
      .unit("kg m^2")
      .doc("6dof: tensor about the CG in body axes [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (empty: diag(inertia))");
  schema.add_real("body.length", 0.3).positive().unit("m").doc("Body length L_B, nose to base (Eq. 19)");
  schema.add_real("body.cg_from_nose", 0.1)
      .non_negative()
      .unit("m")
      .doc("Distance L_CG of the CG from the nose (Eq. 19)");
  schema.add_real("body.initial_pitch", 0.0)
      .unit("rad")
      .doc("Pitch angle at t = 0 (body axis from the inertial x axis)");
  schema.add_real("body.initial_pitch_rate", 0.0).unit("rad/s").doc("Pitch rate at t = 0");
  schema.add_reals("body.initial_position", {0.0, 0.0, 0.0}).unit("m").doc("CG position at t = 0 [x, y, z]");
  schema.add_reals("body.initial_velocity", {0.0, 0.0, 0.0})
      .unit("m/s")
      .doc("CG velocity at t = 0 [x, y, z] (not pitch)");
  schema.add_reals("body.initial_attitude", {1.0, 0.0, 0.0, 0.0})
      .doc("6dof: attitude quaternion [w, x, y, z] at t = 0, turned by initial_pitch about z");
  schema.add_reals("body.initial_angular_velocity", {})
      .unit("rad/s")
      .doc("6dof: body-axis rates [p, q, r] at t = 0 (empty: [0, 0, initial_pitch_rate])");
  schema.add_bool("body.gravity", false).doc("Weight on body and strips (pitch: carried by the pivot)");
  schema.add_reals("body.gravity_vector", {0.0, -9.80665, 0.0}).unit("m/s^2").doc("Gravity acceleration, inertial");
  schema.add_real("body.tolerance", 1e-14)
      .positive()
      .doc("Body-strip step: Newton tolerance on the accelerations (relative)");
  schema.add_integer("body.max_iterations", 30).range(1, 1000).doc("Body-strip step: most Newton iterations");
  schema.add_real("body.rho_inf", 0.9)
      .range(0.0, 1.0)
      .unit("-")
      .doc(
          "Body-strip step: spectral radius at infinite frequency of the generalized-alpha step of the body and "
          "its strips (1: trapezoidal rule, no numerical damping; below 1 damps the modes with omega dt >> 1)");
  io::Schema clamp;
  clamp.add_reals("point", {-0.2, 0.0}).min_size(2).unit("m").doc("Clamp point from the CG, body axes [x, y]");
  clamp.add_real("direction", std::numbers::pi)
      .unit("rad")
      .doc("Angle of the strip's axis from the body axis (pi: aft)");
  schema.add_table_array("body.clamp", clamp).doc("Where each strip is clamped (none: all at the centre of the base)");

  schema.section("vacuum", "Scenario vacuum: the flying body with its strips and no fluid, started with a pitch rate.");
  schema.add_real("vacuum.end_time", 1.0).positive().unit("s").doc("Simulated time");
  schema.add_real("vacuum.time_step", 1e-4).positive().unit("s").doc("Time step");
  schema.add_integer("vacuum.output_every", 1).range(1, 1000000).doc("Write every n-th step to history.csv");
  schema.add_integer("vacuum.strips", 1).range(0, 100).doc("Number of [strip] strips when there is no [[body.clamp]]");
}

RigidBody rigid_body_from_case(const io::Case& config) {
  const BodyMotion motion = body_motions().parse(config, "body.motion");
  MassProperties properties;
  properties.mass = config.real("body.mass");
  const double izz = config.real("body.inertia");
  properties.inertia = Matrix3::Identity() * izz;
  const auto& tensor = config.reals("body.inertia_tensor");
  if (!tensor.empty()) {
    BFSI_REQUIRE(tensor.size() == 6, core::InputError(config.describe("body.inertia_tensor",
                                                                      "give 6 values [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]")));
    properties.inertia << tensor[0], tensor[3], tensor[4], tensor[3], tensor[1], tensor[5], tensor[4], tensor[5],
        tensor[2];
    if (motion != BodyMotion::six_dof) properties.inertia(2, 2) = izz;
  }
  const auto vector3 = [&](const std::string& key) {
    const auto& v = config.reals(key);
    BFSI_REQUIRE(v.size() == 3, core::InputError(config.describe(key, "give 3 values [x, y, z]")));
    return Vector3(v[0], v[1], v[2]);
  };
  BodyState initial;
  initial.position = vector3("body.initial_position");
  initial.velocity = vector3("body.initial_velocity");
  initial.pitch = config.real("body.initial_pitch");
  initial.angular_velocity = Vector3(0.0, 0.0, config.real("body.initial_pitch_rate"));
  if (motion == BodyMotion::six_dof) {
    const auto& q = config.reals("body.initial_attitude");
    BFSI_REQUIRE(q.size() == 4 && Eigen::Vector4d(q[0], q[1], q[2], q[3]).norm() > 0.0,
                 core::InputError(config.describe("body.initial_attitude", "give a non-zero quaternion [w, x, y, z]")));
    initial.attitude = planar_attitude(initial.pitch) * Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    if (!config.reals("body.initial_angular_velocity").empty()) {
      initial.angular_velocity = vector3("body.initial_angular_velocity");
    }
  }
  const Vector3 gravity = config.boolean("body.gravity") ? vector3("body.gravity_vector") : Vector3::Zero();
  return RigidBody(motion, properties, initial, gravity);
}

std::vector<Clamp> clamps_from_case(const io::Case& config, std::size_t n_strips) {
  const auto& tables = config.tables("body.clamp");
  std::vector<Clamp> clamps;
  if (tables.empty()) {
    const double base = config.real("body.length") - config.real("body.cg_from_nose");
    BFSI_REQUIRE(base > 0.0, core::InputError(config.describe("body.cg_from_nose", "must be less than body.length")));
    for (std::size_t j = 0; j < n_strips; ++j) clamps.push_back(Clamp{Vector2(-base, 0.0), std::numbers::pi});
    return clamps;
  }
  BFSI_REQUIRE(tables.size() == n_strips,
               core::InputError(fmt::format("{}: {} [[body.clamp]] tables for {} strips; give one per strip",
                                            config.source(), tables.size(), n_strips)));
  for (const auto& table : tables) {
    const auto& point = table.reals("point");
    BFSI_REQUIRE(point.size() == 2, core::InputError(table.describe("point", "give 2 values [x, y]")));
    clamps.push_back(Clamp{Vector2(point[0], point[1]), table.real("direction")});
  }
  return clamps;
}

FlyingBodySettings flying_body_settings_from_case(const io::Case& config) {
  FlyingBodySettings settings;
  settings.tolerance = config.real("body.tolerance");
  settings.max_iterations = static_cast<int>(config.integer("body.max_iterations"));
  settings.rho_infinity = config.real("body.rho_inf");
  return settings;
}

FlyingBody flying_body_from_case(const io::Case& config, std::vector<std::unique_ptr<structure::StripModel>> strips) {
  const std::size_t n = strips.size();
  return FlyingBody(rigid_body_from_case(config), clamps_from_case(config, n), std::move(strips),
                    flying_body_settings_from_case(config));
}

}  // namespace bfsi::body
