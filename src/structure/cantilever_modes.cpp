// Clamped-free modes: analytic (uniform strip) and Hermite-cubic finite elements (varying section).
#include "structure/cantilever_modes.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "structure/quadrature.hpp"

namespace bfsi::structure {

double cantilever_beta_l(int i) {
  BFSI_REQUIRE(i >= 1, core::LogicError(fmt::format("cantilever_beta_l: mode {}", i)));
  // f(x) = cos x cosh x + 1 = 0; divided by cosh x for large x: g(x) = cos x + 1/cosh x. The roots
  // approach (2i - 1) pi / 2.
  double x = i == 1 ? 1.8751 : i == 2 ? 4.6941 : (2.0 * i - 1.0) * std::numbers::pi / 2.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double sech = 1.0 / std::cosh(x);
    const double g = std::cos(x) + sech;
    const double dg = -std::sin(x) - sech * std::tanh(x);
    const double step = g / dg;
    x -= step;
    if (std::abs(step) < 1e-15 * x) break;
  }
  return x;
}

double cantilever_omega(int i, double length, double EI, double rhoA) {
  const double bl = cantilever_beta_l(i);
  return bl * bl * std::sqrt(EI / (rhoA * length * length * length * length));
}

double cantilever_shape(int i, double length, double s) {
  const double bl = cantilever_beta_l(i);
  const double b = bl / length;
  const double bs = b * s;
  // sigma = (cosh bL + cos bL) / (sinh bL + sin bL); 1 - sigma = (sin bL - cos bL - e^-bL) / (sinh bL + sin bL).
  const double e = std::exp(-bl);
  const double denominator_scaled = 1.0 - e * e + 2.0 * std::sin(bl) * e;  // 2 e^-bL (sinh bL + sin bL)
  const double one_minus_sigma_scaled = std::sin(bl) - std::cos(bl) - e;   // (1 - sigma) (sinh bL + sin bL)
  const double sigma = 1.0 - 2.0 * e * one_minus_sigma_scaled / denominator_scaled;
  // cosh bs - sigma sinh bs = [e^bs (1 - sigma) + e^-bs (1 + sigma)] / 2, with
  // e^bs (1 - sigma) = 2 e^{b(s-L)} (1 - sigma)(sinh bL + sin bL) / denominator_scaled.
  const double growing = 2.0 * std::exp(b * (s - length)) * one_minus_sigma_scaled / denominator_scaled;
  const double decaying = std::exp(-bs) * (1.0 + sigma);
  return 0.5 * (growing + decaying) - std::cos(bs) + sigma * std::sin(bs);
}

namespace {

// Fills every integral of a ModeSet from raw (unnormalised) mode values, normalising each mode to
// unit modal mass with a positive tip value.
ModeSet build_mode_set(std::string source, const StripConfig& config, Vector omega, std::function<Vector(double)> raw,
                       int gauss_points) {
  ModeSet set;
  set.source = std::move(source);
  set.length = config.length;
  set.stations = config.stations();
  set.omega = std::move(omega);
  const int n_modes = static_cast<int>(set.omega.size());
  const int n_stations = set.n_stations();
  const GaussRule rule = gauss_legendre(gauss_points);

  // Pass 1: modal masses. Pass 2: the integrals of the normalised modes.
  Vector modal_mass = Vector::Zero(n_modes);
  for (int j = 0; j + 1 < n_stations; ++j) {
    const double a = set.stations[static_cast<std::size_t>(j)], b = set.stations[static_cast<std::size_t>(j) + 1];
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double s = 0.5 * (a + b) + 0.5 * (b - a) * rule.points[q];
      const double w = 0.5 * (b - a) * rule.weights[q];
      modal_mass += w * config.rhoA(s) * raw(s).array().square().matrix();
    }
  }
  const Vector raw_tip = raw(config.length);
  Vector scale(n_modes);
  for (int i = 0; i < n_modes; ++i) {
    BFSI_REQUIRE(modal_mass[i] > 0.0, core::RuntimeError(fmt::format("strip mode {} has zero modal mass", i + 1)));
    scale[i] = (raw_tip[i] < 0.0 ? -1.0 : 1.0) / std::sqrt(modal_mass[i]);
  }
  set.evaluate = [raw, scale](double s) -> Vector { return raw(s).cwiseProduct(scale); };

  set.tip_shape = raw_tip.cwiseProduct(scale);
  set.shape.resize(n_stations, n_modes);
  for (int j = 0; j < n_stations; ++j) set.shape.row(j) = set.evaluate(set.stations[static_cast<std::size_t>(j)]);
  set.load = Matrix::Zero(n_modes, n_stations);
  set.participation = Vector::Zero(n_modes);
  set.rotation_participation = Vector::Zero(n_modes);
  for (int j = 0; j + 1 < n_stations; ++j) {
    const double a = set.stations[static_cast<std::size_t>(j)], b = set.stations[static_cast<std::size_t>(j) + 1];
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double s = 0.5 * (a + b) + 0.5 * (b - a) * rule.points[q];
      const double w = 0.5 * (b - a) * rule.weights[q];
      const Vector modes = set.evaluate(s);
      const double rho = config.rhoA(s);
      const double na = (b - s) / (b - a);
      set.load.col(j) += w * na * modes;
      set.load.col(j + 1) += w * (1.0 - na) * modes;
      set.participation += w * rho * modes;
      set.rotation_participation += w * rho * s * modes;
      set.mass += w * rho;
      set.first_moment += w * rho * s;
      set.second_moment += w * rho * s * s;
    }
  }
  return set;
}

}  // namespace

