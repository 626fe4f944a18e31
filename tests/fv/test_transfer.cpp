// The transfer of a finite-volume run onto a new mesh (re-meshing): conservation of the current and the
// previous time level to round-off, a uniform flow kept uniform through a re-meshing of a moving mesh
// and the moving steps after it (the geometric conservation law carried over), and a transfer onto the
// same mesh that continues the run as if nothing had happened.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fluid/fv/transfer.hpp"
#include "mesh/remesh.hpp"
#include "moving_mesh_case.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;
using namespace bfsi::fluid::fv::testing;

namespace {

const MeshCase kTriangles{2, mesh::CellType::triangle};

Primitive wavy(const Vector3& x) {
  Primitive w;
  w << 1.2 * (1.0 + 0.1 * std::sin(6.0 * x.x())), 150.0, 20.0 * std::cos(5.0 * x.y()), 0.0, 1e5;
  return w;
}

/// The box's nodes moved smoothly (a wave in y, boundary nodes along their sides only) at step k.
std::vector<Vector3> wave(const std::vector<Vector3>& reference, int k) {
  std::vector<Vector3> x = reference;
  for (Vector3& p : x) {
    const double bump = std::sin(std::numbers::pi * p.x()) * std::sin(std::numbers::pi * p.y());
    p.x() += 0.03 * bump * std::sin(0.7 * (k + 1));
    p.y() += 0.02 * bump * std::cos(0.5 * (k + 1));
  }
  return x;
}

/// sum V U of the five flow variables of a level (structure of arrays) over volumes `v`.
std::array<double, 5> integrals(const std::vector<double>& u, const std::vector<double>& v) {
  std::array<double, 5> sum{};
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t c = 0; c < n; ++c) sum[k] += v[c] * u[k * n + c];
  return sum;
}

/// Largest difference of two levels (n_vars blocks), each variable relative to its largest magnitude.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b, int n_vars) {
  EXPECT_EQ(a.size(), b.size());
  const std::size_t n = a.size() / std::size_t(n_vars);
  double worst = 0.0;
  for (std::size_t k = 0; k < std::size_t(n_vars); ++k) {
    double diff = 0.0, scale = 0.0;
    for (std::size_t c = 0; c < n && k * n + c < b.size(); ++c) {
      diff = std::max(diff, std::abs(a[k * n + c] - b[k * n + c]));
      scale = std::max(scale, std::abs(a[k * n + c]));
    }
    if (scale > 0.0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

}  // namespace

TEST(Transfer, ConservesTheCurrentAndThePreviousLevelToRoundOff) {
  const mesh::Mesh m = box(kTriangles, 12);
  Settings s = farfield_settings(2, FluxScheme::roe);
  Solver solver(m, s);
  solver.set_state(wavy);
  for (int k = 0; k < 3; ++k) solver.step_dual_time(2e-4, wave(m.nodes(), k));

  TransferReport report;
  const auto next = transfer_solution(solver, mesh::Mesh(mesh::remesh(solver.mesh())), 2, &report);
  EXPECT_TRUE(report.kept_history);
  EXPECT_NE(next->mesh().nodes(), solver.mesh().nodes()) << "a new mesh, not a copy";
  EXPECT_LT(report.mass_error, 1e-14);
  EXPECT_LT(report.momentum_error, 1e-14);
  EXPECT_LT(report.energy_error, 1e-14);
  const StepSnapshot a = solver.save_step(), b = next->save_step();
  EXPECT_EQ(b.time, a.time);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.levels.dt_previous, a.levels.dt_previous);
  const auto before = integrals(a.levels.previous, a.levels.volume_previous);
  const auto after = integrals(b.levels.previous, b.levels.volume_previous);
  for (std::size_t k = 0; k < 5; ++k) {
    if (k == 3) continue;  // no z momentum in 2D
    EXPECT_NEAR(after[k], before[k], 1e-13 * std::abs(before[k])) << "previous level, variable " << k;
  }
  // The new mesh's previous configuration covers the old one's region: the same total volume.
  double v0 = 0.0, v1 = 0.0;
  for (double v : a.levels.volume_previous) v0 += v;
  for (double v : b.levels.volume_previous) v1 += v;
  EXPECT_NEAR(v1, v0, 1e-14 * v0);
}

