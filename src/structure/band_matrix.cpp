// Banded LU without pivoting, with a dense partial-pivoting fallback.
#include "structure/band_matrix.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::structure {

BandMatrix::BandMatrix(int n, int half_bandwidth)
    : n_(n),
      b_(half_bandwidth),
      data_(static_cast<std::size_t>(n) * static_cast<std::size_t>(2 * half_bandwidth + 1)) {}

void BandMatrix::set_zero() {
  std::fill(data_.begin(), data_.end(), 0.0);
}

Vector BandMatrix::multiply(const Vector& x) const {
  Vector y = Vector::Zero(n_);
  for (int i = 0; i < n_; ++i) {
    for (int j = std::max(0, i - b_); j <= std::min(n_ - 1, i + b_); ++j) y[i] += (*this)(i, j) * x[j];
  }
  return y;
}

Vector BandMatrix::solve(const Vector& rhs) {
  double largest = 0.0;
  for (int i = 0; i < n_; ++i) largest = std::max(largest, std::abs((*this)(i, i)));
  BFSI_REQUIRE(largest > 0.0, core::RuntimeError("strip: the Newton matrix is zero"));
  const std::vector<double> original = data_;
  bool stable = true;
  for (int k = 0; k < n_ && stable; ++k) {
    const double pivot = data_[index(k, k)];
    if (std::abs(pivot) < 1e-12 * largest) {
      stable = false;
      break;
    }
    const int last = std::min(n_ - 1, k + b_);
    for (int i = k + 1; i <= last; ++i) {
      const double l = data_[index(i, k)] / pivot;
      data_[index(i, k)] = l;
      if (l == 0.0) continue;
      for (int j = k + 1; j <= last; ++j) data_[index(i, j)] -= l * data_[index(k, j)];
    }
  }
  if (stable) {
    Vector x = rhs;
    for (int i = 0; i < n_; ++i) {
      for (int j = std::max(0, i - b_); j < i; ++j) x[i] -= data_[index(i, j)] * x[j];
    }
    for (int i = n_ - 1; i >= 0; --i) {
      for (int j = i + 1; j <= std::min(n_ - 1, i + b_); ++j) x[i] -= data_[index(i, j)] * x[j];
      x[i] /= data_[index(i, i)];
    }
    return x;
  }
  data_ = original;
  Matrix dense = Matrix::Zero(n_, n_);
  for (int i = 0; i < n_; ++i) {
    for (int j = std::max(0, i - b_); j <= std::min(n_ - 1, i + b_); ++j) dense(i, j) = (*this)(i, j);
  }
  Eigen::PartialPivLU<Matrix> lu(dense);
  const Vector x = lu.solve(rhs);
  BFSI_REQUIRE(x.allFinite() && (dense * x - rhs).norm() <= 1e-6 * (rhs.norm() + largest * x.norm()),
               core::RuntimeError("strip: the Newton matrix is singular (buckled or unstable state?)"));
  return x;
}

}  // namespace bfsi::structure
