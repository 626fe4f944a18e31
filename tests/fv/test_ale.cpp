// Moving meshes (ALE): the swept volumes add up to the volume changes, the discrete geometric
// conservation law keeps a uniform flow uniform to round-off on arbitrarily deforming 2D and 3D meshes
// (BDF1 and variable-step BDF2, moving no-slip walls included), a repeated step and a restart reproduce
// the run bitwise, a motion that inverts a cell stops with a diagnosis, and a rigidly rotated NACA 0012
// mesh gives the loads of the fixed mesh at the rotated incidence.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

#include "core/error.hpp"
#include "fluid/fv/ale.hpp"
#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"
#include "moving_mesh_case.hpp"
#include "naca_case.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;
using namespace bfsi::fluid::fv::testing;

TEST(AleGeometry, SweptVolumesAddUpToTheVolumeChangeOfEveryCell) {
  for (const MeshCase& mc : kMeshCases) {
    const int n = mc.dim == 2 ? 8 : 4;
    mesh::Mesh m = box(mc, n);
    const std::vector<Vector3> from = m.nodes();
    const std::vector<Vector3> to = random_positions(m, from, 0.1 / n, 11u);
    std::vector<double> before(static_cast<std::size_t>(m.n_cells()));
    for (mesh::Index c = 0; c < m.n_cells(); ++c) before[static_cast<std::size_t>(c)] = m.cell_volume(c);
    const std::vector<double> swept = swept_volumes(m, from, to);
    m.set_nodes(to);
    double worst = 0.0, largest_change = 0.0;
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      double sum = 0.0;
      const auto faces = m.cell_faces(c);
      const auto signs = m.cell_face_signs(c);
      for (std::size_t k = 0; k < faces.size(); ++k) sum += signs[k] * swept[static_cast<std::size_t>(faces[k])];
      const double change = m.cell_volume(c) - before[static_cast<std::size_t>(c)];
      worst = std::max(worst, std::abs(sum - change) / before[static_cast<std::size_t>(c)]);
      largest_change = std::max(largest_change, std::abs(change) / before[static_cast<std::size_t>(c)]);
    }
    EXPECT_LT(worst, 1e-13) << name_of(mc);
    EXPECT_GT(largest_change, 0.05) << name_of(mc) << ": the motion must change the volumes";
  }
}

TEST(AleSolver, UniformFlowStaysUniformOnArbitrarilyDeformingMeshes) {
  // BDF1, then variable-step BDF2 (the step changes by up to 60 %), on a mesh whose every node jumps at
  // random each step, then two steps at rest (BDF2 still sees the last motion in its grid speeds).
  const double steps[] = {1e-3, 1.3e-3, 0.8e-3, 1.2e-3, 1.2e-3, 0.7e-3, 1e-3, 1e-3};
  for (const MeshCase& mc : kMeshCases) {
    for (FluxScheme flux : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up}) {
      const int n = mc.dim == 2 ? 10 : 4;
      const mesh::Mesh m = box(mc, n);
      Solver solver(m, farfield_settings(mc.dim, flux));
      solver.set_freestream();
      const Primitive w0 = solver.freestream();
      for (int k = 0; k < 8; ++k) {
        const auto next =
            k < 6 ? random_positions(m, m.nodes(), 0.2 / n, 100u + static_cast<unsigned>(k)) : std::vector<Vector3>{};
        solver.step_dual_time(steps[k], next);
      }
      EXPECT_TRUE(solver.mesh_moving());
      EXPECT_LT(deviation(solver, w0), 1e-12) << name_of(mc) << " " << to_string(flux);
    }
  }
}

