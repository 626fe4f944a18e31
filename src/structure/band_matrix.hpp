// A square banded matrix with an in-place LU solve: the Newton systems of the nonlinear strip
// (three dofs per node, half bandwidth 5) in O(n b^2).
#pragma once

#include <vector>

#include "core/types.hpp"

namespace bfsi::structure {

class BandMatrix {
 public:
  BandMatrix(int n, int half_bandwidth);

  int size() const { return n_; }
  int half_bandwidth() const { return b_; }
  void set_zero();
  /// Adds to entry (i, j); |i - j| must not exceed the half bandwidth.
  void add(int i, int j, double value) { data_[index(i, j)] += value; }
  double operator()(int i, int j) const { return data_[index(i, j)]; }
  /// y = A x.
  Vector multiply(const Vector& x) const;
  /// Solves A x = rhs: banded LU without pivoting, or a dense LU with partial pivoting when a pivot
  /// is tiny. Destroys the matrix. Throws core::RuntimeError if A is singular.
  Vector solve(const Vector& rhs);

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(2 * b_ + 1) + static_cast<std::size_t>(j - i + b_);
  }
  int n_, b_;
  std::vector<double> data_;
};

}  // namespace bfsi::structure
