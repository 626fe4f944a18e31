// Fuzzes bfsi's side of the Gmsh import: the conversion of what Gmsh's API returns for a .msh file
// (mesh::detail::mesh_from_gmsh) and the mesh built from it (face matching, patches, metrics, the
// validity and quality checks). Gmsh's own .msh parser is a system library, neither instrumented
// nor bfsi's code; the bytes encode the arrays it returns, read in order (missing bytes are 0):
//   dim (2 + b % 2), node mode m, node count n (b % 65); per node a u16 tag if m & 1 (else tag
//   i + 1, plus 2^33 if m & 2: sparse tags), x, y (and z in 3D, or in 2D if m & 4) as i8 / 4;
//   then blocks of cells and physical groups (see read_block).
#include <cstdint>
#include <string>
#include <vector>

#include "harness.hpp"
#include "mesh/gmsh_internal.hpp"
#include "mesh/mesh.hpp"
#include "mesh/quality.hpp"

using namespace bfsi;
using mesh::detail::GmshArrays;
using mesh::detail::GmshElements;

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t u8() { return position_ < size_ ? data_[position_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }

 private:
  const std::uint8_t* data_;
  std::size_t size_, position_ = 0;
};

int nodes_per_element(int gmsh_type) {
  static const int table[] = {1, 2, 3, 4, 4, 8, 6, 5};  // type 0 (unknown to Gmsh) gets one node
  return gmsh_type >= 0 && gmsh_type < 8 ? table[gmsh_type] : 1;
}

/// A getElements answer: count (b % 4) blocks of type (b % `n_types`, shifted by `first_type`), each of
/// b % 33 elements on nodes picked by one byte each among the n defined tags and one undefined.
GmshElements read_block(Bytes& in, const std::vector<std::size_t>& tags, int first_type, int n_types,
                        std::size_t& next_tag) {
  GmshElements block;
  const int n_blocks = in.u8() % 4;
  for (int b = 0; b < n_blocks; ++b) {
    const int type = first_type + in.u8() % n_types;
    const int count = in.u8() % 33;
    block.types.push_back(type);
    auto& element_tags = block.tags.emplace_back();
    auto& nodes = block.nodes.emplace_back();
    for (int e = 0; e < count; ++e) {
      element_tags.push_back(next_tag++);
      for (int k = 0; k < nodes_per_element(type); ++k) {
        const std::size_t pick = in.u8() % (tags.size() + 1);
        nodes.push_back(pick < tags.size() ? tags[pick] : tags.size() + 7);
      }
    }
  }
  return block;
}

GmshArrays decode(Bytes& in) {
  GmshArrays a;
  a.dim = 2 + in.u8() % 2;
  const std::uint8_t mode = in.u8();
  const int n = in.u8() % 65;
  for (int i = 0; i < n; ++i) {
    std::size_t tag = (mode & 1) ? in.u16() : static_cast<std::size_t>(i + 1);
    if (mode & 2) tag += std::size_t{1} << 33;
    a.node_tags.push_back(tag);
    const double x = static_cast<std::int8_t>(in.u8()) / 4.0, y = static_cast<std::int8_t>(in.u8()) / 4.0;
    const double z = (a.dim == 3 || (mode & 4)) ? static_cast<std::int8_t>(in.u8()) / 4.0 : 0.0;
    a.coords.insert(a.coords.end(), {x, y, z});
  }
  std::size_t next_tag = 1;
  // Cells: Gmsh types 2 (triangle) to 7 (pyramid), and 0 and 8 (not supported).
  a.cells = read_block(in, a.node_tags, 0, 9, next_tag);
  static const char* names[] = {"", "wall", "inlet", "outlet", "wall"};
  const int n_groups = in.u8() % 4;
  for (int g = 0; g < n_groups; ++g) {
    auto& group = a.groups.emplace_back();
    group.name = names[in.u8() % 5];
    group.tag = in.u8();
    const int n_entities = in.u8() % 3;
    // Faces: Gmsh types 1 (line) to 3 (quadrilateral), and 0 (a point).
    for (int e = 0; e < n_entities; ++e) group.entities.push_back(read_block(in, a.node_tags, 0, 4, next_tag));
  }
  return a;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const GmshArrays arrays = decode(in);
  return fuzz::run_one([&] {
    const mesh::Mesh m(mesh::detail::mesh_from_gmsh(arrays, "fuzz.msh"));
    const mesh::Index bad = mesh::first_invalid_cell(m);
    const auto quality = mesh::assess_quality(m);
    volatile std::size_t sink =
        static_cast<std::size_t>(bad + 1) + quality.to_text().size() + quality.to_json().dump().size();
    (void)sink;
  });
}
