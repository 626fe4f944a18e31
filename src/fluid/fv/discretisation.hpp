// The semi-discrete flow problem V dU/dt + R(U) = 0 on one mesh: the state, its boundary conditions,
// the spatial residual, the pseudo-time operator and solver, and the residual of the last evaluation.
// The time integrators drive it; the Solver facade adds time levels, checkpoints and output.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "fluid/fv/loads.hpp"
#include "fluid/fv/pseudo_time.hpp"
#include "fluid/fv/pseudo_time_solver.hpp"
#include "fluid/fv/spatial_residual.hpp"
#include "fluid/fv/turbulence_transport.hpp"

namespace bfsi::fluid::fv {

/// RMS over the cells of each residual component divided by the cell volume.
struct ResidualNorms {
  std::array<double, kNumVars> rms{};
  double density() const { return rms[0]; }
};

class Discretisation {
 public:
  /// The mesh must outlive the discretisation. Throws core::InputError for a mesh with an invalid
  /// element, a patch without a condition or a condition without a patch.
  Discretisation(const mesh::Mesh& mesh, Settings settings);

  const mesh::Mesh& mesh() const { return mesh_; }
  const Settings& settings() const { return settings_; }
  const Primitive& freestream() const { return freestream_; }
  int n_threads() const { return threads_; }

  FlowState& state() { return state_; }
  const FlowState& state() const { return state_; }
  /// Refreshes the primitive view after the conservative values were changed.
  void state_changed() { state_.update_primitives(settings_.gas, threads_); }

  BoundaryTable& boundaries() { return *boundaries_; }
  const BoundaryTable& boundaries() const { return *boundaries_; }
  SpatialResidual& spatial() { return *spatial_; }
  const SpatialResidual& spatial() const { return *spatial_; }
  PseudoTimeOperator& pseudo_time() { return *pseudo_time_; }
  /// The turbulence equations (null for laminar and inviscid runs).
  const TurbulenceTransport* turbulence() const { return turbulence_.get(); }
  /// The free-stream turbulence in every cell (after the flow variables were set).
  void initialise_turbulence();
  /// The physical time term of a dual-time step in the turbulence equations (the flow's is the
  /// integrator's), until end_physical_step(); no-op without a turbulence model. Returns the cells that
  /// take BDF1 for positivity (TurbulenceTransport::begin_physical_step).
  Index begin_physical_step(const PhysicalStep& step);
  void end_physical_step();

  /// Recomputes the geometric data of the residual after the mesh's nodes moved. Throws
  /// core::RuntimeError naming the first cell the motion left invalid.
  void mesh_moved();

  /// R(U) at time t with spatial order `order` into residual(). A lifting 2D case with the far-field
  /// vortex first takes the circulation of the previous evaluation's lift.
  void evaluate(double t, int order);
  const Residual& residual() const { return residual_; }
  bool has_residual() const { return loads_valid_; }
  ResidualNorms residual_norms() const;
  /// Throws core::RuntimeError naming the first cell with a non-finite residual.
  void check_finite(const ResidualNorms& norms, int iteration, double time) const;

  /// One implicit pseudo-time update U += dU with (D + dR/dU) dU = rhs; the pseudo-time operator is
  /// updated at CFL number `cfl` first. Returns the number of cells whose update was damped. With a
  /// turbulence model, the turbulence equations take their own implicit update after the flow's
  /// (loosely coupled, docs/fv.md).
  int implicit_update(double t, int order, const std::vector<State>& rhs, double cfl, double physical_dt,
                      double physical_coefficient);
  /// U += du with a positivity guard; returns the number of damped cells.
  int apply_update(const std::vector<State>& du);
  int linear_iterations() const { return linear_iterations_; }

  /// Far-field vortex circulation.
  double circulation() const { return circulation_; }
  void set_circulation(double gamma);

  /// Everything a later evaluation depends on: U, the last residual (its loads set the far-field
  /// vortex of the next evaluation) and the circulation.
  struct Snapshot {
    std::vector<double> conservative;
    Residual residual;
    bool has_residual = false;
    double circulation = 0.0;
  };
  Snapshot save() const { return {state_.conservative().data(), residual_, loads_valid_, circulation_}; }
  /// Puts back a snapshot of a discretisation of the same mesh.
  void restore(const Snapshot& snapshot);

  /// Loads on the load patches from the last evaluation, and their coefficients.
  std::vector<PatchLoads> loads() const;
  Coefficients coefficients(const std::vector<PatchLoads>& loads) const;

 private:
  const mesh::Mesh& mesh_;
  Settings settings_;
  int threads_ = 1;
  Primitive freestream_;
  FlowState state_;
  std::unique_ptr<BoundaryTable> boundaries_;
  std::unique_ptr<SpatialResidual> spatial_;
  std::unique_ptr<PseudoTimeOperator> pseudo_time_;
  std::unique_ptr<PseudoTimeSolver> pseudo_solver_;
  std::unique_ptr<TurbulenceTransport> turbulence_;
  GradientField turbulence_gradients_;  ///< flow gradients of the state for the turbulence sources
  Residual residual_;
  std::vector<std::string> load_patches_;
  int linear_iterations_ = 0;
  double circulation_ = 0.0;
  bool loads_valid_ = false;
};

}  // namespace bfsi::fluid::fv
