// The mesh serialiser (mesh/mesh_checkpoint.hpp): a mesh written as checkpoint records and read back is
// the same mesh, bitwise (nodes, cells, faces in order with their owners, patches, metrics), for mixed
// 2D cells moved off their places and 3D cells; a corrupt record is an input error naming the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/mesh_checkpoint.hpp"

namespace {

namespace fs = std::filesystem;
using namespace bfsi::mesh;
using bfsi::Vector3;

fs::path scratch() {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_mesh_checkpoint_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

void expect_same(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.dim(), b.dim());
  ASSERT_EQ(a.n_nodes(), b.n_nodes());
  ASSERT_EQ(a.n_cells(), b.n_cells());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  ASSERT_EQ(a.n_interior_faces(), b.n_interior_faces());
  for (Index v = 0; v < a.n_nodes(); ++v) EXPECT_EQ(a.nodes()[v], b.nodes()[v]);
  for (Index c = 0; c < a.n_cells(); ++c) {
    EXPECT_EQ(a.cell_type(c), b.cell_type(c));
    const auto x = a.cell_nodes(c), y = b.cell_nodes(c);
    EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end()));
    EXPECT_EQ(a.cell_volume(c), b.cell_volume(c));
    EXPECT_EQ(a.cell_centre(c), b.cell_centre(c));
  }
  for (Index f = 0; f < a.n_faces(); ++f) {
    const auto x = a.face_nodes(f), y = b.face_nodes(f);
    EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << "face " << f;
    EXPECT_EQ(a.owner(f), b.owner(f));
    EXPECT_EQ(a.neighbour(f), b.neighbour(f));
    EXPECT_EQ(a.face_area(f), b.face_area(f));
  }
  ASSERT_EQ(a.patches().size(), b.patches().size());
  for (std::size_t p = 0; p < a.patches().size(); ++p) {
    EXPECT_EQ(a.patches()[p].name, b.patches()[p].name);
    EXPECT_EQ(a.patches()[p].first_face, b.patches()[p].first_face);
    EXPECT_EQ(a.patches()[p].n_faces, b.patches()[p].n_faces);
  }
}

Mesh round_trip(const Mesh& mesh, const fs::path& file) {
  {
    bfsi::io::CheckpointWriter out(file, "test-mesh-1");
    save_mesh(out, mesh);
    out.tag("after");
    out.commit();
  }
  bfsi::io::CheckpointReader in(file, "test-mesh-1", "a test checkpoint");
  Mesh back = load_mesh(in);
  in.read_tag("after");
  return back;
}

TEST(MeshCheckpoint, A2DMeshOfMixedCellsMovedOffItsPlacesComesBackBitwise) {
  // Two quadrilaterals and two triangles, patches in the order given, one of them empty.
  MeshData d;
  d.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0.5, 0}};
  d.add_cell(CellType::quadrilateral, std::vector<Index>{0, 1, 4, 3});
  d.add_cell(CellType::quadrilateral, std::vector<Index>{1, 2, 5, 4});
  d.add_cell(CellType::triangle, std::vector<Index>{2, 6, 5});
  const Index wall = d.patch_id("wall"), outlet = d.patch_id("outlet");
  d.patch_id("unused");
  for (const auto& [a, b] : std::vector<std::pair<Index, Index>>{{0, 1}, {1, 2}, {4, 3}, {5, 4}, {3, 0}}) {
    d.add_boundary_face(wall, std::vector<Index>{a, b});
  }
  d.add_boundary_face(outlet, std::vector<Index>{2, 6});
  d.add_boundary_face(outlet, std::vector<Index>{6, 5});
  Mesh mesh(d);
  std::vector<Vector3> moved = mesh.nodes();
  moved[4] += Vector3(0.1 / 3.0, -0.07, 0.0);
  mesh.set_nodes(moved);
  const Mesh back = round_trip(mesh, scratch() / "mixed.bin");
  expect_same(mesh, back);
}

TEST(MeshCheckpoint, A3DBoxOfPrismsComesBackBitwise) {
  BoxSpec spec;
  spec.dim = 3;
  spec.cells = {3, 2, 2};
  spec.type = CellType::prism;
  const Mesh mesh(generate_box(spec));
  expect_same(mesh, round_trip(mesh, scratch() / "box.bin"));
}

TEST(MeshCheckpoint, ACorruptMeshIsAnInputErrorNamingTheFile) {
  const auto file = scratch() / "corrupt.bin";
  {
    bfsi::io::CheckpointWriter out(file, "test-mesh-1");
    out.tag("mesh");
    out.integer(2);
    out.text("");
    out.integer(3);
    out.vectors({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)});
    out.integer(1);
    out.integer(0);  // a triangle
    out.integer(3);
    for (int v : {0, 1, 7}) out.integer(v);  // on a node that is not there
    out.integer(0);
    out.integer(0);
    out.integer(0);
    out.commit();
  }
  bfsi::io::CheckpointReader in(file, "test-mesh-1", "a test checkpoint");
  try {
    load_mesh(in);
    FAIL() << "no error";
  } catch (const bfsi::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be rebuilt"), std::string::npos) << e.what();
  }
}

}  // namespace
