// Wall loads of the finite-volume solver: per-face traction forces of one residual evaluation summed
// per patch into forces and moments (the paper's Eqs. 17-18), and their coefficients.
#pragma once

#include <string>
#include <vector>

#include "fluid/fv/settings.hpp"
#include "fluid/fv/spatial_residual.hpp"

namespace bfsi::fluid::fv {

/// Forces (N, or N/m in 2D) and moment (about Settings::moment_point) on one patch. The pressure part
/// uses p - p_inf, which integrates to the same total over a closed body.
struct PatchLoads {
  std::string patch;
  Vector3 pressure_force = Vector3::Zero();
  Vector3 viscous_force = Vector3::Zero();
  Vector3 moment = Vector3::Zero();
  Vector3 force() const { return pressure_force + viscous_force; }
};

/// Non-dimensional loads: force / (q_inf A_ref), moment / (q_inf A_ref L_ref).
struct Coefficients {
  double lift = 0.0, drag = 0.0;
  Vector3 force = Vector3::Zero();
  Vector3 moment = Vector3::Zero();  ///< 2D: the pitching moment is moment.z()
};

/// The patches whose loads are reported: Settings::load_patches, or every wall patch when empty.
std::vector<std::string> load_patch_names(const Settings& settings);

/// Loads on the named patches from the boundary forces of a residual evaluation.
std::vector<PatchLoads> patch_loads(const mesh::Mesh& mesh, const Residual& residual,
                                    const std::vector<std::string>& patches, const Vector3& moment_point);

/// Totals of `loads` as coefficients with the free stream's dynamic pressure and the reference sizes.
Coefficients load_coefficients(const std::vector<PatchLoads>& loads, const Settings& settings,
                               const Primitive& freestream);

/// Traction force (pressure part with p - p_inf, and viscous part) on each face of a patch.
std::vector<Vector3> patch_face_forces(const mesh::Mesh& mesh, const Residual& residual, const std::string& patch);

}  // namespace bfsi::fluid::fv
