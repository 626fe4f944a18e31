// The finite-volume fluid with a strip (the flap behind a square, coarse): the strip's loads carry the
// plate's whole traction force, the mesh follows the strip's shape (the plate's nodes on the mapped
// surface, every cell valid), and a repeated coupling iteration reproduces the first bitwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "fluid/fv/fv_fluid_model.hpp"
#include "mesh/rbf_deformation.hpp"
#include "sim/case_schema.hpp"

namespace bfsi::fluid::fv {
namespace {

const std::vector<std::string> kCoarse = {"fluid.fv.threads=1",
                                          "mesh.square_flap.size=0.016",
                                          "mesh.square_flap.plate_size=0.0012",
                                          "mesh.square_flap.body_size=0.002",
                                          "fluid.fv.time.max_iterations=40",
                                          "fluid.fv.time.first_order_iterations=40",
                                          "fluid.fv.time.inner_iterations=6"};

std::unique_ptr<FvFluidModel> flap_model(const std::vector<std::string>& more = {}) {
  const io::Schema schema = sim::case_schema();
  std::vector<std::string> o = kCoarse;
  o.push_back("fluid.fv.coupling.warm_start=false");  // repetitions bitwise equal
  o.insert(o.end(), more.begin(), more.end());
  const io::Case config = schema.load_file(std::string(BFSI_SOURCE_DIR) + "/cases/fsi/flap_square.toml", o);
  return fv_fluid_model_from_case(config, 1);
}

/// The flap's strip in the coupling's frame (stream along -x: the mesh's x mirrored): root at the
/// square's rear face, 21 stations, its tip lifted by `tip` along a parabola (w = tip (s/L)^2).
StripState flap_strip(double tip) {
  const double L = 0.04;
  const Vector2 root(-(0.055 - 0.05), 0.0);  // mesh root (0.055, 0.06) about the CG (0.05, 0.06), mirrored
  StripState s;
  s.width = 1.0;
  for (int i = 0; i <= 20; ++i) {
    const double x = L * i / 20.0;
    s.stations.push_back(x);
    s.positions.push_back(root + Vector2(-x, tip * (x / L) * (x / L)));
    s.velocities.push_back(Vector2::Zero());
  }
  return s;
}

/// The plate's traction force per unit depth in the coupling's frame: the strip loads integrated.
Vector2 integrated(const StripState& strip, const std::vector<Vector2>& q) {
  Vector2 f = Vector2::Zero();
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    f += 0.5 * (strip.stations[i + 1] - strip.stations[i]) * (q[i] + q[i + 1]);
  }
  return f / strip.width;
}

Vector2 face_total(const FvFluidModel& model) {
  Vector3 f = Vector3::Zero();
  for (const Vector3& fk : model.solver().face_forces("flap")) f += fk;
  return {-f.x(), f.y()};  // mirrored into the coupling's frame
}

TEST(FvStripCoupling, StripLoadsCarryThePlatesForceAndTheMeshFollowsTheStrip) {
  auto model = flap_model();
  const BodyState body;  // held at rest
  const std::vector<StripState> straight = {flap_strip(0.0)};
  const FluidLoads l0 = model->solve(0.0, 0.0, body, straight);
  ASSERT_EQ(l0.strips.size(), 1u);
  ASSERT_EQ(l0.strips[0].size(), straight[0].stations.size());
  const Vector2 total0 = face_total(*model);
  EXPECT_LT((integrated(straight[0], l0.strips[0]) - total0).norm(), 1e-12 * total0.norm());
  EXPECT_GT(total0.norm(), 0.0);
  model->accept();

  // A bent strip: the plate's nodes sit on the mapped surface, the cells stay valid, the loads still
  // carry the whole force; the same trial repeated gives the same loads bitwise.
  const std::vector<StripState> bent = {flap_strip(0.004)};
  const FluidLoads l1 = model->solve(1e-3, 1e-3, body, bent);
  EXPECT_TRUE(model->motion_quality().valid());
  const Vector2 total1 = face_total(*model);
  EXPECT_LT((integrated(bent[0], l1.strips[0]) - total1).norm(), 1e-12 * total1.norm());
  const PlateInterface& plate = model->plates().at(0);
  const auto& nodes = model->solver().mesh().nodes();
  double highest = 0.0;
  for (const mesh::Index v : plate.nodes()) highest = std::max(highest, nodes[static_cast<std::size_t>(v)].y() - 0.06);
  EXPECT_NEAR(highest, 0.004 + plate.half_thickness(), 2e-5);  // the tip's upper corner (its slope tilts it)
  const FluidLoads again = model->solve(1e-3, 1e-3, body, bent);
  for (std::size_t i = 0; i < l1.strips[0].size(); ++i) {
    EXPECT_EQ(again.strips[0][i].x(), l1.strips[0][i].x());
    EXPECT_EQ(again.strips[0][i].y(), l1.strips[0][i].y());
  }
  EXPECT_EQ(again.body_force.x(), l1.body_force.x());
}

TEST(FvStripCoupling, RemeshingBetweenStepsCarriesTheFlowAndTheStripOver) {
  // The flap bending up over three steps (its tip at 0.3 m/s), the mesh made again before each step
  // after the first: the
  // plate keeps its nodes, material coordinates and loads; the flow's totals are conserved; the loads
  // stay close to those of the same steps without re-meshing.
  auto kept = flap_model({"fluid.fv.remesh.min_volume_ratio=0", "fluid.fv.remesh.min_jacobian_ratio=0"});
  auto remeshed = flap_model({"fluid.fv.remesh.every=1"});
  const BodyState body;
  for (auto* model : {kept.get(), remeshed.get()}) {
    model->solve(0.0, 0.0, body, {flap_strip(0.0)});
    model->accept();
  }
  for (int k = 1; k <= 3; ++k) {
    const std::vector<StripState> bent = {flap_strip(0.0003 * k)};
    const FluidLoads a = kept->solve(1e-3 * (k - 1), 1e-3, body, bent);
    const FluidLoads b = remeshed->solve(1e-3 * (k - 1), 1e-3, body, bent);
    kept->accept();
    remeshed->accept();
    EXPECT_TRUE(remeshed->motion_quality().valid());
    const Vector2 fa = integrated(bent[0], a.strips[0]), fb = integrated(bent[0], b.strips[0]);
    EXPECT_LT((fb - face_total(*remeshed)).norm(), 1e-12 * fb.norm()) << "step " << k;
    EXPECT_LT((fb - fa).norm(), 0.05 * fa.norm())
        << "step " << k << ": plate force " << fa.transpose() << " vs " << fb.transpose();
    // The square's force is small here (the flow has hardly started): its change is measured against the
    // plate's, the bulk of the force (the remap moves the pressure level by a fraction of q).
    EXPECT_LT((b.body_force - a.body_force).norm(), 0.02 * fa.norm()) << "step " << k;
    // The plate's nodes still sit on the strip's surface: its tip corner at the tip's height.
    const auto& nodes = remeshed->solver().mesh().nodes();
    double highest = 0.0;
    for (const mesh::Index v : remeshed->plates().at(0).nodes())
      highest = std::max(highest, nodes[static_cast<std::size_t>(v)].y() - 0.06);
    EXPECT_NEAR(highest, 0.0003 * k + remeshed->plates().at(0).half_thickness(), 3e-5) << "step " << k;
  }
  EXPECT_TRUE(kept->remeshings().empty());
  ASSERT_EQ(remeshed->remeshings().size(), 2u);
  for (const RemeshRecord& r : remeshed->remeshings()) {
    EXPECT_EQ(r.reason, "every 1 steps");
    EXPECT_LT(r.transfer.mass_error, 1e-13);
    EXPECT_LT(r.transfer.momentum_error, 1e-13);
    EXPECT_LT(r.transfer.energy_error, 1e-13);
    EXPECT_TRUE(r.transfer.kept_history);
    EXPECT_GT(r.min_scaled_jacobian_after, 0.2);
  }
}

/// The capsule's straight strip at pitch `pitch` in the coupling's frame: root at the base, 0.4 m aft of
/// the CG, along the body's axis.
StripState capsule_strip(double pitch) {
  StripState s;
  s.width = 0.02;
  const Vector2 aft(-std::cos(pitch), -std::sin(pitch));
  for (int i = 0; i <= 10; ++i) {
    const double x = 0.045 * i;
    s.stations.push_back(x);
    s.positions.push_back((0.4 + x) * aft);
    s.velocities.push_back(Vector2::Zero());
  }
  return s;
}

/// The positions of a patch's nodes, sorted (meshes with other node numbers compare).
std::vector<std::array<double, 2>> patch_positions(const mesh::Mesh& m, const std::string& patch) {
  std::vector<std::array<double, 2>> out;
  for (const mesh::Index v : mesh::patch_nodes(m, {patch})) {
    out.push_back({m.nodes()[std::size_t(v)].x(), m.nodes()[std::size_t(v)].y()});
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FvStripCoupling, RemeshingAPitchingBodyKeepsItsWallsWhereTheBodyIs) {
  // The capsule pitching with its strip: re-meshed at the pose of the last step, the new reference mesh
  // must be the new mesh seen from the body at rest, so that the next pose puts the body's and the
  // strip's walls exactly where the model without re-meshing puts them.
  const io::Schema schema = sim::case_schema();
  const std::vector<std::string> coarse = {
      "fluid.fv.threads=1",          "mesh.capsule_strip.body_size=0.02", "mesh.capsule_strip.plate_size=0.008",
      "mesh.capsule_strip.size=1.0", "fluid.fv.time.max_iterations=30",   "fluid.fv.time.inner_iterations=3"};
  const std::string file = std::string(BFSI_SOURCE_DIR) + "/cases/capsule/with_strip_fv.toml";
  std::vector<std::string> a = coarse, b = coarse;
  a.push_back("fluid.fv.remesh.min_jacobian_ratio=0");
  b.push_back("fluid.fv.remesh.every=1");
  auto kept = fv_fluid_model_from_case(schema.load_file(file, a), 1);
  auto remeshed = fv_fluid_model_from_case(schema.load_file(file, b), 1);
  const double pitch[] = {0.10, 0.12, 0.15};
  for (int k = 0; k < 3; ++k) {
    BodyState body;
    body.pitch = pitch[k];
    body.cg_position = Vector2(1e-3 * k, -2e-3 * k);
    for (auto* model : {kept.get(), remeshed.get()}) {
      model->solve(1e-3 * std::max(0, k - 1), k == 0 ? 0.0 : 1e-3, body, {capsule_strip(pitch[k])});
      model->accept();
    }
  }
  ASSERT_EQ(remeshed->remeshings().size(), 1u);
  for (const char* patch : {"body", "strip"}) {
    const auto x = patch_positions(kept->solver().mesh(), patch);
    const auto y = patch_positions(remeshed->solver().mesh(), patch);
    ASSERT_EQ(x.size(), y.size()) << patch;
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      worst = std::max({worst, std::abs(x[i][0] - y[i][0]), std::abs(x[i][1] - y[i][1])});
    }
    EXPECT_LT(worst, 1e-12) << patch;
  }
}

TEST(FvStripCoupling, WrongNumberOfStripPatchesIsAnInputError) {
  const io::Schema schema = sim::case_schema();
  std::vector<std::string> o = kCoarse;
  o.push_back("fluid.fv.coupling.strip_patches=[\"flap\",\"square\"]");
  const io::Case config = schema.load_file(std::string(BFSI_SOURCE_DIR) + "/cases/fsi/flap_square.toml", o);
  EXPECT_THROW(fv_fluid_model_from_case(config, 1), bfsi::core::InputError);
}

}  // namespace
}  // namespace bfsi::fluid::fv
