#pragma once
// Shared set-up of the low-Mach tests. Low-Mach (all-speed) treatment: the inviscid NACA 0012 at alpha 2 deg and
// M 0.5 down to 0.001 on the coarse mesh of cases/fv/naca0012.toml (1976 cells), Roe, first or second order (20
// first-order iterations, then second order without a limiter). With the Weiss-Smith preconditioned pseudo time and
// dissipation the solution does not depend on M: C_L agrees and the pressure fluctuations scale with M^2 (Guillard and
// Viozat 1999: (p_max - p_min) / (rho u^2) stays O(1)). Plain Roe does neither.
#include <algorithm>
#include <cmath>

#include "fluid/fv/solver.hpp"
#include "naca_case.hpp"

namespace bfsi::fvtest {

using namespace bfsi::fluid::fv;

struct LowMachResult {
  double lift = 0.0;
  double pressure_range = 0.0;  ///< (p_max - p_min) / (rho_inf |u_inf|^2) over the cells
  int iterations = 0;
  bool converged = false;
};

inline const mesh::Mesh& naca_mesh() {
  static const mesh::Mesh m(mesh::generate_naca0012(fvtest::naca_mesh_spec(0)));
  return m;
}

inline LowMachResult solve_low_mach(double mach, bool preconditioned, int order = 2) {
  Settings s;
  s.flux = FluxScheme::roe;
  s.order = order;
  s.limiter = Limiter::none;
  s.first_order_iterations = order == 2 ? 20 : 0;
  s.freestream.mach = mach;
  s.freestream.alpha_deg = 2.0;
  s.scheme = TimeScheme::implicit;
  s.linear_solver = LinearSolver::gmres;
  s.cfl = 5.0;
  s.cfl_growth = 1.5;
  s.cfl_max = 1e5;
  s.max_iterations = 300;
  s.tolerance = 1e-8;
  s.threads = 1;
  s.boundaries = {{"wall", BoundaryType::slip_wall}, {"farfield", BoundaryType::farfield}};
  if (preconditioned) {
    s.preconditioning.enabled = true;
    s.flux_options.preconditioning_floor = s.preconditioning.cutoff * mach * 340.29;  // ~ cutoff |u_inf|
  }
  Solver solver(naca_mesh(), s);
  solver.set_freestream();
  const SteadyResult r = solver.solve_steady();
  LowMachResult out;
  out.lift = solver.coefficients(solver.loads()).lift;
  out.iterations = r.iterations;
  out.converged = r.converged;
  double lo = 1e300, hi = -1e300;
  for (mesh::Index c = 0; c < naca_mesh().n_cells(); ++c) {
    lo = std::min(lo, solver.primitive(c)[4]);
    hi = std::max(hi, solver.primitive(c)[4]);
  }
  const Primitive inf = solver.freestream();
  out.pressure_range = (hi - lo) / (inf[0] * velocity(inf).squaredNorm());
  return out;
}

}  // namespace bfsi::fvtest
