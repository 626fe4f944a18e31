// The plate-beam interface: material coordinates of the plate's surface nodes, the consistent
// displacement mapping across the thickness, and the conservative mapping of the tractions.
#include "fluid/fv/plate_interface.hpp"

#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <boost/math/interpolators/makima.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "mesh/rbf_deformation.hpp"

namespace bfsi::fluid::fv {
namespace {

Vector2 perp(const Vector2& v) {
  return {-v.y(), v.x()};
}

/// The interval j of `stations` with stations[j] <= s <= stations[j + 1] (s clamped to the ends) and
/// the weight of stations[j + 1] there.
std::pair<std::size_t, double> locate(std::span<const double> stations, double s) {
  const std::size_t n = stations.size();
  s = std::clamp(s, stations.front(), stations.back());
  const auto upper = std::upper_bound(stations.begin(), stations.end(), s);
  std::size_t j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - stations.begin() - 1, 0));
  j = std::min(j, n - 2);
  const double h = stations[j + 1] - stations[j];
  return {j, std::clamp((s - stations[j]) / h, 0.0, 1.0)};
}

void check_stations(std::span<const double> stations, std::size_t n_values) {
  BFSI_REQUIRE(stations.size() >= 4,
               core::InputError(fmt::format("a strip coupled to the finite-volume fluid needs at least 4 stations "
                                            "(it has {}); raise strip.segments",
                                            stations.size())));
  BFSI_REQUIRE(n_values == stations.size(),
               core::LogicError(fmt::format("PlateInterface: {} values for {} stations", n_values, stations.size())));
  for (std::size_t i = 1; i < stations.size(); ++i) {
    BFSI_REQUIRE(stations[i] > stations[i - 1], core::LogicError("PlateInterface: stations must increase"));
  }
}

}  // namespace

PlateInterface::PlateInterface(const mesh::Mesh& reference, PlateGeometry geometry) : geometry_(std::move(geometry)) {
  BFSI_REQUIRE(reference.dim() == 2,
               core::InputError("a strip can be coupled to a 2D finite-volume mesh only (the mesh is 3D)"));
  BFSI_REQUIRE(geometry_.length > 0.0, core::LogicError("PlateInterface: the length must be positive"));
  const mesh::Patch& patch = reference.patch(geometry_.patch);  // throws with the list of patches
  tangent_ = Vector2(std::cos(geometry_.direction), std::sin(geometry_.direction));
  normal_ = perp(tangent_);
  const Vector2 root = geometry_.root.head<2>();
  const double length = geometry_.length;

  nodes_ = mesh::patch_nodes(reference, {geometry_.patch});
  double s_min = length, s_max = 0.0;
  for (const mesh::Index v : nodes_) {
    const Vector2 d = reference.nodes()[static_cast<std::size_t>(v)].head<2>() - root;
    const double s = d.dot(tangent_), n = d.dot(normal_);
    node_s_.push_back(s);
    node_n_.push_back(n);
    s_min = std::min(s_min, s);
    s_max = std::max(s_max, s);
    half_thickness_ = std::max(half_thickness_, std::abs(n));
  }
  // The patch must be the plate the beam describes: thin, from about the root to the tip.
  const double slack = std::max(2.0 * half_thickness_, 1e-3 * length);
  if (half_thickness_ > 0.25 * length || s_min < -slack - 0.05 * length || std::abs(s_max - length) > slack) {
    throw core::InputError(fmt::format(
        "fluid.fv.coupling: the wall patch '{}' does not lie along the strip: seen from the root ({}, {}) in the "
        "direction {} rad it spans s = {} to {} m with offsets up to {} m, but the strip is {} m long and thin; "
        "check strip_roots, strip_directions and the strip's length against the mesh",
        patch.name, core::format_number(root.x()), core::format_number(root.y()),
        core::format_number(geometry_.direction), core::format_number(s_min), core::format_number(s_max),
        core::format_number(half_thickness_), core::format_number(length)));
  }
  for (mesh::Index k = 0; k < patch.n_faces; ++k) {
    const Vector2 d = reference.face_centre(patch.first_face + k).head<2>() - root;
    face_s_.push_back(std::clamp(d.dot(tangent_), 0.0, length));
    face_n_.push_back(d.dot(normal_));
  }
}

