// Verification: a manufactured solution of the steady compressible Navier-Stokes equations (all
// terms: convection, pressure, viscous stresses with Sutherland's law, heat conduction), observed
// L2 order on refined triangular and quadrilateral meshes and on a distorted triangular family.
//
// The solution is a smooth sum of sines and cosines in the style of Roy et al. (2004), subsonic
// (Mach 0.6-0.9) with a cell Reynolds number of order one on the finest mesh, so that the viscous
// terms are as large as the convective ones. The source term S = div F(w(x)) is formed from the
// exact physical flux F = F_inviscid - F_viscous, built from the analytic fields and their analytic
// gradients, differentiated once more by a fourth-order central difference (step 1e-3, error below
// 1e-9: far below the discretisation errors measured here). BFSI_MMS_128=1 adds a fourth mesh, n = 128
// (several minutes), to show the asymptotic orders.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>

#include "verification_cases.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;

namespace {

constexpr double kPi = std::numbers::pi;

/// One term amp * f(k pi arg) with f = sin or cos and arg = x, y or x y.
struct Term {
  enum class Arg { x, y, xy };
  double amp;
  bool sine;
  double k;
  Arg arg;
};

/// A field c0 + sum of terms, with its analytic gradient.
struct Field {
  double c0;
  std::array<Term, 3> terms;

  double value(double x, double y) const {
    double f = c0;
    for (const Term& t : terms) {
      const double theta = t.k * kPi * argument(t, x, y);
      f += t.amp * (t.sine ? std::sin(theta) : std::cos(theta));
    }
    return f;
  }
  Vector3 gradient(double x, double y) const {
    Vector3 g = Vector3::Zero();
    for (const Term& t : terms) {
      const double theta = t.k * kPi * argument(t, x, y);
      const double df = t.amp * t.k * kPi * (t.sine ? std::cos(theta) : -std::sin(theta));
      switch (t.arg) {
        case Term::Arg::x:
          g.x() += df;
          break;
        case Term::Arg::y:
          g.y() += df;
          break;
        case Term::Arg::xy:
          g.x() += df * y;
          g.y() += df * x;
          break;
      }
    }
    return g;
  }
  static double argument(const Term& t, double x, double y) {
    return t.arg == Term::Arg::x ? x : t.arg == Term::Arg::y ? y : x * y;
  }
};

using A = Term::Arg;

/// The manufactured state on the unit square, for the dimensionless gas of verification_cases.hpp.
struct Manufactured {
  IdealGas gas;
  Field rho{1.0, {{{0.15, true, 0.75, A::x}, {0.1, false, 1.0, A::y}, {0.08, false, 1.25, A::xy}}}};
  Field u{0.7, {{{0.1, true, 5.0 / 3.0, A::x}, {0.1, false, 1.5, A::y}, {-0.07, false, 0.6, A::xy}}}};
  Field v{0.3, {{{-0.08, false, 1.5, A::x}, {0.12, true, 1.0, A::y}, {0.05, false, 0.9, A::xy}}}};
  Field p{1.0 / 1.4, {{{0.14, false, 1.0, A::x}, {0.07, true, 1.25, A::y}, {-0.035, true, 0.75, A::xy}}}};

  Manufactured() {
    gas = fvtest::unit_gas();
    // Sutherland's law in units of the reference temperature (S / T_ref as for air at 288 K).
    gas.mu_ref = 0.01;
    gas.t_ref = 1.0;
    gas.sutherland = 110.4 / 288.15;
  }

  Primitive operator()(const Vector3& x, double /*t*/ = 0.0) const {
    Primitive w;
    w << rho.value(x.x(), x.y()), u.value(x.x(), x.y()), v.value(x.x(), x.y()), 0.0, p.value(x.x(), x.y());
    return w;
  }

  /// Exact physical flux through the unit normal e_j (inviscid minus viscous).
  State flux(double x, double y, int j) const {
    const Primitive w = (*this)(Vector3(x, y, 0.0));
    const Vector3 n = j == 0 ? Vector3::UnitX() : Vector3::UnitY();
    Matrix3 grad_u = Matrix3::Zero();
    grad_u.row(0) = u.gradient(x, y).transpose();
    grad_u.row(1) = v.gradient(x, y).transpose();
    const double temp = temperature(w, gas);
    const Vector3 grad_t =
        (p.gradient(x, y) - temp * gas.gas_constant * rho.gradient(x, y)) / (w[0] * gas.gas_constant);
    const double mu = viscosity(temp, gas);
    return euler_flux(w, n, 0.0, gas) - viscous_flux(velocity(w), grad_u, grad_t, mu, conductivity(mu, gas), n);
  }

