// Conservative remap between two 2D meshes by polygon intersection.
#include "mesh/remap.hpp"

#include <fmt/format.h>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::mesh {

namespace {

using Point = Vector2;
using Triangle = std::array<Point, 3>;

double cross(const Point& a, const Point& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The cell's triangles as counter-clockwise node triples: itself, or a quadrilateral cut along the
/// diagonal through a reflex corner if it has one (both halves then have positive area).
void triangle_nodes_of(const Mesh& m, Index c, std::vector<std::array<Index, 3>>& out) {
  out.clear();
  const auto cn = m.cell_nodes(c);
  std::vector<Index> v(cn.begin(), cn.end());
  const auto at = [&m](Index n) { return Point(m.nodes()[std::size_t(n)].x(), m.nodes()[std::size_t(n)].y()); };
  double twice = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) twice += cross(at(v[k]), at(v[(k + 1) % v.size()]));
  if (twice < 0.0) std::reverse(v.begin(), v.end());
  if (v.size() == 3) {
    out.push_back({v[0], v[1], v[2]});
    return;
  }
  BFSI_REQUIRE(v.size() == 4, core::InputError(fmt::format("remap: cell {} is not a triangle or quadrilateral", c)));
  std::size_t start = 0;  // the diagonal runs from corner `start` to `start + 2`
  for (std::size_t k = 0; k < 4; ++k) {
    if (cross(at(v[(k + 1) % 4]) - at(v[k]), at(v[(k + 3) % 4]) - at(v[k])) < 0.0) start = k;  // reflex corner
  }
  out.push_back({v[start], v[(start + 1) % 4], v[(start + 2) % 4]});
  out.push_back({v[start], v[(start + 2) % 4], v[(start + 3) % 4]});
}

/// The cell as counter-clockwise triangles (triangle_nodes_of's, as points).
void triangles_of(const Mesh& m, Index c, std::vector<Triangle>& out) {
  static thread_local std::vector<std::array<Index, 3>> nodes;
  triangle_nodes_of(m, c, nodes);
  out.clear();
  for (const auto& t : nodes) {
    Triangle tri;
    for (std::size_t k = 0; k < 3; ++k)
      tri[k] = Point(m.nodes()[std::size_t(t[k])].x(), m.nodes()[std::size_t(t[k])].y());
    out.push_back(tri);
  }
}

/// A uniform bin grid over the bounding boxes of a set of triangles: the candidates that may meet a box.
class TriangleBins {
 public:
  TriangleBins(const std::vector<Triangle>& tris, double spacing) : tris_(tris) {
    for (const Triangle& t : tris) {
      for (const Point& p : t) {
        lo_ = lo_.cwiseMin(p);
        hi_ = hi_.cwiseMax(p);
      }
    }
    nx_ = std::clamp(int((hi_.x() - lo_.x()) / spacing) + 1, 1, 4096);
    ny_ = std::clamp(int((hi_.y() - lo_.y()) / spacing) + 1, 1, 4096);
    bx_ = (hi_.x() - lo_.x()) / nx_ + 1e-300;
    by_ = (hi_.y() - lo_.y()) / ny_ + 1e-300;
    offsets_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
    std::array<int, 4> r{};
    for (const Triangle& t : tris) {
      range(box(t), r);
      for (int j = r[2]; j <= r[3]; ++j)
        for (int i = r[0]; i <= r[1]; ++i) ++offsets_[bin(i, j) + 1];
    }
    for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
    members_.resize(std::size_t(offsets_.back()));
    std::vector<Index> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t k = 0; k < tris.size(); ++k) {
      range(box(tris[k]), r);
      for (int j = r[2]; j <= r[3]; ++j)
        for (int i = r[0]; i <= r[1]; ++i) members_[std::size_t(fill[bin(i, j)]++)] = Index(k);
    }
  }

  static std::pair<Point, Point> box(const Triangle& t) {
    Point a = t[0], b = t[0];
    for (const Point& p : t) {
      a = a.cwiseMin(p);
      b = b.cwiseMax(p);
    }
    return {a, b};
  }

