// Sparse linear systems of 5x5 blocks on the cell graph: block ILU(0) and restarted GMRES.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <span>
#include <vector>

#include "fluid/fv/gas.hpp"

namespace bfsi::fluid::fv {

using Block = Eigen::Matrix<double, kNumVars, kNumVars>;

/// Block-sparse matrix whose pattern is a cell and its face neighbours (block CSR, columns sorted).
class BlockSystem {
public:
  BlockSystem() = default;
  /// `neighbours[i]` lists the cells coupled to cell i (without i itself).
  explicit BlockSystem(const std::vector<std::vector<int>>& neighbours);

  int n_rows() const { return static_cast<int>(row_start_.size()) - 1; }
  void set_zero();
  /// The block (i, j); j must be i or one of its neighbours.
  Block& block(int i, int j);
  Block& diagonal(int i) { return blocks_[static_cast<std::size_t>(diag_[static_cast<std::size_t>(i)])]; }

  /// y = A x (vectors of n_rows * 5, cell-major).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// Incomplete block LU factorisation with the pattern of A (ILU(0)), kept apart from A.
  void factorize();
  /// Applies the ILU(0) preconditioner: x = (LU)^-1 b.
  void precondition(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  /// Restarted, right-preconditioned GMRES from x = 0. Stops at |r| <= tolerance |b| or after
  /// max_iterations; returns the iterations done. Call factorize() first.
  int gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int max_iterations, int restart) const;

  /// y = A x of some other operator (a matrix-free Jacobian).
  using Operator = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;
  /// The same GMRES on the operator `apply`, right-preconditioned with this matrix's ILU(0).
  int gmres(const Operator& apply, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int max_iterations,
            int restart) const;

private:
  std::vector<int> row_start_, column_, diag_;
  std::vector<Block> blocks_, lu_;
  std::vector<Block> inverse_diag_;
  // GMRES work space, kept between solves.
  mutable std::vector<Eigen::VectorXd> krylov_basis_, preconditioned_basis_;
  mutable Eigen::VectorXd residual_, product_;
};

}  // namespace bfsi::fluid::fv
