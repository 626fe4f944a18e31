// Unit tests of the mesh: connectivity, metrics of every cell type, patches, generators, import.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/mesh.hpp"
#include "mesh/quality.hpp"

using namespace bfsi;
using namespace bfsi::mesh;

namespace {

/// Sum over every cell of |sum of its outward area vectors|: zero for closed cells.
double max_closure(const Mesh& m) {
  return assess_quality(m).max_closure_error;
}

}  // namespace

TEST(Mesh, SingleQuadMetrics) {
  MeshData d;
  d.dim = 2;
  d.nodes = {Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(2, 1, 0), Vector3(0, 1, 0)};
  const std::vector<Index> cell{0, 1, 2, 3};
  d.add_cell(CellType::quadrilateral, cell);
  const Index wall = d.patch_id("wall");
  for (int k = 0; k < 4; ++k) {
    const std::vector<Index> edge{k, (k + 1) % 4};
    d.add_boundary_face(wall, edge);
  }
  const Mesh m(d);
  EXPECT_EQ(m.n_cells(), 1);
  EXPECT_EQ(m.n_faces(), 4);
  EXPECT_EQ(m.n_interior_faces(), 0);
  EXPECT_NEAR(m.cell_volume(0), 2.0, 1e-14);
  EXPECT_NEAR(m.cell_centre(0).x(), 1.0, 1e-14);
  EXPECT_NEAR(m.cell_centre(0).y(), 0.5, 1e-14);
  for (Index f = 0; f < 4; ++f) {
    EXPECT_GT(m.face_area(f).dot(m.face_centre(f) - m.cell_centre(0)), 0.0);
    EXPECT_EQ(m.neighbour(f), -1);
  }
  EXPECT_EQ(m.patch("wall").n_faces, 4);
  EXPECT_THROW((void)m.patch("wal"), core::InputError);
}

TEST(Mesh, UnitCubeOfEveryType) {
  for (CellType type : {CellType::tetrahedron, CellType::prism, CellType::hexahedron}) {
    BoxSpec spec;
    spec.dim = 3;
    spec.type = type;
    spec.cells = {3, 4, 2};
    spec.length = Vector3(1.0, 2.0, 0.5);
    const Mesh m(generate_box(spec));
    EXPECT_NEAR(m.total_volume(), 1.0, 1e-12) << to_string(type);
    EXPECT_LT(max_closure(m), 1e-13) << to_string(type);
    for (const char* name : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
      ASSERT_TRUE(m.has_patch(name)) << name;
      double area = 0.0;
      const Patch& p = m.patch(name);
      for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) area += m.face_area_magnitude(f);
      const double expected = std::string(name)[0] == 'x' ? 1.0 : std::string(name)[0] == 'y' ? 0.5 : 2.0;
      EXPECT_NEAR(area, expected, 1e-12) << name << " " << to_string(type);
    }
    EXPECT_FALSE(m.has_patch("unassigned"));
    const auto q = assess_quality(m);
    EXPECT_EQ(q.cells_by_type.count(to_string(type)), 1u);
  }
}

TEST(Mesh, RectangleTrianglesAndQuads) {
  for (CellType type : {CellType::triangle, CellType::quadrilateral}) {
    BoxSpec spec;
    spec.type = type;
    spec.cells = {5, 3, 1};
    spec.length = Vector3(2.0, 1.0, 1.0);
    const Mesh m(generate_box(spec));
    EXPECT_EQ(m.dim(), 2);
    EXPECT_EQ(m.n_cells(), type == CellType::triangle ? 30 : 15);
    EXPECT_NEAR(m.total_volume(), 2.0, 1e-13);
    EXPECT_LT(max_closure(m), 1e-14);
    EXPECT_EQ(m.patch("xmin").n_faces, 3);
    EXPECT_EQ(m.patch("ymax").n_faces, 5);
    // Every interior face: owner < neighbour, and the area vector points from owner to neighbour.
    for (Index f = 0; f < m.n_interior_faces(); ++f) {
      EXPECT_LT(m.owner(f), m.neighbour(f));
      EXPECT_GT(m.face_area(f).dot(m.cell_centre(m.neighbour(f)) - m.cell_centre(m.owner(f))), 0.0);
    }
  }
}

TEST(Mesh, JitteredMeshesStayClosed) {
  BoxSpec spec;
  spec.dim = 3;
  spec.type = CellType::hexahedron;
  spec.cells = {4, 4, 4};
  MeshData d = generate_box(spec);
  jitter_interior_nodes(d, 0.3 / 4, 7u);
  const Mesh m(d);
  EXPECT_NEAR(m.total_volume(), 1.0, 1e-12);  // warped faces still tile the box
  EXPECT_LT(max_closure(m), 1e-13);
  const auto q = assess_quality(m);
  EXPECT_GT(q.max_non_orthogonality_deg, 5.0);
}

TEST(Mesh, SetNodesRecomputesMetrics) {
  BoxSpec spec;
  spec.cells = {2, 2, 1};
  Mesh m(generate_box(spec));
  std::vector<Vector3> moved = m.nodes();
  for (auto& x : moved) x *= 2.0;
  m.set_nodes(moved);
  EXPECT_NEAR(m.total_volume(), 4.0, 1e-13);
}