  /// The triangles whose bins the box [a, b] touches, sorted and unique.
  void candidates(const std::pair<Point, Point>& ab, std::vector<Index>& out) const {
    out.clear();
    std::array<int, 4> r{};
    if (!range(ab, r)) return;
    for (int j = r[2]; j <= r[3]; ++j) {
      for (int i = r[0]; i <= r[1]; ++i) {
        const std::size_t b = bin(i, j);
        out.insert(out.end(), members_.begin() + offsets_[b], members_.begin() + offsets_[b + 1]);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  std::size_t bin(int i, int j) const { return std::size_t(j) * std::size_t(nx_) + std::size_t(i); }
  bool range(const std::pair<Point, Point>& ab, std::array<int, 4>& r) const {
    const auto& [a, b] = ab;
    r = {std::clamp(int((a.x() - lo_.x()) / bx_), 0, nx_ - 1), std::clamp(int((b.x() - lo_.x()) / bx_), 0, nx_ - 1),
         std::clamp(int((a.y() - lo_.y()) / by_), 0, ny_ - 1), std::clamp(int((b.y() - lo_.y()) / by_), 0, ny_ - 1)};
    return a.x() <= hi_.x() && b.x() >= lo_.x() && a.y() <= hi_.y() && b.y() >= lo_.y();
  }

  const std::vector<Triangle>& tris_;
  Point lo_{1e300, 1e300}, hi_{-1e300, -1e300};
  int nx_ = 1, ny_ = 1;
  double bx_ = 1.0, by_ = 1.0;
  std::vector<Index> offsets_, members_;
};

/// A bin spacing of about two mean cell sizes.
double bin_spacing(const Mesh& m) {
  return 2.0 * std::sqrt(m.total_volume() / double(std::max<Index>(1, m.n_cells())));
}

/// Sutherland-Hodgman: the part of the convex polygon `subject` inside the counter-clockwise triangle.
void clip(const Triangle& clipper, std::vector<Point>& subject, std::vector<Point>& scratch) {
  for (int e = 0; e < 3 && !subject.empty(); ++e) {
    const Point& a = clipper[std::size_t(e)];
    const Point edge = clipper[std::size_t((e + 1) % 3)] - a;
    scratch.clear();
    for (std::size_t k = 0; k < subject.size(); ++k) {
      const Point& p = subject[k];
      const Point& q = subject[(k + 1) % subject.size()];
      const double sp = cross(edge, p - a), sq = cross(edge, q - a);  // >= 0: inside (left of the edge)
      if (sp >= 0.0) scratch.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) scratch.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    subject.swap(scratch);
  }
}

}  // namespace

double CellOverlap::covered_area(Index t) const {
  double sum = 0.0;
  for (Index k = offsets[std::size_t(t)]; k < offsets[std::size_t(t) + 1]; ++k) sum += area[std::size_t(k)];
  return sum;
}

CellOverlap intersect_meshes(const Mesh& source, const Mesh& target) {
  BFSI_REQUIRE(source.dim() == 2 && target.dim() == 2, core::InputError("remap: only 2D meshes are supported"));
  // Source triangles with their cells, and a bin grid over their bounding boxes.
  std::vector<Triangle> tris, local;
  std::vector<Index> tri_cell;
  for (Index c = 0; c < source.n_cells(); ++c) {
    triangles_of(source, c, local);
    for (const Triangle& t : local) {
      tris.push_back(t);
      tri_cell.push_back(c);
    }
  }
  const TriangleBins bins(tris, bin_spacing(source));

  CellOverlap overlap;
  std::vector<Index> candidates;
  std::vector<Point> polygon, scratch;
  std::vector<std::pair<Index, std::array<double, 3>>> pieces;  // source cell, (area, first moments)
  for (Index c = 0; c < target.n_cells(); ++c) {
    triangles_of(target, c, local);
    pieces.clear();
    for (const Triangle& t : local) {
      bins.candidates(TriangleBins::box(t), candidates);
      for (Index k : candidates) {
        polygon.assign(t.begin(), t.end());
        clip(tris[std::size_t(k)], polygon, scratch);
        if (polygon.size() < 3) continue;
        // Shoelace area and first moments about the first vertex (less cancellation).
        const Point o = polygon[0];
        double a2 = 0.0, mx = 0.0, my = 0.0;
        for (std::size_t q = 1; q + 1 < polygon.size(); ++q) {
          const Point u = polygon[q] - o, w = polygon[q + 1] - o;
          const double twice = cross(u, w);
          a2 += twice;
          mx += twice * (u.x() + w.x()) / 3.0;
          my += twice * (u.y() + w.y()) / 3.0;
        }
        if (!(a2 > 0.0)) continue;
        const double area = 0.5 * a2;
        pieces.push_back({tri_cell[std::size_t(k)], {area, area * o.x() + 0.5 * mx, area * o.y() + 0.5 * my}});
      }
    }
    std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < pieces.size();) {
      std::array<double, 3> sum{0, 0, 0};
      const Index s = pieces[k].first;
      for (; k < pieces.size() && pieces[k].first == s; ++k)
        for (int i = 0; i < 3; ++i) sum[std::size_t(i)] += pieces[k].second[std::size_t(i)];
      overlap.source.push_back(s);
      overlap.area.push_back(sum[0]);
      overlap.centroid.emplace_back(sum[1] / sum[0], sum[2] / sum[0], 0.0);
    }
    overlap.offsets.push_back(Index(overlap.source.size()));
  }
  return overlap;
}

std::vector<double> remap_conservative(const Mesh& source, const Mesh& target, const CellOverlap& overlap,
                                       std::span<const double> values, int n_vars, std::span<const Vector3> gradients) {
  const auto ns = std::size_t(source.n_cells()), nt = std::size_t(target.n_cells());
  BFSI_REQUIRE(
      n_vars >= 1 && values.size() == std::size_t(n_vars) * ns,
      core::LogicError(fmt::format("remap: {} values for {} variables of {} cells", values.size(), n_vars, ns)));
  BFSI_REQUIRE(gradients.empty() || gradients.size() == values.size(),
               core::LogicError(fmt::format("remap: {} gradients for {} values", gradients.size(), values.size())));
  BFSI_REQUIRE(overlap.offsets.size() == nt + 1, core::LogicError("remap: the overlap belongs to another target mesh"));
  std::vector<double> out(std::size_t(n_vars) * nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const double volume = target.cell_volume(Index(t));
    for (Index k = overlap.offsets[t]; k < overlap.offsets[t + 1]; ++k) {
      const auto s = std::size_t(overlap.source[std::size_t(k)]);
      const double a = overlap.area[std::size_t(k)];
      const Vector3 offset = overlap.centroid[std::size_t(k)] - source.cell_centre(Index(s));
      for (std::size_t v = 0; v < std::size_t(n_vars); ++v) {
        double u = values[v * ns + s];
        if (!gradients.empty()) u += gradients[v * ns + s].dot(offset);
        out[v * nt + t] += a * u;
      }
    }
    for (std::size_t v = 0; v < std::size_t(n_vars); ++v) out[v * nt + t] /= volume;
  }
  return out;
}

std::vector<Vector3> limited_gradients(const Mesh& m, std::span<const double> values, int n_vars) {
  const auto n = std::size_t(m.n_cells());
  BFSI_REQUIRE(m.dim() == 2, core::InputError("remap: only 2D meshes are supported"));
  BFSI_REQUIRE(
      n_vars >= 1 && values.size() == std::size_t(n_vars) * n,
      core::LogicError(fmt::format("remap: {} values for {} variables of {} cells", values.size(), n_vars, n)));
  std::vector<Vector3> grad(values.size(), Vector3::Zero());
  std::vector<double> lo(values.begin(), values.end()), hi(values.begin(), values.end());
  std::vector<Eigen::Matrix2d> normal(n, Eigen::Matrix2d::Zero());
  std::vector<Eigen::Vector2d> rhs(values.size(), Eigen::Vector2d::Zero());
  for (Index f = 0; f < m.n_interior_faces(); ++f) {
    const auto a = std::size_t(m.owner(f)), b = std::size_t(m.neighbour(f));
    const Eigen::Vector2d d = (m.cell_centre(Index(b)) - m.cell_centre(Index(a))).head<2>();
    const double w = 1.0 / d.squaredNorm();
    normal[a] += w * d * d.transpose();
    normal[b] += w * d * d.transpose();
    for (std::size_t v = 0; v < std::size_t(n_vars); ++v) {
      const double du = values[v * n + b] - values[v * n + a];
      rhs[v * n + a] += w * du * d;
      rhs[v * n + b] += w * du * d;
      lo[v * n + a] = std::min(lo[v * n + a], values[v * n + b]);
      hi[v * n + a] = std::max(hi[v * n + a], values[v * n + b]);
      lo[v * n + b] = std::min(lo[v * n + b], values[v * n + a]);
      hi[v * n + b] = std::max(hi[v * n + b], values[v * n + a]);
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(normal[c]);
    if (lu.rank() < 2) continue;  // too few neighbours for a gradient: first order there
    const Vector3& xc = m.cell_centre(Index(c));
    for (std::size_t v = 0; v < std::size_t(n_vars); ++v) {
      const Eigen::Vector2d g = lu.solve(rhs[v * n + c]);
      // Barth-Jespersen at the corners: the linear function stays within the neighbours' range.
      const double u = values[v * n + c];
      double phi = 1.0;
      for (const Index node : m.cell_nodes(Index(c))) {
        const double du = g.dot((m.nodes()[std::size_t(node)] - xc).head<2>());
        if (du > 0.0) phi = std::min(phi, (hi[v * n + c] - u) / du);
        if (du < 0.0) phi = std::min(phi, (lo[v * n + c] - u) / du);
      }
      grad[v * n + c] = Vector3(phi * g.x(), phi * g.y(), 0.0);
    }
  }
  return grad;
}

std::vector<Vector3> map_points(const Mesh& m, std::span<const Vector3> image, std::span<const Vector3> points) {
  BFSI_REQUIRE(m.dim() == 2, core::InputError("remap: only 2D meshes are supported"));
  BFSI_REQUIRE(image.size() == std::size_t(m.n_nodes()),
               core::LogicError(fmt::format("remap: {} image nodes for a mesh of {}", image.size(), m.n_nodes())));
  std::vector<std::array<Index, 3>> corners, local;
  std::vector<Triangle> tris;
  for (Index c = 0; c < m.n_cells(); ++c) {
    triangle_nodes_of(m, c, local);
    for (const auto& t : local) {
      corners.push_back(t);
      Triangle tri;
      for (std::size_t k = 0; k < 3; ++k) tri[k] = m.nodes()[std::size_t(t[k])].head<2>();
      tris.push_back(tri);
    }
  }
  const TriangleBins bins(tris, bin_spacing(m));
  std::vector<Vector3> out(points.size());
  std::vector<Index> candidates;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point p = points[i].head<2>();
    bins.candidates({p, p}, candidates);
    // The triangle the point is most inside of (largest smallest barycentric coordinate).
    double best = -1e300;
    std::array<double, 3> weights{};
    Index at = -1;
    for (const Index k : candidates) {
      const Triangle& t = tris[std::size_t(k)];
      const double twice = cross(t[1] - t[0], t[2] - t[0]);
      const std::array<double, 3> l{cross(t[1] - p, t[2] - p) / twice, cross(t[2] - p, t[0] - p) / twice,
                                    cross(t[0] - p, t[1] - p) / twice};
      const double inside = std::min({l[0], l[1], l[2]});
      if (inside > best) {
        best = inside;
        weights = l;
        at = k;
      }
    }
    BFSI_REQUIRE(at >= 0 && best > -1e-9,
                 core::RuntimeError(fmt::format("remap: point ({:.6g}, {:.6g}) lies outside the mesh", p.x(), p.y())));
    Vector3 x = Vector3::Zero();
    for (std::size_t k = 0; k < 3; ++k) x += weights[k] * image[std::size_t(corners[std::size_t(at)][k])];
    out[i] = x;
  }
  return out;
}

}  // namespace bfsi::mesh
