// Mapping between a fluid surface point cloud and a strip's stations: consistent for positions and
// velocities, conservative (its transpose) for forces, so that force, moment and power are preserved.
#pragma once

#include <vector>

#include "core/types.hpp"

namespace bfsi::coupling {

/// Each surface point is attached, on the reference configuration, to the nearest segment of the
/// strip's polyline through its stations: at the projection q = (1 - t) s_a + t s_b plus an offset
/// fixed in the segment's (tangent, normal) frame.
///   consistent:    p = q + R_seg offset,   v_p = (1 - t) v_a + t v_b + w_seg k x (p - q),
///                  w_seg = (d x (v_b - v_a)) / |d|^2,  d = s_b - s_a
///   conservative:  F_a += (1 - t) F - f,  F_b += t F + f,  f = ((p - q) x F) / |d|^2 k x d
/// The force pair f carries the moment of the offset, so the station forces have the same total force,
/// the same moment about any point and the same power as the surface forces, to round-off.
class StripSurfaceMapping {
 public:
  /// `surface`: fluid surface points; `stations`: strip station points (at least 2), same frame.
  StripSurfaceMapping(const std::vector<Vector2>& surface, const std::vector<Vector2>& stations);

  std::size_t n_surface() const { return attachments_.size(); }
  std::size_t n_stations() const { return n_stations_; }

  /// Consistent: surface point positions from the current station positions.
  std::vector<Vector2> positions(const std::vector<Vector2>& stations) const;
  /// Consistent: surface point velocities from the current station positions and velocities.
  std::vector<Vector2> velocities(const std::vector<Vector2>& stations,
                                  const std::vector<Vector2>& station_velocities) const;
  /// Conservative: nodal forces (N) at the surface points to nodal forces at the stations (current positions).
  std::vector<Vector2> forces(const std::vector<Vector2>& stations, const std::vector<Vector2>& surface_forces) const;

 private:
  struct Attachment {
    std::size_t segment = 0;  // stations segment, segment + 1
    double t = 0.0;
    Vector2 offset = Vector2::Zero();  // (tangent, normal) components
  };
  std::vector<Attachment> attachments_;
  std::size_t n_stations_ = 0;
};

/// Nodal forces at stations (N) to loads per unit length (N/m) at the stations, for piecewise-
/// linear loads along the arc length `arc_length`:
///   consistent: solve M f = F with the linear-element mass matrix M_ij = integral N_i N_j ds, so
///               that the integral of f and of r x f (r piecewise linear) equal the nodal totals exactly;
///   lumped:     f_i = F_i / w_i (trapezoidal weights), total force exact, moment to O(h^2).
std::vector<Vector2> nodal_to_per_length(const std::vector<Vector2>& nodal, const std::vector<double>& arc_length,
                                         bool consistent = true);

}  // namespace bfsi::coupling