TEST(Transfer, UniformFlowStaysUniformThroughARemeshingOfAMovingMesh) {
  // BDF2 on a mesh whose every node jumps at random; re-meshed after three steps; three more random
  // steps of the new mesh: the geometric conservation law must hold across the transfer.
  for (FluxScheme flux : {FluxScheme::roe, FluxScheme::ausm_up}) {
    const mesh::Mesh m = box(kTriangles, 12);
    auto solver = std::make_unique<Solver>(m, farfield_settings(2, flux));
    solver->set_freestream();
    const Primitive w0 = solver->freestream();
    const double steps[] = {1e-3, 1.2e-3, 0.9e-3, 1.1e-3, 1e-3, 1e-3, 0.9e-3, 1e-3};
    for (int k = 0; k < 3; ++k) solver->step_dual_time(steps[k], random_positions(m, m.nodes(), 0.015, 200u + k));
    // Re-meshed twice, with moving steps between and after.
    for (int k = 3; k < 8; ++k) {
      if (k == 3 || k == 5) {
        TransferReport report;
        solver = transfer_solution(*solver, mesh::Mesh(mesh::remesh(solver->mesh())), 2, &report);
        EXPECT_TRUE(report.kept_history);
        EXPECT_LT(deviation(*solver, w0), 1e-13);
      }
      const std::vector<Vector3> now = solver->mesh().nodes();
      solver->step_dual_time(steps[k], random_positions(solver->mesh(), now, 0.004, 300u + k));
    }
    EXPECT_LT(deviation(*solver, w0), 1e-12) << to_string(flux);
  }
}

TEST(Transfer, OntoTheSameMeshTheRunGoesOnUnchanged) {
  // The transfer itself is exact to round-off; the steps after it then differ only as much as the
  // inexact inner solves (GMRES to its tolerance) let round-off grow.
  const mesh::Mesh m = box(kTriangles, 10);
  Settings s = farfield_settings(2, FluxScheme::roe);
  s.inner_iterations = 4;
  Solver reference(m, s);
  reference.set_state(wavy);
  for (int k = 0; k < 5; ++k) reference.step_dual_time(2e-4, wave(m.nodes(), k));

  Solver first(m, s);
  first.set_state(wavy);
  for (int k = 0; k < 3; ++k) first.step_dual_time(2e-4, wave(m.nodes(), k));
  const auto second = transfer_solution(first, first.mesh(), 2);
  const StepSnapshot a = first.save_step(), b = second->save_step();
  EXPECT_LT(relative_difference(a.discrete.conservative, b.discrete.conservative, 5), 1e-14);
  EXPECT_LT(relative_difference(a.levels.previous, b.levels.previous, 5), 1e-14);
  EXPECT_LT(relative_difference(a.levels.volume_previous, b.levels.volume_previous, 1), 1e-14);
  EXPECT_LT(relative_difference(a.levels.volume_current, b.levels.volume_current, 1), 1e-14);
  double swept = 0.0, largest = 0.0;
  for (std::size_t f = 0; f < a.levels.swept_previous.size(); ++f) {
    swept = std::max(swept, std::abs(a.levels.swept_previous[f] - b.levels.swept_previous[f]));
    largest = std::max(largest, std::abs(a.levels.swept_previous[f]));
  }
  EXPECT_LT(swept, 1e-12 * largest);
  for (int k = 3; k < 5; ++k) second->step_dual_time(2e-4, wave(m.nodes(), k));
  EXPECT_LT(relative_difference(reference.conservative_values(), second->conservative_values(), 5), 1e-8);
}