TEST(AleSolver, MovingNoSlipWallsCarryAUniformFlowAlong) {
  // A box of no-slip walls translating with the flow: the uniform state moving with the walls is the
  // exact solution, so the wall velocities must equal the motion and let no mass through.
  for (const MeshCase& mc : {kMeshCases[0], kMeshCases[4]}) {
    const int n = mc.dim == 2 ? 10 : 4;
    const mesh::Mesh m = box(mc, n);
    Settings s = farfield_settings(mc.dim, FluxScheme::roe);
    for (BoundarySpec& b : s.boundaries) b.type = BoundaryType::wall_adiabatic;
    s.freestream.alpha_deg = 30.0;
    s.freestream.beta_deg = mc.dim == 3 ? 10.0 : 0.0;
    Solver solver(m, s);
    solver.set_freestream();
    const Primitive w0 = solver.freestream();
    const Vector3 v = velocity(w0);
    double t = 0.0;
    for (double dt : {1e-4, 1.5e-4, 1e-4, 0.8e-4}) {
      t += dt;
      std::vector<Vector3> next = m.nodes();
      for (Vector3& x : next) x += t * v;
      solver.step_dual_time(dt, next);
    }
    EXPECT_LT(deviation(solver, w0), 1e-12) << name_of(mc);
  }
}

TEST(AleSolver, ARepeatedStepAndARestartReproduceTheRunBitwise) {
  const MeshCase mc{2, mesh::CellType::triangle};
  const mesh::Mesh m = box(mc, 10);
  Settings s = farfield_settings(2, FluxScheme::roe);
  s.inner_iterations = 4;
  auto initial = [](const Vector3& x) {
    Primitive w;
    w << 1.2 * (1.0 + 0.1 * std::sin(6.0 * x.x())), 150.0, 20.0 * std::cos(5.0 * x.y()), 0.0, 1e5;
    return w;
  };
  auto positions = [&m](int k) {
    std::vector<Vector3> x = m.nodes();
    for (Vector3& p : x) p.y() += 0.02 * std::sin(std::numbers::pi * p.x()) * std::sin(0.7 * (k + 1));
    return x;
  };
  const double dt = 2e-4;
  Solver reference(m, s);
  reference.set_state(initial);
  for (int k = 0; k < 6; ++k) reference.step_dual_time(dt, positions(k));

  // A coupling scheme repeats a step from its saved state, the second time with the same motion.
  Solver repeated(m, s);
  repeated.set_state(initial);
  const auto checkpoint = std::filesystem::temp_directory_path() / "bfsi_ale_checkpoint.bin";
  for (int k = 0; k < 3; ++k) {
    const StepSnapshot saved = repeated.save_step();
    std::vector<Vector3> wrong = positions(k);
    for (Vector3& p : wrong) p *= 1.001;
    repeated.step_dual_time(dt, wrong);
    repeated.restore_step(saved);
    repeated.step_dual_time(dt, positions(k));
  }
  repeated.write_checkpoint(checkpoint);

  Solver restarted(m, s);
  restarted.read_checkpoint(checkpoint);
  EXPECT_TRUE(restarted.mesh_moving());
  for (int k = 3; k < 6; ++k) restarted.step_dual_time(dt, positions(k));
  std::filesystem::remove(checkpoint);

  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    ASSERT_EQ(restarted.conservative(c), reference.conservative(c)) << "cell " << c;
  }
  EXPECT_EQ(restarted.mesh().nodes(), reference.mesh().nodes());
  EXPECT_EQ(restarted.time(), reference.time());
}

