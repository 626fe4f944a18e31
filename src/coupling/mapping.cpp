// Consistent / conservative mapping between a fluid surface and strip stations.
#include "coupling/mapping.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace bfsi::coupling {
namespace {

using core::cross2;
using core::perp;

}  // namespace

StripSurfaceMapping::StripSurfaceMapping(const std::vector<Vector2>& surface, const std::vector<Vector2>& stations)
    : n_stations_(stations.size()) {
  BFSI_REQUIRE(stations.size() >= 2, core::InputError("strip mapping: need at least 2 stations"));
  for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
    BFSI_REQUIRE((stations[i + 1] - stations[i]).norm() > 0.0,
                 core::InputError(fmt::format("strip mapping: stations {} and {} coincide", i, i + 1)));
  }
  for (const Vector2& p : surface) {
    Attachment best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
      const Vector2 d = stations[i + 1] - stations[i];
      const double t = std::clamp((p - stations[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const Vector2 q = stations[i] + t * d;
      const double distance = (p - q).norm();
      if (distance < best_distance) {
        best_distance = distance;
        const Vector2 tangent = d.normalized();
        best.segment = i;
        best.t = t;
        best.offset = Vector2((p - q).dot(tangent), (p - q).dot(perp(tangent)));
      }
    }
    attachments_.push_back(best);
  }
}

std::vector<Vector2> StripSurfaceMapping::positions(const std::vector<Vector2>& stations) const {
  BFSI_REQUIRE(stations.size() == n_stations_, core::LogicError("strip mapping: wrong number of stations"));
  std::vector<Vector2> points;
  points.reserve(attachments_.size());
  for (const Attachment& a : attachments_) {
    const Vector2& sa = stations[a.segment];
    const Vector2& sb = stations[a.segment + 1];
    const Vector2 tangent = (sb - sa).normalized();
    points.push_back((1.0 - a.t) * sa + a.t * sb + a.offset.x() * tangent + a.offset.y() * perp(tangent));
  }
  return points;
}

std::vector<Vector2> StripSurfaceMapping::velocities(const std::vector<Vector2>& stations,
                                                     const std::vector<Vector2>& station_velocities) const {
  BFSI_REQUIRE(stations.size() == n_stations_ && station_velocities.size() == n_stations_,
               core::LogicError("strip mapping: wrong number of stations"));
  const std::vector<Vector2> points = positions(stations);
  std::vector<Vector2> velocities;
  velocities.reserve(attachments_.size());
  for (std::size_t k = 0; k < attachments_.size(); ++k) {
    const Attachment& a = attachments_[k];
    const Vector2& sa = stations[a.segment];
    const Vector2& sb = stations[a.segment + 1];
    const Vector2 d = sb - sa;
    const Vector2& va = station_velocities[a.segment];
    const Vector2& vb = station_velocities[a.segment + 1];
    const double rate = cross2(d, vb - va) / d.squaredNorm();
    const Vector2 arm = points[k] - ((1.0 - a.t) * sa + a.t * sb);
    velocities.push_back((1.0 - a.t) * va + a.t * vb + rate * perp(arm));
  }
  return velocities;
}

std::vector<Vector2> StripSurfaceMapping::forces(const std::vector<Vector2>& stations,
                                                 const std::vector<Vector2>& surface_forces) const {
  BFSI_REQUIRE(stations.size() == n_stations_, core::LogicError("strip mapping: wrong number of stations"));
  BFSI_REQUIRE(surface_forces.size() == attachments_.size(),
               core::LogicError(fmt::format("strip mapping: {} forces for {} surface points", surface_forces.size(),
                                            attachments_.size())));
  const std::vector<Vector2> points = positions(stations);
  std::vector<Vector2> nodal(n_stations_, Vector2::Zero());
  for (std::size_t k = 0; k < attachments_.size(); ++k) {
    const Attachment& a = attachments_[k];
    const Vector2& sa = stations[a.segment];
    const Vector2& sb = stations[a.segment + 1];
    const Vector2 d = sb - sa;
    const Vector2& force = surface_forces[k];
    const Vector2 arm = points[k] - ((1.0 - a.t) * sa + a.t * sb);
    const Vector2 pair = cross2(arm, force) / d.squaredNorm() * perp(d);
    nodal[a.segment] += (1.0 - a.t) * force - pair;
    nodal[a.segment + 1] += a.t * force + pair;
  }
  return nodal;
}

std::vector<Vector2> nodal_to_per_length(const std::vector<Vector2>& nodal, const std::vector<double>& arc_length,
                                         bool consistent) {
  const std::size_t n = arc_length.size();
  BFSI_REQUIRE(n >= 2 && nodal.size() == n,
               core::LogicError(fmt::format("nodal_to_per_length: {} forces, {} stations", nodal.size(), n)));
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = arc_length[i + 1] - arc_length[i];
    BFSI_REQUIRE(h[i] > 0.0, core::InputError("nodal_to_per_length: stations must increase along the strip"));
  }
  std::vector<Vector2> result(n);
  if (!consistent) {
    for (std::size_t i = 0; i < n; ++i) {
      const double w = 0.5 * ((i > 0 ? h[i - 1] : 0.0) + (i + 1 < n ? h[i] : 0.0));
      result[i] = nodal[i] / w;
    }
    return result;
  }
  // Tridiagonal M (h/3 on the diagonal per element, h/6 off it), Thomas algorithm.
  std::vector<double> diagonal(n, 0.0), lower(n, 0.0), upper(n, 0.0);
  for (std::size_t e = 0; e + 1 < n; ++e) {
    diagonal[e] += h[e] / 3.0;
    diagonal[e + 1] += h[e] / 3.0;
    upper[e] = h[e] / 6.0;
    lower[e + 1] = h[e] / 6.0;
  }
  std::vector<double> c(n);
  std::vector<Vector2> rhs = nodal;
  c[0] = upper[0] / diagonal[0];
  rhs[0] /= diagonal[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double m = diagonal[i] - lower[i] * c[i - 1];
    c[i] = i + 1 < n ? upper[i] / m : 0.0;
    rhs[i] = (rhs[i] - lower[i] * rhs[i - 1]) / m;
  }
  result[n - 1] = rhs[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) result[i] = rhs[i] - c[i] * result[i + 1];
  return result;
}

}  // namespace bfsi::coupling
