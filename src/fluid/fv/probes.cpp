// Point probes of the flow field.
#include "fluid/fv/probes.hpp"

#include <limits>

namespace bfsi::fluid::fv {

Probes::Probes(const mesh::Mesh& mesh, std::vector<Vector3> points) : mesh_(mesh), points_(std::move(points)) {
  cells_.reserve(points_.size());
  for (const Vector3& x : points_) {
    Index best = 0;
    double distance = std::numeric_limits<double>::max();
    for (Index c = 0; c < mesh_.n_cells(); ++c) {
      const double d = (mesh_.cell_centre(c) - x).squaredNorm();
      if (d < distance) {
        distance = d;
        best = c;
      }
    }
    cells_.push_back(best);
  }
}

std::vector<Primitive> Probes::sample(const Solver& solver) const {
  GradientField grad(mesh_.n_cells(), kNumVars);
  solver.discretisation().spatial().gradients(solver.discretisation().state(), solver.time(), grad);
  std::vector<Primitive> out;
  out.reserve(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Index c = cells_[k];
    const Vector3 dx = points_[k] - mesh_.cell_centre(c);
    Primitive w = solver.primitive(c);
    for (int v = 0; v < kNumVars; ++v) w[v] += grad.of(v, c).dot(dx);
    out.push_back(w);
  }
  return out;
}

}  // namespace bfsi::fluid::fv