TEST(AleSolver, AMotionThatInvertsACellStopsWithADiagnosisAndKeepsTheMesh) {
  const MeshCase mc{2, mesh::CellType::quadrilateral};
  const mesh::Mesh m = box(mc, 6);
  Solver solver(m, farfield_settings(2, FluxScheme::roe));
  std::vector<Vector3> next = m.nodes();
  // Push one interior node across its neighbours.
  const std::size_t interior = 3 * 7 + 3;
  next[interior].x() += 0.5;
  try {
    solver.step_dual_time(1e-3, next);
    FAIL() << "an inverting motion was accepted";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(solver.mesh().nodes(), m.nodes());
}

TEST(AleSolver, RigidlyRotatedNacaGivesTheLoadsOfTheFixedMeshAtTheRotatedIncidence) {
  // The whole NACA 0012 mesh pitched nose-up by 4 degrees about the moment point sees the free stream
  // at alpha + 4 degrees: lift, drag (both relative to the stream) and the pitching moment must be
  // those of the fixed mesh at alpha + 4 degrees, whether the mesh was rotated before the solve or
  // during 8 ALE steps of a smooth pitch-up ramp followed by steps at rest.
  const mesh::Mesh fixed(mesh::generate_naca0012(fvtest::naca_mesh_spec(0)));
  const double pitch = 4.0, alpha = 1.25;
  const Vector3 pivot(0.25, 0.0, 0.0);
  auto rotated = [&](double degrees) {
    // Nose-up: clockwise in the x-y plane.
    const double a = -degrees * std::numbers::pi / 180.0;
    std::vector<Vector3> x = fixed.nodes();
    for (Vector3& p : x) {
      const Vector3 r = p - pivot;
      p = pivot + Vector3(std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y(), 0.0);
    }
    return x;
  };
  Settings s = fvtest::naca_settings(400);
  s.threads = 1;
  s.freestream.alpha_deg = alpha + pitch;
  Solver at_incidence(fixed, s);
  at_incidence.solve_steady();
  const Coefficients reference = at_incidence.coefficients(at_incidence.loads());

  s.freestream.alpha_deg = alpha;
  mesh::Mesh turned = fixed;
  turned.set_nodes(rotated(pitch));
  Solver pre_rotated(turned, s);
  pre_rotated.solve_steady();
  const Coefficients static_rotation = pre_rotated.coefficients(pre_rotated.loads());

  Settings d = s;
  d.scheme = TimeScheme::bdf2;
  d.inner_iterations = 60;
  d.inner_tolerance = 1e-4;
  d.cfl = 50.0;
  d.cfl_max = 1e4;
  d.cfl_growth = 2.0;
  Solver moving(fixed, d);
  moving.set_freestream();
  const double dt = 0.02 / velocity(moving.freestream()).norm();  // 0.02 chords of travel per step
  for (int k = 1; k <= 8; ++k) {
    const double ramp = 0.5 * (1.0 - std::cos(std::numbers::pi * k / 8.0));
    const int inner = moving.step_dual_time(dt, rotated(pitch * ramp));
    std::cout << fmt::format("ALE pitch-up step {}: {} inner iterations, CL {:.6f}\n", k, inner,
                             moving.coefficients(moving.loads()).lift);
  }
  // At rest: physical steps long enough (1e4 chord flow times) for the flow to settle.
  for (int k = 0; k < 6; ++k) {
    const int inner = moving.step_dual_time(1e4 * dt);
    std::cout << fmt::format("ALE at rest step {}: {} inner iterations, CL {:.6f}\n", k, inner,
                             moving.coefficients(moving.loads()).lift);
  }
  const Coefficients dynamic = moving.coefficients(moving.loads());

  std::cout << fmt::format(
      "NACA 0012 at {} + {} deg: fixed mesh CL {:.8f} CD {:.8f} CM {:.8f}; rotated mesh CL {:.8f} CD {:.8f} CM {:.8f}; "
      "rotated by ALE CL {:.8f} CD {:.8f} CM {:.8f}\n",
      alpha, pitch, reference.lift, reference.drag, reference.moment.z(), static_rotation.lift, static_rotation.drag,
      static_rotation.moment.z(), dynamic.lift, dynamic.drag, dynamic.moment.z());
  // Rotation invariance of the discretisation: the same discrete problem, rotated.
  EXPECT_NEAR(static_rotation.lift, reference.lift, 1e-7);
  EXPECT_NEAR(static_rotation.drag, reference.drag, 1e-7);
  EXPECT_NEAR(static_rotation.moment.z(), reference.moment.z(), 1e-7);
  // After the ALE motion the flow converges to the same steady state.
  EXPECT_NEAR(dynamic.lift, reference.lift, 1e-4 * std::abs(reference.lift));
  EXPECT_NEAR(dynamic.drag, reference.drag, 1e-5);
  EXPECT_NEAR(dynamic.moment.z(), reference.moment.z(), 1e-4 * std::abs(reference.moment.z()) + 1e-6);
}
