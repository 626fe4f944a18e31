// Unit tests of the errors for broken meshes: each is one line naming the file, the element (its tag
// in the mesh file), its type and where it sits. Meshes come as Gmsh's API returns them
// (detail::mesh_from_gmsh) and, for one of each, as a .msh file read through Gmsh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "mesh/gmsh_internal.hpp"
#include "mesh/gmsh_io.hpp"
#include "mesh/mesh.hpp"

using namespace bfsi;
using namespace bfsi::mesh;
using detail::GmshArrays;
using detail::GmshElements;

namespace {

/// The unit square, nodes 1 (0, 0), 2 (1, 0), 3 (1, 1), 4 (0, 1) and 5 (0.5, 0.25) inside.
GmshArrays square() {
  GmshArrays a;
  a.dim = 2;
  a.node_tags = {1, 2, 3, 4, 5};
  a.coords = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.25, 0};
  return a;
}

/// Triangles with tags 11, 12, ... on the given node tags.
GmshElements triangles(const std::vector<std::vector<std::size_t>>& nodes) {
  GmshElements e;
  e.types = {2};
  e.tags.emplace_back();
  e.nodes.emplace_back();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    e.tags[0].push_back(11 + k);
    e.nodes[0].insert(e.nodes[0].end(), nodes[k].begin(), nodes[k].end());
  }
  return e;
}

/// A patch of lines with tags 101, 102, ...
detail::GmshGroup lines(const std::string& name, const std::vector<std::vector<std::size_t>>& nodes,
                        std::size_t first_tag = 101) {
  detail::GmshGroup g;
  g.name = name;
  g.tag = 1;
  GmshElements& e = g.entities.emplace_back();
  e.types = {1};
  e.tags.emplace_back();
  e.nodes.emplace_back();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    e.tags[0].push_back(first_tag + k);
    e.nodes[0].insert(e.nodes[0].end(), nodes[k].begin(), nodes[k].end());
  }
  return g;
}

/// The two triangles 11 (1 2 3) and 12 (1 3 4) of the square with every edge in patch wall.
GmshArrays two_triangles() {
  GmshArrays a = square();
  a.cells = triangles({{1, 2, 3}, {1, 3, 4}});
  a.groups = {lines("wall", {{1, 2}, {2, 3}, {3, 4}, {4, 1}})};
  return a;
}

/// The message of the core::InputError that building the mesh throws ("" if none).
std::string error_of(const GmshArrays& a) {
  try {
    const Mesh m(detail::mesh_from_gmsh(a, "square.msh"));
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return "";
}

void expect_contains(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << part << " in: " << message;
}

}  // namespace

TEST(MeshErrors, ValidSquareHasNone) {
  EXPECT_EQ(error_of(two_triangles()), "");
  const Mesh m(detail::mesh_from_gmsh(two_triangles(), "square.msh"));
  EXPECT_EQ(m.patch("wall").n_faces, 4);
  EXPECT_NEAR(m.total_volume(), 1.0, 1e-14);
}

TEST(MeshErrors, RepeatedNodeIsADegenerateElement) {
  GmshArrays a = two_triangles();
  a.cells = triangles({{1, 2, 3}, {1, 3, 4}, {1, 4, 4}});
  expect_contains(error_of(a), {"square.msh: element 13 (triangle at (0, 0.666667))", "degenerate element"});
}

TEST(MeshErrors, ZeroAreaIsADegenerateElement) {
  GmshArrays a = square();
  a.coords[13] = 0.0;  // node 5 on the edge 1-2
  a.cells = triangles({{1, 2, 3}, {1, 3, 4}, {1, 5, 2}});
  a.groups = {lines("wall", {{1, 5}, {5, 2}, {2, 3}, {3, 4}, {4, 1}})};
  expect_contains(error_of(a), {"square.msh: element 13 (triangle at (0.5, 0))", "degenerate"});
}

TEST(MeshErrors, DuplicateElementsAreNamed) {
  GmshArrays a = two_triangles();
  a.cells = triangles({{1, 2, 3}, {1, 3, 4}, {3, 1, 2}});
  expect_contains(error_of(a),
                  {"element 13 (triangle at (0.666667, 0.333333))", "same nodes as element 11", "duplicate element"});
}

TEST(MeshErrors, FoldedElementIsInverted) {
  // Triangle 12 (1 2 5) lies over triangle 11 (1 2 3) across their shared edge 1-2.
  GmshArrays a = square();
  a.cells = triangles({{1, 2, 3}, {1, 2, 5}});
  a.groups = {lines("wall", {{2, 3}, {3, 1}, {2, 5}, {5, 1}})};
  expect_contains(error_of(a), {"element 12 (triangle at (0.5, 0.0833333))", "same side of its face at (0.5, 0)",
                                "element 11", "inverted"});
}

TEST(MeshErrors, MoreThanTwoCellsOnAFace) {
  GmshArrays a = square();
  a.coords[13] = -0.5;  // node 5 below the edge 1-2
  a.cells = triangles({{1, 2, 3}, {1, 2, 5}, {1, 2, 4}});
  expect_contains(error_of(a), {"element 13 (triangle", "also a face of element 11 and element 12",
                                "more than two cells on one face"});
}