ModeSet analytic_modes(const StripConfig& config) {
  config.validate();
  BFSI_REQUIRE(config.uniform(), core::InputError("analytic strip modes need a uniform strip (tip ratios 1); use "
                                                  "strip.model = \"fe_modal\""));
  const int n_modes = config.n_modes;
  const double EI = config.bending_stiffness, rhoA = config.mass_per_length, L = config.length;
  Vector omega(n_modes);
  for (int i = 0; i < n_modes; ++i) omega[i] = cantilever_omega(i + 1, L, EI, rhoA);
  auto raw = [n_modes, L](double s) {
    Vector values(n_modes);
    for (int i = 0; i < n_modes; ++i) values[i] = cantilever_shape(i + 1, L, s);
    return values;
  };
  // Enough points per segment for the shortest wave: about 3 per radian of beta s, at least 8.
  const double bh = cantilever_beta_l(n_modes) / config.n_segments;
  const int points = std::clamp(8 + static_cast<int>(std::ceil(3.0 * bh)), 8, 60);
  return build_mode_set("analytic", config, std::move(omega), raw, points);
}

ModeSet fe_modes(const StripConfig& config) {
  config.validate();
  const int n_elements = config.n_segments;
  BFSI_REQUIRE(config.n_modes <= 2 * n_elements,
               core::InputError(fmt::format("strip: {} FE modes need at least {} elements", config.n_modes,
                                            (config.n_modes + 1) / 2)));
  const int n_dofs = 2 * (n_elements + 1);
  const double h = config.length / n_elements;
  Matrix K = Matrix::Zero(n_dofs, n_dofs), M = Matrix::Zero(n_dofs, n_dofs);
  // EI(s) is a polynomial of degree <= 4 and rhoA(s) of degree <= 2: 6 points integrate K (degree 6)
  // and M (degree 8) exactly.
  const GaussRule rule = gauss_legendre(6);
  for (int e = 0; e < n_elements; ++e) {
    Eigen::Matrix4d ke = Eigen::Matrix4d::Zero(), me = Eigen::Matrix4d::Zero();
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double xi = 0.5 * (1.0 + rule.points[q]);
      const double w = 0.5 * h * rule.weights[q];
      const double s = (e + xi) * h;
      const Eigen::Vector4d N(1 - 3 * xi * xi + 2 * xi * xi * xi, h * (xi - 2 * xi * xi + xi * xi * xi),
                              3 * xi * xi - 2 * xi * xi * xi, h * (-xi * xi + xi * xi * xi));
      const Eigen::Vector4d B((-6 + 12 * xi) / (h * h), (-4 + 6 * xi) / h, (6 - 12 * xi) / (h * h), (-2 + 6 * xi) / h);
      ke += w * config.EI(s) * B * B.transpose();
      me += w * config.rhoA(s) * N * N.transpose();
    }
    K.block<4, 4>(2 * e, 2 * e) += ke;
    M.block<4, 4>(2 * e, 2 * e) += me;
  }
  const int n_free = n_dofs - 2;  // the root node is clamped
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(K.bottomRightCorner(n_free, n_free),
                                                          M.bottomRightCorner(n_free, n_free));
  BFSI_REQUIRE(solver.info() == Eigen::Success, core::RuntimeError("strip FE modes: the eigensolver failed"));
  const int n_modes = config.n_modes;
  Vector omega(n_modes);
  Matrix phi = Matrix::Zero(n_dofs, n_modes);
  for (int i = 0; i < n_modes; ++i) {
    omega[i] = std::sqrt(std::max(solver.eigenvalues()[i], 0.0));
    phi.col(i).tail(n_free) = solver.eigenvectors().col(i);
  }
  auto raw = [phi, h, n_elements](double s) {
    const int e = std::clamp(static_cast<int>(std::floor(s / h)), 0, n_elements - 1);
    const double xi = s / h - e;
    const Eigen::Vector4d N(1 - 3 * xi * xi + 2 * xi * xi * xi, h * (xi - 2 * xi * xi + xi * xi * xi),
                            3 * xi * xi - 2 * xi * xi * xi, h * (-xi * xi + xi * xi * xi));
    return Vector(phi.middleRows<4>(2 * e).transpose() * N);
  };
  return build_mode_set(fmt::format("fe-hermite ({} elements)", n_elements), config, std::move(omega), raw, 6);
}

ModeSet compute_modes(const StripConfig& config) {
  return config.model == StripModelKind::modal ? analytic_modes(config) : fe_modes(config);
}

}  // namespace bfsi::structure
