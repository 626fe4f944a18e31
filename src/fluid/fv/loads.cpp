// Wall loads: patch sums of the per-face traction forces.
#include "fluid/fv/loads.hpp"

#include <Eigen/Geometry>

namespace bfsi::fluid::fv {

std::vector<std::string> load_patch_names(const Settings& settings) {
  std::vector<std::string> names = settings.load_patches;
  if (names.empty()) {
    for (const BoundarySpec& b : settings.boundaries) {
      if (is_wall(b.type)) names.push_back(b.patch);
    }
  }
  return names;
}

std::vector<PatchLoads> patch_loads(const mesh::Mesh& mesh, const Residual& residual,
                                    const std::vector<std::string>& patches, const Vector3& moment_point) {
  std::vector<PatchLoads> result;
  for (const std::string& name : patches) {
    const mesh::Patch& patch = mesh.patch(name);
    PatchLoads l;
    l.patch = name;
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const auto b = static_cast<std::size_t>(f - mesh.n_interior_faces());
      l.pressure_force += residual.pressure_force[b];
      l.viscous_force += residual.viscous_force[b];
      l.moment += (mesh.face_centre(f) - moment_point).cross(residual.pressure_force[b] + residual.viscous_force[b]);
    }
    result.push_back(l);
  }
  return result;
}

Coefficients load_coefficients(const std::vector<PatchLoads>& loads, const Settings& settings,
                               const Primitive& freestream) {
  const double speed = velocity(freestream).norm();
  const double q = 0.5 * freestream[0] * speed * speed;
  Vector3 force = Vector3::Zero(), moment = Vector3::Zero();
  for (const PatchLoads& l : loads) {
    force += l.force();
    moment += l.moment;
  }
  Coefficients c;
  c.force = force / (q * settings.reference_area);
  c.moment = moment / (q * settings.reference_area * settings.reference_length);
  c.lift = c.force.dot(settings.freestream.lift_direction());
  c.drag = c.force.dot(settings.freestream.direction());
  return c;
}

std::vector<Vector3> patch_face_forces(const mesh::Mesh& mesh, const Residual& residual, const std::string& name) {
  const mesh::Patch& patch = mesh.patch(name);
  std::vector<Vector3> forces;
  for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
    const auto b = static_cast<std::size_t>(f - mesh.n_interior_faces());
    forces.push_back(residual.pressure_force[b] + residual.viscous_force[b]);
  }
  return forces;
}

}  // namespace bfsi::fluid::fv