TEST(Mesh, ChannelCylinderAndNacaGenerators) {
  ChannelCylinderSpec cyl;
  cyl.size = 0.05;
  cyl.cylinder_size = 0.02;
  const Mesh c(generate_channel_cylinder(cyl));
  const double pi = 3.14159265358979;
  EXPECT_NEAR(c.total_volume(), 2.2 * 0.41 - pi * 0.05 * 0.05, 5e-4);  // polygonal cylinder
  for (const char* name : {"inlet", "outlet", "walls", "cylinder"}) EXPECT_TRUE(c.has_patch(name));

  cyl.dim = 3;
  cyl.layers = 2;
  const Mesh c3(generate_channel_cylinder(cyl));
  EXPECT_NEAR(c3.total_volume(), (2.2 * 0.41 - pi * 0.05 * 0.05) * 0.05, 2e-5);
  for (const char* name : {"inlet", "outlet", "walls", "cylinder", "front", "back"}) EXPECT_TRUE(c3.has_patch(name));
  EXPECT_FALSE(c3.has_patch("unassigned"));

  AirfoilSpec foil;
  foil.farfield_radius = 20.0;
  foil.surface_size = 0.05;
  foil.edge_size = 0.01;
  foil.growth = 0.3;
  const Mesh a(generate_naca0012(foil));
  double perimeter = 0.0;
  const Patch& wall = a.patch("wall");
  for (Index f = wall.first_face; f < wall.first_face + wall.n_faces; ++f) perimeter += a.face_area_magnitude(f);
  EXPECT_NEAR(perimeter, 2.0 * 1.0194, 0.01);                    // NACA 0012 perimeter is about 2.039 chords
  EXPECT_NEAR(a.total_volume(), pi * 400.0, 0.03 * pi * 400.0);  // coarse polygonal far field
  EXPECT_FALSE(a.has_patch("unassigned"));
}

TEST(Mesh, ReadsWhatItWrote) {
  const auto file = std::filesystem::temp_directory_path() / "bfsi_test_mesh_box.msh";
  BoxSpec spec;
  spec.dim = 3;
  spec.type = CellType::prism;
  spec.cells = {2, 3, 2};
  const Mesh written(generate_box(spec, file));
  const Mesh read(read_msh(file));
  EXPECT_EQ(read.n_cells(), written.n_cells());
  EXPECT_EQ(read.n_faces(), written.n_faces());
  EXPECT_EQ(read.patch("zmax").n_faces, written.patch("zmax").n_faces);
  EXPECT_NEAR(read.total_volume(), 1.0, 1e-12);
  std::filesystem::remove(file);
  EXPECT_THROW(read_msh("/nonexistent/file.msh"), core::InputError);
}

TEST(Mesh, ExtrudedCopyForGmshToFoam) {
  const auto file = std::filesystem::temp_directory_path() / "bfsi_test_mesh_naca_extruded.msh";
  AirfoilSpec foil;
  foil.farfield_radius = 20.0;
  foil.surface_size = 0.05;
  foil.edge_size = 0.01;
  foil.growth = 0.3;
  const MeshData flat = generate_naca0012(foil);
  write_msh_extruded(flat, 0.1, file);
  const MeshData layer = read_msh(file);
  EXPECT_EQ(layer.dim, 3);
  EXPECT_EQ(layer.nodes.size(), 2 * flat.nodes.size());
  EXPECT_EQ(layer.n_cells(), flat.n_cells());  // one prism per triangle
  for (CellType t : layer.cell_types) EXPECT_EQ(t, CellType::prism);
  const Mesh m2(flat), m3(layer);  // the 3D mesh would throw on a negative volume
  EXPECT_NEAR(m3.total_volume(), 0.1 * m2.total_volume(), 1e-9 * m2.total_volume());
  for (const char* name : {"wall", "farfield"}) EXPECT_EQ(m3.patch(name).n_faces, m2.patch(name).n_faces);
  EXPECT_EQ(m3.patch("frontAndBack").n_faces, 2 * m2.n_cells());
  EXPECT_EQ(m3.n_boundary_faces(), m3.patch("frontAndBack").n_faces + m2.n_boundary_faces());
  std::filesystem::remove(file);

  BoxSpec cube;
  cube.dim = 3;
  cube.type = CellType::hexahedron;
  EXPECT_THROW(write_msh_extruded(generate_box(cube), 0.1, file), core::InputError);
  EXPECT_THROW(write_msh_extruded(flat, 0.0, file), core::InputError);
}

TEST(Mesh, RejectsNonManifoldFaces) {
  MeshData d;
  d.dim = 2;
  d.nodes = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0), Vector3(-1, 0.5, 0)};
  d.add_cell(CellType::triangle, std::vector<Index>{0, 1, 2});
  d.add_cell(CellType::triangle, std::vector<Index>{1, 3, 2});
  d.add_cell(CellType::triangle, std::vector<Index>{1, 2, 4});
  EXPECT_THROW(Mesh{d}, core::InputError);
}
