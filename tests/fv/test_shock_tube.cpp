// Verification: Sod's shock tube on a quasi-1D strip of quadrilaterals against the exact Riemann
// solution (explicit SSP-RK3, MUSCL with limiters), for every flux.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "fluid/fv/exact_riemann.hpp"
#include "verification_cases.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;

namespace {

const Riemann1D kLeft{1.0, 0.0, 1.0}, kRight{0.125, 0.0, 0.1};

double sod_l1_error(int n, FluxScheme flux, Limiter limiter) {
  mesh::BoxSpec spec;
  spec.type = mesh::CellType::quadrilateral;
  spec.length = Vector3(1.0, 1.0 / n, 1.0);
  spec.cells = {n, 1, 1};
  const mesh::Mesh m(mesh::generate_box(spec));
  Settings s;
  s.gas = fvtest::unit_gas();
  s.freestream.mach = 0.0;
  s.freestream.pressure = 1.0;
  s.freestream.temperature = 1.0;
  s.flux = flux;
  s.limiter = limiter;
  for (const char* p : {"xmin", "xmax", "ymin", "ymax"}) s.boundaries.push_back({p, BoundaryType::slip_wall});
  Solver solver(m, s);
  solver.set_state([](const Vector3& x) {
    const Riemann1D& side = x.x() < 0.5 ? kLeft : kRight;
    Primitive w;
    w << side.rho, side.u, 0.0, 0.0, side.p;
    return w;
  });
  const double t_end = 0.2;
  const double dt0 = solver.stable_time_step(0.6);
  const int steps = static_cast<int>(std::ceil(t_end / dt0));
  for (int k = 0; k < steps; ++k) solver.step_explicit(t_end / steps);
  double error = 0.0;
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const Riemann1D exact = exact_riemann(kLeft, kRight, 1.4, (m.cell_centre(c).x() - 0.5) / t_end);
    error += std::abs(solver.primitive(c)[0] - exact.rho) * m.cell_volume(c) * n;  // per unit length
  }
  return error;
}

}  // namespace

TEST(FvShockTube, SodAgainstTheExactSolution) {
  for (FluxScheme flux : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up}) {
    for (Limiter limiter : {Limiter::barth_jespersen, Limiter::venkatakrishnan}) {
      const double coarse = sod_l1_error(100, flux, limiter);
      const double fine = sod_l1_error(200, flux, limiter);
      std::cout << fmt::format("Sod {} {}: L1(rho) {:.4e} (100 cells), {:.4e} (200 cells), order {:.2f}\n",
                               to_string(flux), to_string(limiter), coarse, fine, std::log2(coarse / fine));
      EXPECT_LT(fine, 0.006) << to_string(flux);
      EXPECT_GT(std::log2(coarse / fine), 0.6) << to_string(flux);  // discontinuities: order near 1 at best
    }
  }
}
