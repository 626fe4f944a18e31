// The transport equations of the turbulence model on the mesh, loosely coupled to the flow: per
// pseudo-time iteration the eddy viscosity and sources from the current state, the residual of the two
// equations, and after the flow update one implicit, positivity-preserving update of rho k and rho omega
// (SST) or rho k and rho epsilon (k-epsilon, with the standard wall functions in the wall cells).
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "fluid/fv/boundary_conditions.hpp"
#include "fluid/fv/flow_state.hpp"
#include "fluid/fv/gradients.hpp"
#include "fluid/fv/pseudo_time.hpp"
#include "fluid/fv/turbulence.hpp"
#include "fluid/fv/wall_distance.hpp"

namespace bfsi::fluid::fv {

/// The physical time levels of one dual-time (BDF) step as the turbulence equations take them, in the
/// convective form of their fluxes: rho^(n+1) V^(n+1) (a phi^(n+1) - b phi^n + c phi^(n-1)) / dt, with
/// phi = k, omega or epsilon per unit mass (docs/fv.md, "Turbulence in dual time").
struct PhysicalStep {
  double a = 1.0, b = 1.0, c = 0.0;  ///< BDF coefficients of U^(n+1), U^n and U^(n-1)
  double dt = 0.0;
  std::span<const double> u_n;         ///< U^n, every variable, structure of arrays
  std::span<const double> u_previous;  ///< U^(n-1); empty for BDF1
};

/// k-omega SST or k-epsilon on a mesh. The unknowns are variables kNumVars (rho k) and kNumVars + 1
/// (rho omega or rho epsilon) of the flow state. The discrete equations, per cell c with volume V and the face mass
/// fluxes m_f of the flow's Riemann fluxes (phi = k or omega per unit mass):
///   sum_f m_f^in (phi_c - phi_f^up) + sum_f G_f |S_f| (phi_c - phi_j) / d_f + V r_c rho_c phi_c = V P_c
/// (first-order upwind convection in the form with the continuity defect removed, two-point diffusion with
/// G = mu + sigma mu_t, destruction rates r >= 0 implicit, productions P >= 0 explicit). Its matrix is an
/// M-matrix and its right side is non-negative, so each Gauss-Seidel sweep from non-negative values keeps
/// k >= 0 and omega > 0: positivity by construction, no clipping.
/// Second order (settings().order = 2) corrects the convection and the diffusion. Convection: the face value of phi is
/// the upwind cell's phi_u + psi_u grad(phi)_u . (x_f - x_u), with least-squares gradients and psi_u <= 1 the smooth
/// limiter (y^2 + 2y) / (y^2 + y + 2) of y = (max or min of the neighbours - phi_u) / (reconstructed increment), which
/// keeps every face value inside its upwind cell's neighbourhood range. The correction it adds to cell c, D_c = sum_f
/// m_f^out (phi_f - phi_f^upwind), is deferred: D_c > 0 enters the diagonal as D_c / phi_c and D_c < 0 the right side
/// as -D_c (the frozen-coefficient split of a source by its sign), so that the matrix stays an M-matrix with a
/// non-negative right side and the converged equations are the second-order ones. Diffusion: the two-point flux G |S|
/// (phi_j - phi_c) / (d . n) is the normal derivative only on orthogonal faces; D_c also takes the rest, -G |S|
/// grad(phi)_f . (n - d / (d . n)), with the mean of the two cells' gradients (without it, diffusion is inconsistent on
/// non-orthogonal faces: on right triangles a field varying only along the faces gets a spurious flux across them).
/// k-epsilon: G = mu + mu_t / sigma; in a cell next to a no-slip wall the wall face carries no k flux,
/// P_k and epsilon of the k equation are the wall function's, and the epsilon row is replaced by
/// epsilon_c = C_mu^(3/4) k_c^(3/2) / (kappa y) with the new k_c; the wall face passes the wall
/// function's stress to the momentum equation through wall_viscosity() (docs/fv.md).
class TurbulenceTransport {
 public:
  static constexpr int kK = kNumVars;            ///< rho k
  static constexpr int kOmega = kNumVars + 1;    ///< rho omega (sst)
  static constexpr int kEpsilon = kNumVars + 1;  ///< rho epsilon (k_epsilon)

  /// The mesh, boundary table and settings must outlive this object.
  TurbulenceTransport(const mesh::Mesh& mesh, const Settings& settings, const BoundaryTable& boundaries,
                      const Primitive& freestream, int threads);

  const TurbulenceSettings& settings() const { return settings_; }
  FreestreamTurbulence freestream() const { return inf_; }
  /// The free-stream value of the second variable per unit mass: omega (sst) or epsilon (k_epsilon).
  double freestream_second() const { return inf_second_; }
  const WallDistance& wall_distance() const { return wall_; }
  /// Recomputes the wall distance (the mesh moved).
  void mesh_moved();

  /// The free-stream k and omega in every cell (rho of the cell's flow state).
  void initialise(FlowState& state) const;

