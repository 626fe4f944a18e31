// Block-sparse systems: ILU(0) and GMRES (Saad, Iterative Methods for Sparse Linear Systems, 6.5 and 10.3).
#include "fluid/fv/block_system.hpp"

#include <fmt/format.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

BlockSystem::BlockSystem(const std::vector<std::vector<int>>& neighbours) {
  row_start_.assign(1, 0);
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    std::vector<int> cols = neighbours[i];
    cols.push_back(static_cast<int>(i));
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    for (int c : cols) {
      if (c == static_cast<int>(i)) diag_.push_back(static_cast<int>(column_.size()));
      column_.push_back(c);
    }
    row_start_.push_back(static_cast<int>(column_.size()));
  }
  blocks_.assign(column_.size(), StoredBlock::Zero());
  set_parts(std::vector<int>(neighbours.size(), 0));
}

void BlockSystem::set_zero() {
  std::fill(blocks_.begin(), blocks_.end(), StoredBlock::Zero());
}

StoredBlock& BlockSystem::block(int i, int j) {
  const auto first = column_.begin() + row_start_[static_cast<std::size_t>(i)];
  const auto last = column_.begin() + row_start_[static_cast<std::size_t>(i) + 1];
  const auto it = std::lower_bound(first, last, j);
  BFSI_REQUIRE(it != last && *it == j, core::LogicError(fmt::format("block ({}, {}) is not in the pattern", i, j)));
  return blocks_[static_cast<std::size_t>(it - column_.begin())];
}

void BlockSystem::set_parts(std::vector<int> part_of_row) {
  BFSI_REQUIRE(static_cast<int>(part_of_row.size()) == n_rows(), core::LogicError("set_parts: one part per row"));
  part_ = std::move(part_of_row);
  part_rows_.assign(part_.empty() ? 1 : static_cast<std::size_t>(*std::max_element(part_.begin(), part_.end()) + 1),
                    {});
  for (int i = 0; i < n_rows(); ++i) part_rows_[static_cast<std::size_t>(part_[i])].push_back(i);
}

void BlockSystem::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const int n = n_rows();
  y.resize(x.size());
#pragma omp parallel for num_threads(n_parts()) schedule(static)
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, kNumVars, 1> sum = Eigen::Matrix<double, kNumVars, 1>::Zero();
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      sum.noalias() += blocks_[k].cast<double>() * x.segment<kNumVars>(kNumVars * column_[k]);
    }
    y.segment<kNumVars>(kNumVars * i) = sum;
  }
}

void BlockSystem::factorize() {
  lu_.resize(blocks_.size());
  const int parts = n_parts();
#pragma omp parallel for num_threads(parts) schedule(static, 1)
  for (int p = 0; p < parts; ++p) factorize_part(p);
}

void BlockSystem::factorize_part(int p) {
  std::vector<Block> row;  // row i of the factors, in double until it is stored
  for (int i : part_rows_[p]) {
    const int first = row_start_[i], last = row_start_[i + 1];
    row.resize(static_cast<std::size_t>(last - first));
    for (int kk = first; kk < last; ++kk) row[kk - first] = blocks_[kk].cast<double>();
    for (int kk = first; kk < last; ++kk) {
      const int k = column_[kk];
      if (k >= i) break;
      if (part_[k] != p) continue;  // another part's column: dropped
      // L_ik = A_ik U_kk^-1; then A_ij -= L_ik U_kj for the j > k of row i that row k also has.
      const Block lik = row[kk - first] * lu_[diag_[k]].cast<double>();
      row[kk - first] = lik;
      int kj = diag_[k] + 1;
      const int kend = row_start_[k + 1];
      for (int jj = kk + 1; jj < last && kj < kend; ++jj) {
        const int j = column_[jj];
        while (kj < kend && column_[kj] < j) ++kj;
        if (kj < kend && column_[kj] == j && part_[j] == p) row[jj - first].noalias() -= lik * lu_[kj].cast<double>();
      }
    }
    row[diag_[i] - first] = row[diag_[i] - first].inverse().eval();
    for (int kk = first; kk < last; ++kk) lu_[kk] = row[kk - first].cast<float>();
  }
}

void BlockSystem::precondition(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  x = b;
  const int parts = n_parts();
#pragma omp parallel for num_threads(parts) schedule(static, 1)
  for (int p = 0; p < parts; ++p) solve_part(p, x);
}

