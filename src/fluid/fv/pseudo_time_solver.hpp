// Solvers of the implicit pseudo-time step (D + dR/dU) dU = rhs behind one interface: matrix-free
// LU-SGS, GMRES + block ILU(0) on the first-order Jacobian, and Jacobian-free Newton-Krylov.
#pragma once

#include <memory>
#include <vector>

#include "fluid/fv/block_system.hpp"
#include "fluid/fv/pseudo_time.hpp"
#include "fluid/fv/spatial_residual.hpp"

namespace bfsi::fluid::fv {

/// One implicit pseudo-time step: the state it starts from, the operator's diagonal D, and R(U).
struct ImplicitStep {
  const FlowState& state;
  double time = 0.0;
  int order = 2;
  const PseudoTimeOperator& pseudo_time;
  const BoundaryTable& boundaries;
  SpatialResidual& residual;  ///< Newton-Krylov differentiates it
  const Residual& r0;         ///< R(U) of `state`
};

/// The cells split into `parts` sets of nearly equal size by recursive coordinate bisection, one per
/// OpenMP thread of the LU-SGS sweeps and the block ILU(0). Depends on the mesh and `parts` only.
struct CellParts {
  CellParts(const mesh::Mesh& mesh, int parts);
  int n_parts() const { return static_cast<int>(cells.size()); }
  std::vector<int> part;                  ///< part of each cell
  std::vector<std::vector<Index>> cells;  ///< cells of each part, increasing
};

class PseudoTimeSolver {
 public:
  virtual ~PseudoTimeSolver() = default;
  /// Solves (D + dR/dU) du = rhs approximately; returns the linear iterations done.
  virtual int solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) = 0;
};

/// The solver named by Settings::linear_solver.
std::unique_ptr<PseudoTimeSolver> make_pseudo_time_solver(const mesh::Mesh& mesh, const Settings& settings,
                                                          const Primitive& freestream, int threads);

/// Matrix-free LU-SGS (Yoon and Jameson; Sharov and Nakahashi for unstructured meshes) on the first-order
/// Rusanov-type Jacobian: D = V/dtau + V a/dt + 1/2 sum (lambda_c + 2 lambda_v), off-diagonal products
/// 1/2 [F(U_j + dU_j) - F(U_j)] . S - 1/2 (lambda_c + 2 lambda_v) dU_j. One forward and one backward sweep
/// over each thread's CellParts alone (with one thread: over the whole mesh).
class LuSgsSolver final : public PseudoTimeSolver {
 public:
  LuSgsSolver(const mesh::Mesh& mesh, const IdealGas& gas, int threads = 1)
      : mesh_(mesh), gas_(gas), threads_(threads), parts_(mesh, threads) {}
  int solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) override;

 private:
  const mesh::Mesh& mesh_;
  IdealGas gas_;
  int threads_ = 1;
  CellParts parts_;
};

/// GMRES, right-preconditioned with block ILU(0), on D + the first-order flux Jacobian (finite
/// differences of the chosen flux, boundary states included) + the viscous radii.
class GmresSolver : public PseudoTimeSolver {
 public:
  GmresSolver(const mesh::Mesh& mesh, const Settings& settings, const Primitive& freestream, int threads);
  int solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) override;

 protected:
  /// Assembles and factorises the first-order operator of the step.
  void assemble(const ImplicitStep& step);
  static Eigen::VectorXd pack(const std::vector<State>& v);
  static void unpack(const Eigen::VectorXd& x, std::vector<State>& v);

  const mesh::Mesh& mesh_;
  const Settings& settings_;
  Primitive scale_;  ///< free-stream magnitudes of the conservative variables
  int threads_ = 1;
  BlockSystem jacobian_;
  std::vector<Block> boundary_;  ///< per boundary face: d(flux)/d(U owner) + viscous radius
};

/// Jacobian-free Newton-Krylov: the same GMRES on D v + [R(U + eps v) - R(U)] / eps (the full
/// second-order residual), preconditioned with the block ILU(0) of the first-order operator.
class NewtonKrylovSolver final : public GmresSolver {
 public:
  using GmresSolver::GmresSolver;
  int solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) override;

 private:
  FlowState perturbed_;
  Residual r_perturbed_;
};

}  // namespace bfsi::fluid::fv
