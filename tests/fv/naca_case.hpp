// The NACA 0012 validation set-up (benchmarks.md 5.1): M 0.5, alpha 1.25 deg, far field 100 c.
#pragma once

#include <chrono>

#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"

namespace bfsi::fvtest {

/// Grid-converged C_L of Vassberg and Jameson (2010), CFL3D, far field about 150 c.
inline constexpr double kNacaReferenceLift = 0.179783519;

struct NacaResult {
  mesh::Index cells = 0;
  double lift = 0, drag = 0, moment = 0, residual_drop = 1, seconds = 0;
  int iterations = 0;
  bool converged = false;
};

/// The mesh family of cases/fv/naca0012.toml: every size halves per refinement level.
inline mesh::AirfoilSpec naca_mesh_spec(int refinement) {
  mesh::AirfoilSpec spec;
  spec.surface_size = 0.04;
  spec.edge_size = 0.008;
  spec.growth = 0.3;
  spec.refinement = refinement;
  return spec;
}

/// The family of the grid-convergence study: the same field growth as naca_mesh_spec, surface and
/// edge sizes halved (the lift depends mostly on the resolution near the aerofoil); every size halves
/// per level. Levels 1 / 2 / 3 have 9,634 / 38,044 / 151,096 cells and 226 / 452 / 902 wall faces.
inline mesh::AirfoilSpec naca_study_mesh_spec(int refinement) {
  mesh::AirfoilSpec spec = naca_mesh_spec(refinement);
  spec.surface_size = 0.02;
  spec.edge_size = 0.004;
  return spec;
}

/// Options of a NACA 0012 run beyond the case file's settings.
struct NacaOptions {
  bool vortex_correction = false;      ///< far-field point vortex of the current lift
  double coefficient_tolerance = 0.0;  ///< stop when C_L and C_D vary less than this over 20 iterations
  bool newton_krylov = false;          ///< Jacobian-free Newton-Krylov, 100 GMRES iterations to a drop of 0.01
};

inline fluid::fv::Settings naca_settings(int max_iterations, const NacaOptions& options = {}) {
  using namespace fluid::fv;
  Settings s;
  s.freestream.mach = 0.5;
  s.freestream.alpha_deg = 1.25;
  s.limiter = Limiter::none;
  s.boundaries = {{"wall", BoundaryType::slip_wall}, {"farfield", BoundaryType::farfield}};
  s.cfl = 5.0;
  s.cfl_growth = 1.5;
  s.cfl_max = 1e5;
  s.first_order_iterations = 20;
  s.max_iterations = max_iterations;
  s.tolerance = 1e-9;
  s.krylov_iterations = 20;
  s.krylov_tolerance = 0.1;
  s.farfield_vortex = options.vortex_correction;
  s.coefficient_tolerance = options.coefficient_tolerance;
  s.coefficient_window = 20;
  if (options.newton_krylov) {
    s.linear_solver = LinearSolver::newton_krylov;
    s.krylov_iterations = 100;
    s.krylov_tolerance = 0.01;
  }
  return s;
}

inline NacaResult run_naca(const mesh::AirfoilSpec& spec, int max_iterations, const NacaOptions& options = {}) {
  const mesh::Mesh m(mesh::generate_naca0012(spec));
  fluid::fv::Solver solver(m, naca_settings(max_iterations, options));
  const auto start = std::chrono::steady_clock::now();
  const auto result = solver.solve_steady();
  const auto c = solver.coefficients(solver.loads());
  NacaResult r;
  r.cells = m.n_cells();
  r.lift = c.lift;
  r.drag = c.drag;
  r.moment = c.moment.z();
  r.residual_drop = result.residual_drop;
  r.iterations = result.iterations;
  r.converged = result.converged;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace bfsi::fvtest