void BlockSystem::solve_part(int p, Eigen::VectorXd& x) const {
  const std::vector<int>& rows = part_rows_[p];
  for (int i : rows) {  // L y = b, L unit lower triangular
    Eigen::Matrix<double, kNumVars, 1> sum = x.segment<kNumVars>(kNumVars * i);
    for (int k = row_start_[i]; k < diag_[i]; ++k) {
      const int j = column_[k];
      if (part_[j] == p) sum.noalias() -= lu_[k].cast<double>() * x.segment<kNumVars>(kNumVars * j);
    }
    x.segment<kNumVars>(kNumVars * i) = sum;
  }
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {  // U x = y
    const int i = *it;
    Eigen::Matrix<double, kNumVars, 1> sum = x.segment<kNumVars>(kNumVars * i);
    for (int k = diag_[i] + 1; k < row_start_[i + 1]; ++k) {
      const int j = column_[k];
      if (part_[j] == p) sum.noalias() -= lu_[k].cast<double>() * x.segment<kNumVars>(kNumVars * j);
    }
    x.segment<kNumVars>(kNumVars * i) = lu_[diag_[i]].cast<double>() * sum;
  }
}

int BlockSystem::gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int max_iterations,
                       int restart) {
  return gmres([this](const Eigen::VectorXd& in, Eigen::VectorXd& out) { multiply(in, out); }, b, x, tolerance,
               max_iterations, restart);
}

int BlockSystem::gmres(const Operator& apply, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                       int max_iterations, int restart) {
  const Eigen::Index size = b.size();
  x = Eigen::VectorXd::Zero(size);
  const double b_norm = std::sqrt(b.dot(b));
  if (b_norm == 0.0) return 0;
  const int m = std::max(1, restart);
  // Right preconditioning with a fixed M: x = x0 + M^-1 V y (Saad, algorithm 9.5), so only the m + 1
  // basis vectors are stored. The workspace is kept between calls.
  std::vector<Eigen::VectorXd>& v = basis_;
  v.resize(static_cast<std::size_t>(m) + 1);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs(m), sn(m), g(m + 1);
  Eigen::VectorXd &r = residual_, &w = work_, &z = preconditioned_;
  int total = 0;
  while (total < max_iterations) {
    apply(x, r);
    r = b - r;
    const double beta = std::sqrt(r.dot(r));
    if (beta <= tolerance * b_norm) break;
    v[0] = r / beta;
    g.setZero();
    g[0] = beta;
    h.setZero();
    int j = 0;
    for (; j < m && total < max_iterations; ++j, ++total) {
      precondition(v[static_cast<std::size_t>(j)], z);
      apply(z, w);
      for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
        h(i, j) = w.dot(v[static_cast<std::size_t>(i)]);
        w -= h(i, j) * v[static_cast<std::size_t>(i)];
      }
      h(j + 1, j) = std::sqrt(w.dot(w));
      BFSI_REQUIRE(std::isfinite(h(j + 1, j)),
                   core::RuntimeError("GMRES: the linear system has non-finite entries (the Jacobian of a diverging "
                                      "solution); lower the CFL number or start at first order"));
      if (h(j + 1, j) > 0.0) v[static_cast<std::size_t>(j) + 1] = w / h(j + 1, j);
      for (int i = 0; i < j; ++i) {  // Givens rotations
        const double t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
        h(i + 1, j) = -sn[i] * h(i, j) + cs[i] * h(i + 1, j);
        h(i, j) = t;
      }
      const double denom = std::hypot(h(j, j), h(j + 1, j));
      cs[j] = denom > 0.0 ? h(j, j) / denom : 1.0;
      sn[j] = denom > 0.0 ? h(j + 1, j) / denom : 0.0;
      h(j, j) = denom;
      h(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      if (std::abs(g[j + 1]) <= tolerance * b_norm || h(j, j) == 0.0) {
        ++j;
        ++total;
        break;
      }
    }
    // x += M^-1 V y with H y = g (upper triangular).
    Eigen::VectorXd y = Eigen::VectorXd::Zero(j);
    for (int i = j - 1; i >= 0; --i) {
      double s = g[i];
      for (int k = i + 1; k < j; ++k) s -= h(i, k) * y[k];
      y[i] = h(i, i) != 0.0 ? s / h(i, i) : 0.0;
    }
    w.setZero();
    for (int i = 0; i < j; ++i) w += y[i] * v[static_cast<std::size_t>(i)];
    precondition(w, z);
    x += z;
    if (std::abs(g[j]) <= tolerance * b_norm) break;
  }
  return total;
}

}  // namespace bfsi::fluid::fv
