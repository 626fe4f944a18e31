// The flying body as the solid participant: named inertial data in, named inertial data out.
#include "coupling/flying_body_participant.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace bfsi::coupling {

Vector FlyingBodyParticipant::flatten(const std::vector<Vector2>& points) {
  Vector flat(2 * static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) flat.segment<2>(2 * static_cast<Eigen::Index>(i)) = points[i];
  return flat;
}

std::vector<Vector2> FlyingBodyParticipant::unflatten(const Vector& flat) {
  std::vector<Vector2> points(static_cast<std::size_t>(flat.size() / 2));
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = flat.segment<2>(2 * static_cast<Eigen::Index>(i));
  return points;
}

DataMap FlyingBodyParticipant::outputs() const {
  const body::BodyState& s = body_.body().state();
  Vector motion(9);
  motion << s.position.x(), s.position.y(), s.pitch, s.velocity.x(), s.velocity.y(), s.angular_velocity.z(),
      s.acceleration.x(), s.acceleration.y(), s.angular_acceleration.z();
  DataMap data{{"body_motion", motion}};
  for (std::size_t j = 0; j < body_.n_strips(); ++j) {
    data[position_name(j)] = flatten(body_.station_positions(j));
    data[velocity_name(j)] = flatten(body_.station_velocities(j));
  }
  return data;
}

DataMap FlyingBodyParticipant::start() {
  return outputs();
}

DataMap FlyingBodyParticipant::receive_initial(const DataMap& inputs) {
  body_.set_accepted_loads(loads_from(inputs));
  return outputs();
}

DataMap FlyingBodyParticipant::solve(double dt, const DataMap& inputs) {
  body_.solve(dt, loads_from(inputs));
  return outputs();
}

body::FlyingBodyLoads FlyingBodyParticipant::loads_from(const DataMap& inputs) const {
  body::FlyingBodyLoads loads;
  loads.strip_loads_inertial = true;
  if (const auto it = inputs.find("body_load"); it != inputs.end()) {
    BFSI_REQUIRE(
        it->second.size() == 3,
        core::LogicError(fmt::format("datum body_load: {} values, expected 3 [Fx, Fy, Mz]", it->second.size())));
    loads.body.force = Vector3(it->second(0), it->second(1), 0.0);
    loads.body.moment = Vector3(0.0, 0.0, it->second(2));
  }
  for (std::size_t j = 0; j < body_.n_strips(); ++j) {
    const std::size_t n = body_.strip(j).stations().size();
    structure::StripLoads strip;
    strip.tangential.assign(n, 0.0);
    strip.normal.assign(n, 0.0);
    if (const auto it = inputs.find(load_name(j)); it != inputs.end()) {
      BFSI_REQUIRE(static_cast<std::size_t>(it->second.size()) == 2 * n,
                   core::LogicError(fmt::format("datum {}: {} values, expected 2 x {} stations", load_name(j),
                                                it->second.size(), n)));
      for (std::size_t i = 0; i < n; ++i) {
        strip.tangential[i] = it->second(2 * static_cast<Eigen::Index>(i));
        strip.normal[i] = it->second(2 * static_cast<Eigen::Index>(i) + 1);
      }
    }
    loads.strips.push_back(std::move(strip));
  }
  return loads;
}

}  // namespace bfsi::coupling
