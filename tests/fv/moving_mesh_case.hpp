// Shared set-ups of the moving-mesh tests: jittered boxes, random node motions, a far-field box flow
// and the deviation from a uniform state.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"

namespace bfsi::fluid::fv::testing {

struct MeshCase {
  int dim;
  mesh::CellType type;
};

inline const MeshCase kMeshCases[] = {{2, mesh::CellType::triangle},
                                      {2, mesh::CellType::quadrilateral},
                                      {3, mesh::CellType::tetrahedron},
                                      {3, mesh::CellType::prism},
                                      {3, mesh::CellType::hexahedron}};

inline std::string name_of(const MeshCase& c) {
  return fmt::format("{}D {}", c.dim, mesh::to_string(c.type));
}

inline mesh::Mesh box(const MeshCase& c, int n) {
  mesh::BoxSpec spec;
  spec.dim = c.dim;
  spec.type = c.type;
  spec.cells = {n, n, c.dim == 3 ? n : 1};
  mesh::MeshData data = mesh::generate_box(spec);
  mesh::jitter_interior_nodes(data, 0.2 / n, 7u);
  return mesh::Mesh(data);
}

/// Every node displaced at random by up to `amplitude` per direction (boundary nodes too): a motion
/// with no smoothness at all, that warps the quadrilateral faces of 3D cells.
inline std::vector<Vector3> random_positions(const mesh::Mesh& m, const std::vector<Vector3>& reference,
                                             double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<Vector3> x = reference;
  for (Vector3& p : x) {
    p.x() += u(rng);
    p.y() += u(rng);
    if (m.dim() == 3) p.z() += u(rng);
  }
  return x;
}

inline Settings farfield_settings(int dim, FluxScheme flux) {
  Settings s;
  s.freestream.mach = 0.6;
  s.freestream.alpha_deg = 17.0;
  s.freestream.beta_deg = dim == 3 ? 8.0 : 0.0;
  s.flux = flux;
  s.viscous = true;
  s.scheme = TimeScheme::bdf2;
  s.inner_iterations = 3;
  s.threads = 1;
  for (const char* p : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
    if (dim == 3 || p[0] != 'z') s.boundaries.push_back({p, BoundaryType::farfield});
  }
  return s;
}

/// Largest deviation from the state w0 over the cells, relative to the state's own scales.
inline double deviation(const Solver& solver, const Primitive& w0) {
  const double speed = velocity(w0).norm();
  double worst = 0.0;
  for (mesh::Index c = 0; c < solver.mesh().n_cells(); ++c) {
    const Primitive w = solver.primitive(c);
    worst = std::max({worst, std::abs(w[0] - w0[0]) / w0[0], (velocity(w) - velocity(w0)).norm() / speed,
                      std::abs(w[4] - w0[4]) / w0[4]});
  }
  return worst;
}

}  // namespace bfsi::fluid::fv::testing
