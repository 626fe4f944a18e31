// The interface between a thin elastic plate meshed with its real thickness (a wall patch of a 2D
// finite-volume mesh) and the beam that models it (a centre line with stations): the beam's shape moves
// the patch's nodes across the thickness, and the wall-face tractions become loads per unit length at
// the beam's stations.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::fluid::fv {

/// Where the beam lies in the mesh, in the mesh's reference coordinates: the clamp (root) point, the
/// direction of the undeformed centre line and its length.
struct PlateGeometry {
  std::string patch;               ///< the wall patch of the plate's surface
  Vector3 root = Vector3::Zero();  ///< the clamp point (z = 0)
  double direction = 0.0;          ///< angle of the undeformed centre line from +x (rad)
  double length = 0.0;             ///< of the beam, root to tip (m)
};

/// One plate. Every node of the patch gets material coordinates (s, n) on the undeformed plate once:
/// s along the centre line from the root (clamped to [0, L] for the shape; a point beyond either end
/// follows the end's tangent), n the signed offset along the centre line's left normal. A deformed
/// centre line c(s) with unit tangent t(s) then places it at c(s) + n k x t(s): the consistent mapping of
/// the beam's displacement and rotation across the thickness. Each wall face keeps the s of its centre,
/// clamped to [0, L].
class PlateInterface {
 public:
  /// Throws core::InputError if the patch is missing, or if a node of it lies farther than
  /// `tolerance_factor` x the plate's half-thickness + L from the centre line's segment (a root or a
  /// direction that does not match the mesh).
  PlateInterface(const mesh::Mesh& reference, PlateGeometry geometry);

  /// The same plate on a new mesh whose patch has the same nodes (re-meshing): `new_of_old` gives the
  /// new index of each node of the mesh this interface was made for. The nodes keep their material
  /// coordinates, each face takes the mean of its nodes' (exact for the straight plate the constructor
  /// projects on). Throws core::LogicError if the new patch's nodes are not the old ones.
  PlateInterface rebased(const mesh::Mesh& mesh, std::span<const mesh::Index> new_of_old) const;

  /// The interface as checkpoint records, and back: the material coordinates a re-meshed run carries
  /// (rebased()), which its current reference mesh (the strips bent) no longer gives.
  void save(io::CheckpointWriter& out) const;
  /// Reads an interface written by save() for `mesh`; a corrupt one (or one of other nodes than the
  /// patch's) is a core::InputError naming the file.
  static PlateInterface load(io::CheckpointReader& in, const mesh::Mesh& mesh);

  const PlateGeometry& geometry() const { return geometry_; }
  /// The patch's nodes (sorted), the order of positions().
  const std::vector<mesh::Index>& nodes() const { return nodes_; }
  /// Largest |n| of the patch's nodes: half the plate's thickness.
  double half_thickness() const { return half_thickness_; }

  /// Positions of the patch's nodes on the centre line through `points` at arc lengths `stations`
  /// (mesh reference frame, the body at rest: `points[0]` is the root). The centre line is the modified
  /// Akima (makima) interpolant of the points, with its tangent at the root along the clamp direction.
  std::vector<Vector3> positions(std::span<const double> stations, std::span<const Vector2> points) const;

  /// Loads per unit length at `stations` (N/m, the components of `face_forces`) equivalent to the face
  /// forces (N, one per face of the patch): each face force is shared between the two stations around
  /// its s by the linear hat functions, F_i = sum_f phi_i(s_f) F_f, and q solves the consistent mass
  /// system  integral q phi_i ds = F_i  for q piecewise linear. The total force and its moment about
  /// the root (taken at each face's s on the centre line) are those of the face forces exactly.
  /// With the stations' current `points` (the frame of the face forces), each face force's moment
  /// about the centre line, M_f = -n_f (t . F_f) with t the chord's direction, is added as the force
  /// pair -+M_f / l k x t at the chord's ends (l its length): the couple the beam has no distributed
  /// load for, so that the moment about the root is the faces' own (exactly for a straight strip).
  std::vector<Vector2> station_loads(std::span<const double> stations, std::span<const Vector3> face_forces,
                                     std::span<const Vector2> points = {}) const;

  /// The arc length s of each face of the patch.
  const std::vector<double>& face_stations() const { return face_s_; }

 private:
  PlateInterface() = default;
  PlateGeometry geometry_;
  Vector2 tangent_ = Vector2::UnitX(), normal_ = Vector2::UnitY();
  std::vector<mesh::Index> nodes_;
  std::vector<double> node_s_, node_n_;
  std::vector<double> face_s_, face_n_;
  double half_thickness_ = 0.0;
};

}  // namespace bfsi::fluid::fv
