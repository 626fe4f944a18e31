// Point probes of a flow field: the primitive state at given points, from the cell that holds the
// point (the nearest cell centre) and its least-squares gradient.
#pragma once

#include <vector>

#include "fluid/fv/solver.hpp"

namespace bfsi::fluid::fv {

class Probes {
 public:
  /// Finds the cell of every point: the nearest cell centre (a point outside the mesh takes the nearest cell).
  Probes(const mesh::Mesh& mesh, std::vector<Vector3> points);

  const std::vector<Vector3>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  /// W(x) = W_c + grad W_c . (x - x_c) at every point (unlimited, second order in smooth flow).
  std::vector<Primitive> sample(const Solver& solver) const;

 private:
  const mesh::Mesh& mesh_;
  std::vector<Vector3> points_;
  std::vector<Index> cells_;
};

}  // namespace bfsi::fluid::fv
