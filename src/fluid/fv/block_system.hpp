// Sparse linear systems of 5x5 blocks on the cell graph: block ILU(0) and restarted GMRES.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <span>
#include <vector>

#include "fluid/fv/gas.hpp"

namespace bfsi::fluid::fv {

using Block = Eigen::Matrix<double, kNumVars, kNumVars>;
/// A stored block: the matrix and its factors keep single precision (the operator is a first-order
/// approximation, the factors a preconditioner) and are computed with in double.
using StoredBlock = Eigen::Matrix<float, kNumVars, kNumVars>;

/// Block-sparse matrix whose pattern is a cell and its face neighbours (block CSR, columns sorted).
class BlockSystem {
 public:
  BlockSystem() = default;
  /// `neighbours[i]` lists the cells coupled to cell i (without i itself).
  explicit BlockSystem(const std::vector<std::vector<int>>& neighbours);

  int n_rows() const { return static_cast<int>(row_start_.size()) - 1; }
  void set_zero();
  /// The block (i, j); j must be i or one of its neighbours.
  StoredBlock& block(int i, int j);
  StoredBlock& diagonal(int i) { return blocks_[static_cast<std::size_t>(diag_[static_cast<std::size_t>(i)])]; }

  /// Splits the rows into parts, `part_of_row[i]` in 0..n_parts-1, one part per OpenMP thread:
  /// factorize() and precondition() then work on the diagonal block of each part alone, its rows in
  /// increasing order (block Jacobi over the parts; the couplings between parts are dropped in the
  /// preconditioner only). The result depends on the parts but not on timing; one part (the default)
  /// is the ILU(0) of the whole matrix.
  void set_parts(std::vector<int> part_of_row);
  int n_parts() const { return static_cast<int>(part_rows_.size()); }

  /// y = A x (vectors of n_rows * 5, cell-major).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// Incomplete block LU factorisation with the pattern of A (ILU(0)) of each part, kept apart from A.
  void factorize();
  /// Applies the ILU(0) preconditioner: x = (LU)^-1 b.
  void precondition(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  /// Restarted, right-preconditioned GMRES from x = 0. Stops at |r| <= tolerance |b| or after
  /// max_iterations; returns the iterations done. Call factorize() first. The preconditioner and
  /// multiply() run on n_parts() threads, the vector operations on one (few parallel regions: on a
  /// machine shared with other jobs every region's barrier waits for a descheduled thread).
  int gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int max_iterations, int restart);

  /// y = A x of some other operator (a matrix-free Jacobian).
  using Operator = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;
  /// The same GMRES on the operator `apply`, right-preconditioned with this matrix's ILU(0).
  int gmres(const Operator& apply, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int max_iterations,
            int restart);

 private:
  void factorize_part(int p);
  void solve_part(int p, Eigen::VectorXd& x) const;

  std::vector<int> row_start_, column_, diag_;
  std::vector<int> part_;                    ///< part of each row
  std::vector<std::vector<int>> part_rows_;  ///< rows of each part, increasing
  std::vector<StoredBlock> blocks_;
  std::vector<StoredBlock> lu_;                       ///< L and U off the diagonal, U_ii^-1 on it
  std::vector<Eigen::VectorXd> basis_;                ///< GMRES workspace
  Eigen::VectorXd residual_, work_, preconditioned_;  ///< GMRES workspace
};

}  // namespace bfsi::fluid::fv
