// The functions of mesh/gmsh_io.hpp that need no Gmsh (the others are in the Gmsh module).
#include "mesh/gmsh_io.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace bfsi::mesh {

double naca0012_half_thickness(double x) {
  return 0.594689181 * (0.298222773 * std::sqrt(x) - 0.127125232 * x - 0.357907906 * x * x + 0.291984971 * x * x * x -
                        0.105174606 * x * x * x * x);
}

void jitter_interior_nodes(MeshData& data, double amplitude, unsigned seed) {
  std::vector<char> on_boundary(data.nodes.size(), 0);
  for (Index v : data.bface_nodes) on_boundary[static_cast<std::size_t>(v)] = 1;
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> offset(-amplitude, amplitude);
  for (std::size_t v = 0; v < data.nodes.size(); ++v) {
    if (on_boundary[v]) continue;
    for (int k = 0; k < data.dim; ++k) data.nodes[v][k] += offset(generator);
  }
}

}  // namespace bfsi::mesh