TEST(MeshErrors, BoundaryElementOnNoCellFaceIsUnmatched) {
  GmshArrays a = two_triangles();
  a.groups.push_back(lines("inlet", {{2, 4}}, 201));  // the other diagonal: no edge of a cell
  expect_contains(error_of(a), {"square.msh: element 201 of patch 'inlet', at (0.5, 0.5)",
                                "is no face of any cell: unmatched face"});
}

TEST(MeshErrors, BoundaryElementInsideTheMesh) {
  GmshArrays a = two_triangles();
  a.groups.push_back(lines("inlet", {{1, 3}}, 201));  // the shared diagonal
  expect_contains(error_of(a),
                  {"element 201 of patch 'inlet'", "lies between element 11 and element 12", "not on the boundary"});
}

TEST(MeshErrors, FaceInTwoPatches) {
  GmshArrays a = two_triangles();
  a.groups.push_back(lines("inlet", {{4, 1}}, 201));
  expect_contains(error_of(a), {"element 201 of patch 'inlet', at (0, 0.5)", "also in patch 'wall'"});
}

TEST(MeshErrors, BoundaryFaceInNoPatchIsAMissingPatch) {
  GmshArrays a = two_triangles();
  a.groups = {lines("wall", {{1, 2}, {2, 3}, {3, 4}})};  // edge 4-1 in no patch
  expect_contains(error_of(a), {"element 12 (triangle at (0.333333, 0.666667)): its face at (0, 0.5)",
                                "in no patch (1 such faces)", "missing patch", "unmatched faces"});
}

TEST(MeshErrors, NonConformingFacesAreUnmatched) {
  // Quadrilateral 21 on top of triangles 11 and 12 whose edges split its lower edge at node 5.
  GmshArrays a;
  a.dim = 2;
  a.node_tags = {1, 2, 3, 4, 5, 6};
  a.coords = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0, 1, 0, 0, 1, -1, 0};
  a.cells = triangles({{1, 5, 6}, {5, 2, 6}});
  a.cells.types.push_back(3);
  a.cells.tags.push_back({21});
  a.cells.nodes.push_back({1, 2, 3, 4});
  a.groups = {lines("wall", {{2, 3}, {3, 4}, {4, 1}, {1, 6}, {6, 2}})};
  expect_contains(error_of(a), {"in no patch", "unmatched faces"});
}

TEST(MeshErrors, MeshWithoutPatchesKeepsUnassigned) {
  GmshArrays a = two_triangles();
  a.groups.clear();
  const Mesh m(detail::mesh_from_gmsh(a, "square.msh"));
  EXPECT_EQ(m.patch("unassigned").n_faces, 4);
}

TEST(MeshErrors, NodesTheFileDoesNotDefine) {
  GmshArrays a = two_triangles();
  a.cells = triangles({{1, 2, 3}, {1, 3, 9}});
  expect_contains(error_of(a), {"square.msh: element 12 is on node 9, which the file does not define"});
  a = two_triangles();
  a.node_tags[4] = 4;
  expect_contains(error_of(a), {"square.msh: node 4 is defined twice"});
  a = two_triangles();
  a.groups.push_back(lines("inlet", {{1, 5}}, 201));
  expect_contains(error_of(a), {"element 201 of patch 'inlet' is on node 5, which no cell uses"});
}

TEST(MeshErrors, SparseNodeTagsNeedNoDenseTable) {
  // Tags up to 2^40: the conversion must not allocate a table of that size.
  GmshArrays a = two_triangles();
  const std::size_t big = std::size_t{1} << 40;
  for (auto& t : a.node_tags) t += big;
  for (auto& n : a.cells.nodes[0]) n += big;
  for (auto& n : a.groups[0].entities[0].nodes[0]) n += big;
  EXPECT_EQ(error_of(a), "");
}

TEST(MeshErrors, UnsupportedElementType) {
  GmshArrays a = two_triangles();
  a.cells.types.push_back(9);  // second-order triangle
  a.cells.tags.push_back({31});
  a.cells.nodes.push_back({1, 2, 3, 4, 5, 1});
  expect_contains(error_of(a), {"element 31 has type 9, which is not supported"});
}

TEST(MeshErrors, DuplicateElementInAMshFile) {
  // The same through Gmsh: a .msh 2.2 file whose element 6 repeats element 5.
  const auto file = std::filesystem::temp_directory_path() / "bfsi_test_mesh_duplicate.msh";
  {
    std::ofstream out(file);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
           "$PhysicalNames\n2\n1 1 \"wall\"\n2 2 \"fluid\"\n$EndPhysicalNames\n"
           "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
           "$Elements\n7\n"
           "1 1 2 1 1 1 2\n2 1 2 1 1 2 3\n3 1 2 1 1 3 4\n4 1 2 1 1 4 1\n"
           "5 2 2 2 1 1 2 3\n6 2 2 2 1 2 3 1\n7 2 2 2 1 1 3 4\n$EndElements\n";
  }
  try {
    const Mesh m(read_msh(file));
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    expect_contains(e.what(), {"bfsi_test_mesh_duplicate.msh: element 6 (triangle", "same nodes as element 5",
                               "duplicate element"});
  }
  std::filesystem::remove(file);
}