  /// Eddy viscosity, blending functions and sources of `state`, whose primitive-variable gradients
  /// are `flow_gradients`. Sets eddy_viscosity().
  void prepare(const FlowState& state, const GradientField& flow_gradients);
  /// The discrete operator with the face mass fluxes of the flow residual just evaluated, and the
  /// turbulence rows of `residual` (sum of the fluxes minus the sources, per cell). `order` is the
  /// flow's spatial order of this evaluation: with settings().order = 2 and order 2 the convection is
  /// second order (below), else upwind.
  void assemble(const FlowState& state, std::span<const double> mass_flux, ResidualValues& residual, int order);
  /// One implicit pseudo-time update of rho k and rho omega after the flow update: the time term
  /// rho_c V / dtau_c (phi_new - phi_old) with the new density and the flow's local time steps.
  void update(FlowState& state, const PseudoTimeOperator& pseudo_time);

  /// Adds the physical time term of a dual-time step to the equations until end_physical_step(): per
  /// cell the diagonal rho V a / dt (with the current rho and V) and the right side rho V (b phi^n -
  /// c phi^(n-1)) / dt. A cell where that right side would be negative (phi fell by more than b / c
  /// over the last step) takes BDF1 there, rho V (phi^(n+1) - phi^n) / dt, so that positivity holds by
  /// construction. Returns the number of such cells.
  Index begin_physical_step(const PhysicalStep& step);
  void end_physical_step();

  /// mu_t per cell (from the last prepare()).
  std::span<const double> eddy_viscosity() const { return mu_t_; }
  double blending_f1(Index c) const { return f1_[static_cast<std::size_t>(c)]; }
  /// The boundary value of omega on wall face f (Menter's omega_w of its owner cell).
  double wall_omega(Index f, const FlowState& state) const;
  /// k-epsilon: per boundary face (f - n_interior_faces) the effective wall viscosity tau_w y / U of the
  /// wall function on no-slip faces, -1 elsewhere (from the last prepare()); empty for sst.
  std::span<const double> wall_viscosity() const { return wall_mu_; }
  /// k-epsilon: y* = rho C_mu^(1/4) k^(1/2) y / mu of the wall function on boundary face f (0 elsewhere).
  double wall_y_star(Index f) const;
  /// k-epsilon: the number of no-slip faces, and of those whose cell centre lies in the viscous sublayer
  /// (y* <= log_law_switch()), where the standard wall functions fall back to the laminar stress.
  std::pair<Index, Index> wall_faces_in_sublayer() const;

 private:
  /// Least-squares gradients of k and omega (or epsilon) per unit mass into grad_, with the boundary
  /// values the equations see; with `limit`, also the limiter psi_ of the second-order reconstruction.
  void compute_gradients(const FlowState& state, bool limit);
  /// The deferred second-order correction D_c of both equations into correction_: the reconstructed
  /// convection and the non-orthogonal part of the diffusion (needs diffusion_area_ of this assemble()).
  void second_order_correction(const FlowState& state, std::span<const double> mass_flux);
  void prepare_sst(const FlowState& state, const GradientField& flow_gradients);
  void prepare_k_epsilon(const FlowState& state, const GradientField& flow_gradients);
  bool k_epsilon() const { return settings_.model == TurbulenceModel::k_epsilon; }
  /// What boundary face f gives the gradients of k and omega (or epsilon): a prescribed value (zero and
  /// omega_w at sst walls, the free stream at far-field and inflow faces where the flow entered at the last
  /// assemble()), zero gradient (the cell's own values: symmetry, slip walls, k-epsilon walls, whose k has no
  /// wall flux), or nothing (outflow faces: left out of the least-squares fit).
  struct BoundaryValue {
    enum Kind { prescribed, zero_gradient, outflow } kind;
    Eigen::Vector2d value;
  };
  BoundaryValue boundary_value(Index f, const FlowState& state) const;
  /// Normal distance of cell c's centre to boundary face f, and f's unit normal.
  double normal_distance(Index f, Index c) const;

  const mesh::Mesh& mesh_;
  TurbulenceSettings settings_;
  IdealGas gas_;
  const BoundaryTable& boundaries_;
  int threads_ = 1;
  FreestreamTurbulence inf_;
  double inf_second_ = 0.0;
  WallDistance wall_;
  std::vector<double> mu_t_, f1_;
  std::vector<double> source_[2], rate_[2];     ///< explicit production and implicit destruction rate per cell
  std::vector<double> old_[2];                  ///< k and omega per unit mass at assemble()
  std::vector<char> outflow_;                   ///< per boundary face: the flow left through it at the last assemble()
  std::vector<Vector3> grad_[2];                ///< their least-squares gradients (compute_gradients)
  std::vector<double> psi_[2], correction_[2];  ///< limiter and second-order correction D_c per cell
  // k-epsilon wall functions: per boundary face the wall viscosity (-1: none) and y*; per cell the factor
  // a of the fixed epsilon = a k^(3/2) (0: not a wall cell).
  std::vector<double> wall_mu_, wall_y_star_, wall_epsilon_factor_;
  // The operator without its time term: per cell diagonal and right side, per face the coefficients of
  // the neighbour in the owner's row and of the owner in the neighbour's row (both >= 0, entering with -).
  std::vector<double> diag_[2], rhs_[2], owner_row_[2], neighbour_row_[2];
  std::vector<double> diffusion_area_[2];  ///< per interior face: Gamma |S| of the diffusion (mu + sigma mu_t)
  // The physical time term of the current dual-time step (empty outside one): per cell the coefficient
  // of rho V phi^(n+1) and the explicit part of phi, per unit mass.
  std::vector<double> time_diag_, time_rhs_[2];
};

}  // namespace bfsi::fluid::fv