PlateInterface PlateInterface::rebased(const mesh::Mesh& mesh, std::span<const mesh::Index> new_of_old) const {
  PlateInterface out = *this;
  std::vector<std::pair<mesh::Index, std::size_t>> order;  // new node, its place in the old lists
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto old = static_cast<std::size_t>(nodes_[i]);
    BFSI_REQUIRE(old < new_of_old.size() && new_of_old[old] >= 0,
                 core::LogicError(fmt::format("PlateInterface: node {} of patch '{}' is not in the new mesh", nodes_[i],
                                              geometry_.patch)));
    order.emplace_back(new_of_old[old], i);
  }
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) {
    out.nodes_[i] = order[i].first;
    out.node_s_[i] = node_s_[order[i].second];
    out.node_n_[i] = node_n_[order[i].second];
  }
  BFSI_REQUIRE(
      mesh::patch_nodes(mesh, {geometry_.patch}) == out.nodes_,
      core::LogicError(fmt::format("PlateInterface: patch '{}' has other nodes in the new mesh", geometry_.patch)));
  const mesh::Patch& patch = mesh.patch(geometry_.patch);
  out.face_s_.clear();
  out.face_n_.clear();
  for (mesh::Index k = 0; k < patch.n_faces; ++k) {
    double s = 0.0, n = 0.0;
    const auto nodes = mesh.face_nodes(patch.first_face + k);
    for (const mesh::Index v : nodes) {
      const auto i =
          static_cast<std::size_t>(std::lower_bound(out.nodes_.begin(), out.nodes_.end(), v) - out.nodes_.begin());
      s += out.node_s_[i];
      n += out.node_n_[i];
    }
    out.face_s_.push_back(std::clamp(s / double(nodes.size()), 0.0, geometry_.length));
    out.face_n_.push_back(n / double(nodes.size()));
  }
  return out;
}

void PlateInterface::save(io::CheckpointWriter& out) const {
  out.tag("plate interface");
  out.text(geometry_.patch);
  out.vector3(geometry_.root);
  out.real(geometry_.direction);
  out.real(geometry_.length);
  out.vector2(tangent_);
  out.vector2(normal_);
  out.integer(static_cast<std::int64_t>(nodes_.size()));
  for (const mesh::Index v : nodes_) out.integer(v);
  out.reals(node_s_);
  out.reals(node_n_);
  out.reals(face_s_);
  out.reals(face_n_);
  out.real(half_thickness_);
}

PlateInterface PlateInterface::load(io::CheckpointReader& in, const mesh::Mesh& mesh) {
  in.read_tag("plate interface");
  PlateInterface p;
  p.geometry_.patch = in.text();
  p.geometry_.root = in.vector3();
  p.geometry_.direction = in.real();
  p.geometry_.length = in.real();
  p.tangent_ = in.vector2();
  p.normal_ = in.vector2();
  const std::int64_t n = in.integer();
  if (n < 0 || n > mesh.n_nodes()) in.fail("the checkpoint's plate interface is corrupt (its nodes)");
  p.nodes_.resize(static_cast<std::size_t>(n));
  for (mesh::Index& v : p.nodes_) v = static_cast<mesh::Index>(in.integer());
  if (!mesh.has_patch(p.geometry_.patch) || mesh::patch_nodes(mesh, {p.geometry_.patch}) != p.nodes_) {
    in.fail(fmt::format("the checkpoint's plate interface of patch '{}' does not match the checkpoint's mesh",
                        p.geometry_.patch));
  }
  const auto n_faces = static_cast<std::size_t>(mesh.patch(p.geometry_.patch).n_faces);
  p.node_s_ = in.reals(p.nodes_.size(), "the plate's node stations");
  p.node_n_ = in.reals(p.nodes_.size(), "the plate's node offsets");
  p.face_s_ = in.reals(n_faces, "the plate's face stations");
  p.face_n_ = in.reals(n_faces, "the plate's face offsets");
  p.half_thickness_ = in.real();
  return p;
}

