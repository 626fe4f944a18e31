// Unit tests of the flux kernels: consistency, conservation, upwinding, wall behaviour, ALE frame.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fv/exact_riemann.hpp"
#include "fluid/fv/flux.hpp"

using namespace bfsi;
using namespace bfsi::fluid::fv;

namespace {

const IdealGas kGas{};
const FluxScheme kSchemes[] = {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up, FluxScheme::rusanov};

Primitive prim(double rho, double u, double v, double w, double p) {
  Primitive x;
  x << rho, u, v, w, p;
  return x;
}

double max_diff(const State& a, const State& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(FvFlux, GasConversionsRoundTrip) {
  const Primitive w = prim(1.2, 30.0, -4.0, 2.0, 9.0e4);
  const Primitive back = to_primitive(to_conservative(w, kGas), kGas);
  EXPECT_LT((w - back).cwiseAbs().maxCoeff() / 9e4, 1e-14);
  EXPECT_NEAR(temperature(prim(1.0, 0, 0, 0, 287.058), kGas), 1.0, 1e-14);
  EXPECT_NEAR(viscosity(273.15, kGas), 1.716e-5, 1e-18);
  EXPECT_NEAR(viscosity(300.0, kGas) / 1.716e-5, std::pow(300.0 / 273.15, 1.5) * (273.15 + 110.4) / 410.4, 1e-12);
}

TEST(FvFlux, ConsistentWithThePhysicalFlux) {
  const Vector3 n = Vector3(0.3, -0.8, 0.52).normalized();
  for (double vg : {0.0, 37.0}) {
    for (const Primitive& w :
         {prim(1.2, 100.0, 20.0, -5.0, 1e5), prim(0.5, -400.0, 50.0, 0.0, 3e4), prim(1.0, 700.0, 0.0, 0.0, 1e5)}) {
      const State exact = euler_flux(w, n, vg, kGas);
      for (FluxScheme s : kSchemes) {
        const State f = convective_flux(s, w, w, n, vg, kGas, {});
        EXPECT_LT(max_diff(f, exact), 1e-9 * exact.cwiseAbs().maxCoeff()) << to_string(s) << " vg " << vg;
      }
    }
  }
}

TEST(FvFlux, ConservativeUnderReversal) {
  // F(L, R, n) = -F(R, L, -n): what leaves one cell enters the other.
  const Vector3 n = Vector3(1.0, 2.0, -0.5).normalized();
  const Primitive l = prim(1.1, 50.0, -20.0, 3.0, 1.1e5), r = prim(0.8, -30.0, 10.0, 0.0, 0.7e5);
  for (FluxScheme s : kSchemes) {
    const State a = convective_flux(s, l, r, n, 5.0, kGas, {});
    const State b = convective_flux(s, r, l, -n, -5.0, kGas, {});
    EXPECT_LT(max_diff(a, -b), 1e-9 * a.cwiseAbs().maxCoeff()) << to_string(s);
  }
}

TEST(FvFlux, SupersonicFlowIsFullyUpwind) {
  const Vector3 n = Vector3::UnitX();
  const Primitive l = prim(1.0, 900.0, 10.0, 0.0, 1e5), r = prim(0.7, 850.0, -5.0, 0.0, 0.8e5);
  for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up}) {
    const State f = convective_flux(s, l, r, n, 0.0, kGas, {});
    const State upwind = euler_flux(l, n, 0.0, kGas);
    EXPECT_LT(max_diff(f, upwind), 1e-9 * upwind.cwiseAbs().maxCoeff()) << to_string(s);
  }
}

TEST(FvFlux, MirrorStateGivesPurePressureFlux) {
  // A wall (mirror ghost): no mass or energy through the face, only pressure on the momentum.
  const Vector3 n = Vector3(0.6, 0.8, 0.0);
  const Primitive l = prim(1.2, 40.0, 30.0, 0.0, 1e5);
  const double vn = 40.0 * 0.6 + 30.0 * 0.8;
  const Primitive r = prim(1.2, 40.0 - 2 * vn * 0.6, 30.0 - 2 * vn * 0.8, 0.0, 1e5);
  for (FluxScheme s : kSchemes) {
    const State f = convective_flux(s, l, r, n, 0.0, kGas, {});
    EXPECT_NEAR(f[0], 0.0, 1e-9) << to_string(s);
    EXPECT_NEAR(f[4], 0.0, 1e-4) << to_string(s);
    // Momentum along the normal only.
    EXPECT_NEAR(f[1] * 0.8 - f[2] * 0.6, 0.0, 1e-7) << to_string(s);
    EXPECT_GT(f[1] * 0.6 + f[2] * 0.8, 1e5) << to_string(s);  // p plus the stagnation of the normal flow
  }
}

TEST(FvFlux, ResolvesAStationaryContact) {
  // Roe (without the linear-wave entropy fix), HLLC and AUSM+-up keep a contact at rest exact.
  const Vector3 n = Vector3::UnitY();
  const Primitive l = prim(1.0, 0.0, 0.0, 0.0, 1e5), r = prim(0.125, 0.0, 0.0, 0.0, 1e5);
  FluxOptions exact_contacts;
  exact_contacts.entropy_fix_linear = 0.0;
  for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::ausm_up}) {
    const State f = convective_flux(s, l, r, n, 0.0, kGas, exact_contacts);
    EXPECT_NEAR(f[0], 0.0, 1e-10) << to_string(s);
    EXPECT_NEAR(f[2], 1e5, 1e-6) << to_string(s);
  }
}

TEST(FvFlux, AleFluxIsTheFluxOfTheMovingFrame) {
  // F_ale(U) = F(U) - grid_speed * U for the physical flux.
  const Vector3 n = Vector3(0.0, 0.6, 0.8);
  const Primitive w = prim(1.3, 10.0, 80.0, -20.0, 0.9e5);
  const State d = euler_flux(w, n, 25.0, kGas) - (euler_flux(w, n, 0.0, kGas) - 25.0 * to_conservative(w, kGas));
  EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-8);
}

TEST(FvFlux, ViscousFluxOfACouetteFlow) {
  // u = (y, 0, 0): tau_xy = mu; through a face with area (0, 2, 0): x momentum 2 mu, energy u tau.S.
  Matrix3 grad_u = Matrix3::Zero();
  grad_u(0, 1) = 1.0;
  const State f = viscous_flux(Vector3(3.0, 0, 0), grad_u, Vector3(0, 5.0, 0), 0.1, 0.2, Vector3(0, 2.0, 0));
  EXPECT_NEAR(f[0], 0.0, 1e-15);
  EXPECT_NEAR(f[1], 0.2, 1e-15);
  EXPECT_NEAR(f[2], 0.0, 1e-15);
  EXPECT_NEAR(f[4], 3.0 * 0.2 + 0.2 * 5.0 * 2.0, 1e-14);
}

TEST(FvFlux, ExactRiemannSolverOnSod) {
  // Toro, Table 4.2, test 1: p* = 0.30313, u* = 0.92745.
  const Riemann1D star = riemann_star({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(star.p, 0.30313, 1e-5);
  EXPECT_NEAR(star.u, 0.92745, 1e-5);
  const Riemann1D far_left = exact_riemann({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, -5.0);
  EXPECT_DOUBLE_EQ(far_left.rho, 1.0);
  const Riemann1D behind = exact_riemann({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 1.5);  // between contact and shock
  EXPECT_NEAR(behind.rho, 0.26557, 1e-5);
}
