// Unit tests of the fluid-surface / strip-station mapping: force, moment and power preserved to
// round-off; consistent positions follow rigid motions; nodal loads to loads per unit length.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "body/flying_body.hpp"
#include "core/geometry.hpp"
#include "coupling/mapping.hpp"

namespace bfsi::coupling {
namespace {

using core::cross2;

struct Strip {
  std::vector<Vector2> stations;
  std::vector<Vector2> surface;
};

// A strip of thickness h along a curved centreline, surface points on both faces (not at stations).
Strip curved_strip(int n_stations, int n_surface, double h) {
  Strip strip;
  const auto centre = [](double s) { return Vector2(s, 0.1 * s * s); };
  for (int i = 0; i < n_stations; ++i) strip.stations.push_back(centre(0.5 * i / (n_stations - 1)));
  for (int k = 0; k < n_surface; ++k) {
    const double s = 0.5 * (k + 0.37) / n_surface;
    const Vector2 tangent = Vector2(1.0, 0.2 * s).normalized();
    const Vector2 normal(-tangent.y(), tangent.x());
    strip.surface.push_back(centre(s) + (k % 2 == 0 ? 0.5 : -0.5) * h * normal);
  }
  return strip;
}

std::vector<Vector2> random_vectors(std::size_t n, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Vector2> v(n);
  for (auto& x : v) x = Vector2(uniform(generator), uniform(generator));
  return v;
}

TEST(Mapping, ConservativeForcesKeepTotalForceAndMomentToRoundOff) {
  const Strip strip = curved_strip(11, 200, 0.004);
  const StripSurfaceMapping mapping(strip.surface, strip.stations);
  // a deformed configuration: the strip bent further
  std::vector<Vector2> deformed = strip.stations;
  for (auto& p : deformed) p.y() += 0.3 * p.x() * p.x();
  const std::vector<Vector2> points = mapping.positions(deformed);
  const std::vector<Vector2> forces = random_vectors(points.size(), 7);
  const std::vector<Vector2> nodal = mapping.forces(deformed, forces);
  Vector2 f_surface = Vector2::Zero(), f_nodal = Vector2::Zero();
  double m_surface = 0.0, m_nodal = 0.0;
  const Vector2 about(0.3, -0.7);  // any point
  for (std::size_t k = 0; k < points.size(); ++k) {
    f_surface += forces[k];
    m_surface += cross2(points[k] - about, forces[k]);
  }
  for (std::size_t i = 0; i < nodal.size(); ++i) {
    f_nodal += nodal[i];
    m_nodal += cross2(deformed[i] - about, nodal[i]);
  }
  std::printf("mapping: |dF| = %.2e, |dM| = %.2e (|F| %.2f, |M| %.2f)\n", (f_surface - f_nodal).norm(),
              std::abs(m_surface - m_nodal), f_surface.norm(), std::abs(m_surface));
  EXPECT_LT((f_surface - f_nodal).norm(), 1e-13 * (1.0 + f_surface.norm()) * 200);
  EXPECT_LT(std::abs(m_surface - m_nodal), 1e-13 * 200);
}

TEST(Mapping, ConservativeIsTheTransposeOfConsistent) {
  // power: sum F_k . v_k on the surface equals sum F_i . v_i at the stations
  const Strip strip = curved_strip(7, 50, 0.01);
  const StripSurfaceMapping mapping(strip.surface, strip.stations);
  const std::vector<Vector2> velocities = random_vectors(strip.stations.size(), 3);
  const std::vector<Vector2> forces = random_vectors(strip.surface.size(), 5);
  const auto surface_velocities = mapping.velocities(strip.stations, velocities);
  const auto nodal = mapping.forces(strip.stations, forces);
  double p_surface = 0.0, p_nodal = 0.0;
  for (std::size_t k = 0; k < forces.size(); ++k) p_surface += forces[k].dot(surface_velocities[k]);
  for (std::size_t i = 0; i < nodal.size(); ++i) p_nodal += nodal[i].dot(velocities[i]);
  EXPECT_NEAR(p_surface, p_nodal, 1e-13 * 50);
}

TEST(Mapping, ConsistentPositionsFollowARigidMotion) {
  const Strip strip = curved_strip(9, 40, 0.01);
  const StripSurfaceMapping mapping(strip.surface, strip.stations);
  EXPECT_EQ(mapping.n_surface(), 40u);
  // reference positions are reproduced
  const auto same = mapping.positions(strip.stations);
  for (std::size_t k = 0; k < same.size(); ++k) EXPECT_LT((same[k] - strip.surface[k]).norm(), 1e-15);
  // rotation by 0.7 rad and a translation
  const double angle = 0.7;
  Matrix2 rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Vector2 shift(2.0, -1.0);
  std::vector<Vector2> moved;
  for (const auto& p : strip.stations) moved.push_back(rotation * p + shift);
  const auto points = mapping.positions(moved);
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_LT((points[k] - (rotation * strip.surface[k] + shift)).norm(), 1e-14);
  }
  // a rigid rotation rate w about the origin: v = w k x r at every station and surface point
  const double rate = 3.0;
  std::vector<Vector2> spin;
  for (const auto& p : strip.stations) spin.emplace_back(-rate * p.y(), rate * p.x());
  const auto v = mapping.velocities(strip.stations, spin);
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_LT((v[k] - Vector2(-rate * strip.surface[k].y(), rate * strip.surface[k].x())).norm(), 1e-13);
  }
}

TEST(Mapping, PerLengthLoadsKeepForceAndMomentThroughTheStripQuadrature) {
  const Strip strip = curved_strip(9, 120, 0.004);
  const StripSurfaceMapping mapping(strip.surface, strip.stations);
  const auto forces = random_vectors(strip.surface.size(), 11);
  const auto nodal = mapping.forces(strip.stations, forces);
  std::vector<double> arc(strip.stations.size(), 0.0);
  for (std::size_t i = 1; i < arc.size(); ++i) arc[i] = arc[i - 1] + (strip.stations[i] - strip.stations[i - 1]).norm();
  Vector2 f_nodal = Vector2::Zero();
  double m_nodal = 0.0;
  for (std::size_t i = 0; i < nodal.size(); ++i) {
    f_nodal += nodal[i];
    m_nodal += cross2(strip.stations[i] - strip.stations[0], nodal[i]);
  }
  for (const bool consistent : {true, false}) {
    const auto per_length = nodal_to_per_length(nodal, arc, consistent);
    structure::StripLoads loads;
    for (const auto& f : per_length) {
      loads.tangential.push_back(f.x());
      loads.normal.push_back(f.y());
    }
    std::vector<Vector2> relative;
    for (const auto& p : strip.stations) relative.push_back(p - strip.stations[0]);
    const auto total = body::integrate_strip_loads(arc, relative, loads);
    EXPECT_LT((total.force - f_nodal).norm(), 1e-12);
    if (consistent) {
      EXPECT_LT(std::abs(total.moment - m_nodal), 1e-13);
    } else {
      EXPECT_GT(std::abs(total.moment - m_nodal), 1e-6);  // lumped: moment only to O(h^2)
    }
  }
}

}  // namespace
}  // namespace bfsi::coupling