std::vector<Vector3> PlateInterface::positions(std::span<const double> stations,
                                               std::span<const Vector2> points) const {
  check_stations(stations, points.size());
  using boost::math::interpolators::makima;
  std::vector<double> xs(stations.begin(), stations.end()), ys(stations.begin(), stations.end());
  std::vector<double> px(points.size()), py(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    px[i] = points[i].x();
    py[i] = points[i].y();
  }
  // The clamp fixes the tangent at the root; the free end's comes from the points.
  const makima<std::vector<double>> cx(std::move(xs), std::move(px), tangent_.x());
  const makima<std::vector<double>> cy(std::move(ys), std::move(py), tangent_.y());
  const double s0 = stations.front(), s1 = stations.back();
  const auto centre = [&](double s) { return Vector2(cx(s), cy(s)); };
  const auto unit_tangent = [&](double s) { return Vector2(cx.prime(s), cy.prime(s)).normalized(); };

  std::vector<Vector3> out(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double s = node_s_[i];
    const double clamped = std::clamp(s, s0, s1);
    const Vector2 t = clamped <= s0 ? tangent_ : unit_tangent(clamped);
    const Vector2 c = centre(clamped) + (s - clamped) * t;  // beyond an end along its tangent
    const Vector2 x = c + node_n_[i] * perp(t);
    out[i] = Vector3(x.x(), x.y(), 0.0);
  }
  return out;
}

std::vector<Vector2> PlateInterface::station_loads(std::span<const double> stations,
                                                   std::span<const Vector3> face_forces,
                                                   std::span<const Vector2> points) const {
  check_stations(stations, points.empty() ? stations.size() : points.size());
  BFSI_REQUIRE(face_forces.size() == face_s_.size(),
               core::LogicError(fmt::format("PlateInterface: {} face forces for the {} faces of patch '{}'",
                                            face_forces.size(), face_s_.size(), geometry_.patch)));
  const std::size_t n = stations.size();
  Eigen::MatrixX2d nodal = Eigen::MatrixX2d::Zero(static_cast<Eigen::Index>(n), 2);
  for (std::size_t f = 0; f < face_s_.size(); ++f) {
    const auto [j, w] = locate(stations, face_s_[f]);
    const Eigen::RowVector2d force(face_forces[f].x(), face_forces[f].y());
    nodal.row(static_cast<Eigen::Index>(j)) += (1.0 - w) * force;
    nodal.row(static_cast<Eigen::Index>(j + 1)) += w * force;
    if (!points.empty()) {
      const Vector2 chord = points[j + 1] - points[j];
      const double l = chord.norm();
      const Vector2 t = chord / l;
      const double couple = -face_n_[f] * t.dot(force.transpose());
      const Eigen::RowVector2d pair = (couple / l) * perp(t).transpose();
      nodal.row(static_cast<Eigen::Index>(j)) -= pair;
      nodal.row(static_cast<Eigen::Index>(j + 1)) += pair;
    }
  }
  // The consistent mass matrix of the piecewise-linear hats: h/3 on the diagonal, h/6 beside.
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const auto a = static_cast<Eigen::Index>(j), b = a + 1;
    const double h = stations[j + 1] - stations[j];
    entries.emplace_back(a, a, h / 3.0);
    entries.emplace_back(b, b, h / 3.0);
    entries.emplace_back(a, b, h / 6.0);
    entries.emplace_back(b, a, h / 6.0);
  }
  Eigen::SparseMatrix<double> mass(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  mass.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(mass);
  BFSI_REQUIRE(solver.info() == Eigen::Success, core::LogicError("PlateInterface: the station mass matrix"));
  const Eigen::MatrixX2d q = solver.solve(nodal);
  std::vector<Vector2> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = q.row(static_cast<Eigen::Index>(i)).transpose();
  return out;
}

}  // namespace bfsi::fluid::fv
