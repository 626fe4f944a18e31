// Least-squares gradients and slope limiters.
#include "fluid/fv/gradients.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace bfsi::fluid::fv {

LeastSquaresGradients::LeastSquaresGradients(const mesh::Mesh& mesh, const BoundaryTable& boundaries,
                                             bool skip_slip_ghost)
    : mesh_(mesh) {
  const auto n = static_cast<std::size_t>(mesh_.n_cells());
  inverse_.assign(n, Matrix3::Identity());
  skip_slip_.assign(n, 0);
  for (Index c = 0; c < mesh_.n_cells(); ++c) {
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    auto normal_matrix = [&](bool skip) {
      Matrix3 m = Matrix3::Zero();
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const Index f = faces[k];
        const Index other = signs[k] > 0 ? mesh_.neighbour(f) : mesh_.owner(f);
        if (other < 0 && skip && boundaries.type(f) == BoundaryType::slip_wall) continue;
        const Vector3 d = (other >= 0 ? mesh_.cell_centre(other) : boundaries.ghost_point(f)) - mesh_.cell_centre(c);
        m += d * d.transpose() / d.squaredNorm();
      }
      if (mesh_.dim() == 2) {
        m.row(2).setZero();
        m.col(2).setZero();
        m(2, 2) = 1.0;
      }
      return m;
    };
    Matrix3 m = normal_matrix(true);
    // Well conditioned without the wall: smallest eigenvalue not tiny against the largest.
    const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(m);
    if (skip_slip_ghost && eigen.eigenvalues().minCoeff() > 0.05 * eigen.eigenvalues().maxCoeff()) {
      skip_slip_[static_cast<std::size_t>(c)] = 1;
    } else {
      m = normal_matrix(false);
    }
    inverse_[static_cast<std::size_t>(c)] = m.inverse();
  }
}

bool LeastSquaresGradients::skips(Index c, Index f, const BoundaryTable& boundaries) const {
  return skip_slip_[static_cast<std::size_t>(c)] && boundaries.type(f) == BoundaryType::slip_wall;
}

SlopeLimiters::SlopeLimiters(const mesh::Mesh& mesh, Limiter limiter, double venkatakrishnan_k, double reference_length,
                             const Primitive& scale)
    : mesh_(mesh), limiter_(limiter), scale_(scale) {
  eps2_scale_.resize(static_cast<std::size_t>(mesh_.n_cells()));
  for (Index c = 0; c < mesh_.n_cells(); ++c) {
    const double h = std::pow(mesh_.cell_volume(c), 1.0 / mesh_.dim()) / reference_length;
    eps2_scale_[static_cast<std::size_t>(c)] = std::pow(venkatakrishnan_k * h, 3.0);
  }
}
void LeastSquaresGradients::compute(const PrimitiveValues& w, const BoundaryTable& boundaries, double t,
                                    const FaceSpeeds& grid_speed, GradientField& out, int threads) const {
  const Index n = mesh_.n_cells();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index c = 0; c < n; ++c) {
    const Primitive wc = w.flow(c);
    Eigen::Matrix<double, kNumVars, 3> b = Eigen::Matrix<double, kNumVars, 3>::Zero();
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      const Index other = signs[k] > 0 ? mesh_.neighbour(f) : mesh_.owner(f);
      Vector3 d;
      Primitive dw;
      if (other >= 0) {
        d = mesh_.cell_centre(other) - mesh_.cell_centre(c);
        dw = w.flow(other) - wc;
      } else {
        if (skips(c, f, boundaries)) continue;
        d = boundaries.ghost_point(f) - mesh_.cell_centre(c);
        dw = boundaries.ghost(f, wc, t, grid_speed(f)) - wc;
      }
      b += dw * d.transpose() / d.squaredNorm();
    }
    const Eigen::Matrix<double, kNumVars, 3> g = b * inverse_[static_cast<std::size_t>(c)];
    for (int k = 0; k < kNumVars; ++k) {
      for (int j = 0; j < 3; ++j) out(k, j, c) = g(k, j);
    }
  }
}

void SlopeLimiters::compute(const PrimitiveValues& w, const GradientField& grad, const BoundaryTable& boundaries,
                            double t, const FaceSpeeds& grid_speed, PrimitiveValues& phi, int threads) const {
  const Index n = mesh_.n_cells();
  if (limiter_ == Limiter::none) {
    std::fill(phi.data().begin(), phi.data().end(), 1.0);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index c = 0; c < n; ++c) {
    const Primitive wc = w.flow(c);
    Primitive wmax = wc, wmin = wc;
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      const Index other = signs[k] > 0 ? mesh_.neighbour(f) : mesh_.owner(f);
      const Primitive wo = other >= 0 ? Primitive(w.flow(other)) : boundaries.ghost(f, wc, t, grid_speed(f));
      wmax = wmax.cwiseMax(wo);
      wmin = wmin.cwiseMin(wo);
    }
    for (int v = 0; v < kNumVars; ++v) {
      const Vector3 g = grad.of(v, c);
      const double eps2 = eps2_scale_[static_cast<std::size_t>(c)] * scale_[v] * scale_[v];
      const double dmax = wmax[v] - wc[v], dmin = wmin[v] - wc[v];
      double value = 1.0;
      for (Index f : faces) {
        const double delta = g.dot(mesh_.face_centre(f) - mesh_.cell_centre(c));
        value = std::min(value, limiter_ == Limiter::barth_jespersen ? barth_jespersen(delta, dmax, dmin)
                                                                     : venkatakrishnan(delta, dmax, dmin, eps2));
      }
      phi(v, c) = std::max(value, 0.0);
    }
  }
}

}  // namespace bfsi::fluid::fv
