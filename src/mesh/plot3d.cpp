// The formatted 2D Plot3D reader: numbers, merged cut points, counter-clockwise quadrilaterals and the
// patches of the block sides.
#include "mesh/plot3d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace bfsi::mesh {

namespace {

/// Reads the next number; Fortran's D exponents (1.0D+00) are accepted.
double next_number(std::istream& in, const std::string& source, const char* what) {
  std::string token;
  if (!(in >> token)) throw core::InputError(fmt::format("{}: the file ends before {}", source, what));
  std::replace_if(
      token.begin(), token.end(), [](char ch) { return ch == 'D' || ch == 'd'; }, 'e');
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || !std::isfinite(value)) {
    throw core::InputError(fmt::format("{}: '{}' is not a number ({})", source, token, what));
  }
  return value;
}

int next_count(std::istream& in, const std::string& source, const char* what) {
  const double value = next_number(in, source, what);
  if (value != std::floor(value) || value < 0.0 || value > 1e8) {
    throw core::InputError(fmt::format("{}: {} must be a whole number, not {}", source, what, value));
  }
  return static_cast<int>(value);
}

/// Union-find over the grid points, for the merged cut points.
Index find(std::vector<Index>& parent, Index a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    a = parent[static_cast<std::size_t>(a)];
  }
  return a;
}

}  // namespace

bool is_plot3d_file(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  return ext == ".p2dfmt" || ext == ".x" || ext == ".xyz" || ext == ".p3d";
}

