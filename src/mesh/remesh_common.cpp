// The functions of mesh/remesh.hpp that need no Gmsh: the current cell sizes and the node matching.
#include "mesh/remesh.hpp"

#include <bit>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"

namespace bfsi::mesh {

std::vector<double> node_sizes(const Mesh& m) {
  BFSI_REQUIRE(m.dim() == 2, core::InputError("re-meshing: only 2D meshes are supported"));
  std::vector<double> sum(std::size_t(m.n_nodes()), 0.0);
  std::vector<int> count(std::size_t(m.n_nodes()), 0);
  for (Index f = 0; f < m.n_faces(); ++f) {  // in 2D the faces are the edges
    const double length = m.face_area_magnitude(f);
    for (const Index v : m.face_nodes(f)) {
      sum[std::size_t(v)] += length;
      ++count[std::size_t(v)];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) sum[v] = count[v] > 0 ? sum[v] / count[v] : 0.0;
  return sum;
}

std::vector<Index> match_nodes(const Mesh& from, const Mesh& to) {
  struct Key {
    std::uint64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<std::uint64_t>{}(k.x * 0x9E3779B97F4A7C15ULL ^ (k.y + 0x632BE59BD9B4E019ULL) ^ (k.z << 1));
    }
  };
  const auto key = [](const Vector3& p) {
    return Key{std::bit_cast<std::uint64_t>(p.x() + 0.0), std::bit_cast<std::uint64_t>(p.y() + 0.0),
               std::bit_cast<std::uint64_t>(p.z() + 0.0)};
  };
  std::unordered_map<Key, Index, Hash> at;
  for (Index v = 0; v < to.n_nodes(); ++v) at.emplace(key(to.nodes()[std::size_t(v)]), v);
  std::vector<Index> out(std::size_t(from.n_nodes()), -1);
  for (Index v = 0; v < from.n_nodes(); ++v) {
    const auto hit = at.find(key(from.nodes()[std::size_t(v)]));
    if (hit != at.end()) out[std::size_t(v)] = hit->second;
  }
  return out;
}

}  // namespace bfsi::mesh