  /// S = d F_x / dx + d F_y / dy by fourth-order central differences of the exact flux.
  State source(const Vector3& c) const {
    constexpr double h = 1e-3;
    State s = State::Zero();
    for (int j = 0; j < 2; ++j) {
      auto at = [&](double offset) { return j == 0 ? flux(c.x() + offset, c.y(), 0) : flux(c.x(), c.y() + offset, 1); };
      s += (-at(2 * h) + 8.0 * at(h) - 8.0 * at(-h) + at(-2 * h)) / (12.0 * h);
    }
    return s;
  }
};

struct Errors {
  double rho = 0, u = 0, p = 0;
};

Errors solve_mms(mesh::CellType type, int n, double jitter, FluxScheme flux) {
  mesh::BoxSpec spec;
  spec.dim = 2;
  spec.type = type;
  spec.origin = Vector3::Zero();
  spec.length = Vector3(1.0, 1.0, 1.0);
  spec.cells = {n, n, 1};
  mesh::MeshData data = mesh::generate_box(spec);
  if (jitter > 0.0) mesh::jitter_interior_nodes(data, jitter / n, 7);
  const mesh::Mesh m(std::move(data));

  const Manufactured exact;
  Settings s;
  s.gas = exact.gas;
  s.viscous = true;
  s.flux = flux;
  s.limiter = Limiter::none;
  s.freestream.mach = 0.7;
  s.freestream.pressure = 1.0 / 1.4;
  s.freestream.temperature = 1.0 / 1.4;
  for (const char* patch : {"xmin", "xmax", "ymin", "ymax"}) s.boundaries.push_back({patch, BoundaryType::dirichlet});
  s.cfl = 10.0;
  s.cfl_growth = 2.0;
  s.cfl_max = 1e6;
  s.max_iterations = 1000;
  s.tolerance = 1e-10;
  s.krylov_iterations = 30;
  s.krylov_tolerance = 0.01;
  Solver solver(m, s);
  solver.set_dirichlet(exact);
  solver.set_source([&](const Vector3& x) { return exact.source(x); });
  solver.set_state([&](const Vector3& x) { return exact(x); });
  const SteadyResult result = solver.solve_steady();
  EXPECT_TRUE(result.converged) << "n " << n << ": residual drop " << result.residual_drop << " after "
                                << result.iterations << " iterations";

  Errors e;
  double volume = 0.0;
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const Primitive d = solver.primitive(c) - exact(m.cell_centre(c));
    const double vol = m.cell_volume(c);
    e.rho += vol * d[0] * d[0];
    e.u += vol * (d[1] * d[1] + d[2] * d[2]);
    e.p += vol * d[4] * d[4];
    volume += vol;
  }
  e.rho = std::sqrt(e.rho / volume);
  e.u = std::sqrt(e.u / volume);
  e.p = std::sqrt(e.p / volume);
  return e;
}

/// The study on n = 16, 32, 64 (and 128 with BFSI_MMS_128); the observed order of the finest pair of
/// meshes must reach the theoretical 2 within 0.2 for density, velocity and pressure.
void mms_order_study(const std::string& label, mesh::CellType type, double jitter, FluxScheme flux) {
  std::vector<int> sizes{16, 32, 64};
  if (std::getenv("BFSI_MMS_128") != nullptr) sizes.push_back(128);
  std::vector<double> h, e_rho, e_u, e_p;
  for (int n : sizes) {
    const Errors e = solve_mms(type, n, jitter, flux);
    h.push_back(1.0 / n);
    e_rho.push_back(e.rho);
    e_u.push_back(e.u);
    e_p.push_back(e.p);
  }
  const auto p_rho = fvtest::observed_orders(h, e_rho), p_u = fvtest::observed_orders(h, e_u),
             p_p = fvtest::observed_orders(h, e_p);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    std::cout << fmt::format("NS MMS {} n {:3d}: L2 rho {:.3e}  |u| {:.3e}  p {:.3e}", label, sizes[i], e_rho[i],
                             e_u[i], e_p[i]);
    if (i > 0) std::cout << fmt::format("   orders {:.2f} {:.2f} {:.2f}", p_rho[i - 1], p_u[i - 1], p_p[i - 1]);
    std::cout << "\n";
  }
  EXPECT_GE(p_rho.back(), 1.8);
  EXPECT_GE(p_u.back(), 1.8);
  EXPECT_GE(p_p.back(), 1.8);
}

}  // namespace

#ifndef BFSI_OPEN_TARGETS
TEST(FvNavierStokesMms, SecondOrderOnTriangles) {
  mms_order_study("triangles", mesh::CellType::triangle, 0.0, FluxScheme::roe);
}

// The viscous boundary fluxes take a second-order face gradient (BoundaryFaceGradients, docs/fv.md);
// with the former one-sided difference over half a cell, density converged at only 1.55-1.66 here.
TEST(FvNavierStokesMms, SecondOrderOnQuadrilaterals) {
  mms_order_study("quadrilaterals", mesh::CellType::quadrilateral, 0.0, FluxScheme::hllc);
}

#else
// Open target (test_fv_mms_open, label open, not run by CI): interior nodes moved randomly by up to 25 %
// of h. Pressure reaches 1.74 (n = 64) and 1.78 (n = 128) only: the interior face gradients (mean of the
// cell gradients, corrected along the line of the centres) are first order on such meshes; with the
// exact face gradient on every face it is 1.93 (docs/validation.md).
TEST(FvNavierStokesMmsOpen, SecondOrderOnDistortedTriangles) {
  mms_order_study("distorted triangles", mesh::CellType::triangle, 0.25, FluxScheme::roe);
}
#endif