MeshData read_plot3d_2d(std::istream& in, const std::string& source) {
  const int blocks = next_count(in, source, "the block count");
  if (blocks != 1) {
    throw core::InputError(fmt::format("{}: {} blocks; only single-block 2D grids are read", source, blocks));
  }
  const int ni = next_count(in, source, "imax"), nj = next_count(in, source, "jmax");
  if (ni < 2 || nj < 2) {
    throw core::InputError(
        fmt::format("{}: a {} x {} grid has no cells (2D formatted Plot3D: imax jmax)", source, ni, nj));
  }
  const auto n = static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj);
  auto id = [ni](int i, int j) { return static_cast<Index>(j * ni + i); };
  std::vector<Vector3> points(n, Vector3::Zero());
  for (std::size_t p = 0; p < n; ++p) points[p].x() = next_number(in, source, "the x coordinates");
  for (std::size_t p = 0; p < n; ++p) points[p].y() = next_number(in, source, "the y coordinates");
  std::string extra;
  if (in >> extra) {
    throw core::InputError(
        fmt::format("{}: more numbers than a {} x {} 2D grid holds ('{}' after the y coordinates; a 3D grid?)", source,
                    ni, nj, extra));
  }

  // Merge coincident boundary points: sort them by x, compare neighbours within a tolerance.
  double scale = 1.0;
  for (const Vector3& p : points) scale = std::max({scale, std::abs(p.x()), std::abs(p.y())});
  const double tolerance = 1e-12 * scale;
  std::vector<Index> boundary;
  for (int j = 0; j < nj; ++j) {
    for (int i = 0; i < ni; ++i) {
      if (i == 0 || j == 0 || i == ni - 1 || j == nj - 1) boundary.push_back(id(i, j));
    }
  }
  std::sort(boundary.begin(), boundary.end(), [&](Index a, Index b) {
    return points[static_cast<std::size_t>(a)].x() < points[static_cast<std::size_t>(b)].x();
  });
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < boundary.size(); ++a) {
    const Vector3& pa = points[static_cast<std::size_t>(boundary[a])];
    for (std::size_t b = a + 1; b < boundary.size(); ++b) {
      const Vector3& pb = points[static_cast<std::size_t>(boundary[b])];
      if (pb.x() - pa.x() > tolerance) break;
      if (std::abs(pb.y() - pa.y()) <= tolerance) {
        const Index ra = find(parent, boundary[a]), rb = find(parent, boundary[b]);
        parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
      }
    }
  }
  MeshData data;
  data.dim = 2;
  data.source = source;
  std::vector<Index> node(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    const auto root = static_cast<std::size_t>(find(parent, static_cast<Index>(p)));
    if (node[root] < 0) {
      node[root] = static_cast<Index>(data.nodes.size());
      data.nodes.push_back(points[root]);
    }
    node[p] = node[root];
  }

  // Cells, counter-clockwise: the orientation of the first cell turns them all; a cell of the other sign
  // is folded.
  auto signed_area = [&](int i, int j) {
    const Vector3 &a = points[static_cast<std::size_t>(id(i, j))], &b = points[static_cast<std::size_t>(id(i + 1, j))];
    const Vector3 &c = points[static_cast<std::size_t>(id(i + 1, j + 1))],
                  &d = points[static_cast<std::size_t>(id(i, j + 1))];
    return 0.5 * ((c - a).x() * (d - b).y() - (c - a).y() * (d - b).x());
  };
  const bool reverse = signed_area(0, 0) < 0.0;
  for (int j = 0; j + 1 < nj; ++j) {
    for (int i = 0; i + 1 < ni; ++i) {
      const double area = signed_area(i, j);
      if (area == 0.0 || (area < 0.0) != reverse) {
        throw core::InputError(fmt::format("{}: the cell (i, j) = ({}, {}) (1-based) is {} (at x = {:.6g}, y = {:.6g})",
                                           source, i + 1, j + 1, area == 0.0 ? "degenerate" : "folded",
                                           points[static_cast<std::size_t>(id(i, j))].x(),
                                           points[static_cast<std::size_t>(id(i, j))].y()));
      }
      std::array<Index, 4> q = {node[static_cast<std::size_t>(id(i, j))], node[static_cast<std::size_t>(id(i + 1, j))],
                                node[static_cast<std::size_t>(id(i + 1, j + 1))],
                                node[static_cast<std::size_t>(id(i, j + 1))]};
      if (reverse) std::reverse(q.begin(), q.end());
      data.add_cell(CellType::quadrilateral, q);
    }
  }

  // Boundary edges by side; an edge found twice lies on a cut and is interior.
  struct Edge {
    Index a, b;
    int side;
  };
  std::vector<Edge> edges;
  for (int i = 0; i + 1 < ni; ++i) {
    edges.push_back({node[static_cast<std::size_t>(id(i, 0))], node[static_cast<std::size_t>(id(i + 1, 0))], 2});
    edges.push_back(
        {node[static_cast<std::size_t>(id(i, nj - 1))], node[static_cast<std::size_t>(id(i + 1, nj - 1))], 3});
  }
  for (int j = 0; j + 1 < nj; ++j) {
    edges.push_back({node[static_cast<std::size_t>(id(0, j))], node[static_cast<std::size_t>(id(0, j + 1))], 0});
    edges.push_back(
        {node[static_cast<std::size_t>(id(ni - 1, j))], node[static_cast<std::size_t>(id(ni - 1, j + 1))], 1});
  }
  std::map<std::pair<Index, Index>, int> count;
  for (const Edge& e : edges) ++count[{std::min(e.a, e.b), std::max(e.a, e.b)}];
  const char* side_names[4] = {"imin", "imax", "jmin", "jmax"};
  Index patch[4] = {-1, -1, -1, -1};
  for (int side = 0; side < 4; ++side) {
    for (const Edge& e : edges) {
      if (e.side != side || count[{std::min(e.a, e.b), std::max(e.a, e.b)}] > 1) continue;
      if (patch[side] < 0) patch[side] = data.patch_id(side_names[side]);
      const std::array<Index, 2> face = {e.a, e.b};
      data.add_boundary_face(patch[side], face);
    }
  }
  return data;
}

MeshData read_plot3d_2d(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(fmt::format("{}: cannot open the grid file", file.string()));
  return read_plot3d_2d(in, file.string());
}

}  // namespace bfsi::mesh
