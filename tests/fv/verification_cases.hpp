// Shared set-ups of the fv verification tests: the isentropic vortex and error norms.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fluid/fv/solver.hpp"
#include "mesh/gmsh_io.hpp"

namespace bfsi::fvtest {

using fluid::fv::Primitive;

/// Isentropic vortex of strength beta in a uniform stream (1, 0) of unit density and pressure
/// (gas constant 1, so T = p / rho), centred at (x0 + t, 0) at time t (Shu 1998).
struct IsentropicVortex {
  double beta = 5.0;
  double gamma = 1.4;
  double x0 = 0.0;
  Vector3 stream = Vector3(1.0, 0.0, 0.0);

  Primitive operator()(const Vector3& x, double t) const {
    const double dx = x.x() - x0 - stream.x() * t, dy = x.y() - stream.y() * t;
    const double r2 = dx * dx + dy * dy;
    const double e = std::exp(0.5 * (1.0 - r2));
    const double du = -beta / (2.0 * std::numbers::pi) * dy * e;
    const double dv = beta / (2.0 * std::numbers::pi) * dx * e;
    const double temp = 1.0 - (gamma - 1.0) * beta * beta / (8.0 * gamma * std::numbers::pi * std::numbers::pi) * e * e;
    const double rho = std::pow(temp, 1.0 / (gamma - 1.0));
    Primitive w;
    w << rho, stream.x() + du, stream.y() + dv, 0.0, rho * temp;
    return w;
  }
};

/// Dimensionless gas: gamma 1.4, R = 1.
inline fluid::fv::IdealGas unit_gas() {
  fluid::fv::IdealGas gas;
  gas.gas_constant = 1.0;
  return gas;
}

/// Volume-weighted L2 norm of the density error against a reference field at the cell centres.
template <class Exact>
double density_l2_error(const fluid::fv::Solver& solver, const Exact& exact, double t) {
  const auto& m = solver.mesh();
  double sum = 0.0, volume = 0.0;
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double e = solver.primitive(c)[0] - exact(m.cell_centre(c), t)[0];
    sum += m.cell_volume(c) * e * e;
    volume += m.cell_volume(c);
  }
  return std::sqrt(sum / volume);
}

/// Observed orders between successive (h, error) pairs.
inline std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& error) {
  std::vector<double> p;
  for (std::size_t i = 1; i < h.size(); ++i) p.push_back(std::log(error[i - 1] / error[i]) / std::log(h[i - 1] / h[i]));
  return p;
}

}  // namespace bfsi::fvtest
