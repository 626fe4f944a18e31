// The finite-volume flow solver as a fluid model of the coupled body-fluid-structure simulation (the
// paper's method, its Fig. 5): the mesh moves rigidly with the body's pitch and CG motion and deforms
// around its strips (RBF morphing; ALE, dual time stepping), each coupling iteration repeats the physical
// step from the saved state, the body's force and moment about its CG come from the wall-face tractions
// of its patches (Eqs. 17-18) and each strip's loads per unit length from those of its plate patch.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fluid/fluid_model.hpp"
#include "fluid/fv/plate_interface.hpp"
#include "fluid/fv/solver.hpp"
#include "fluid/fv/transfer.hpp"
#include "io/schema.hpp"
#include "mesh/motion_quality.hpp"
#include "mesh/rbf_deformation.hpp"

namespace bfsi::fluid::fv {

/// When the mesh around the strips is made again (mesh::remesh) and the flow carried over onto it
/// (transfer_solution), between two physical steps: every `every` steps, or once the mesh's motion
/// has degraded a cell past a threshold (the quality of the accepted step's motion against the mesh
/// as it was last made).
struct RemeshPolicy {
  int every = 0;                  ///< steps between re-meshings (0: not by count)
  double min_volume_ratio = 0.1;  ///< re-mesh when a cell has shrunk below this fraction (0: never)
  /// Re-mesh when the smallest corner scaled Jacobian has fallen below this fraction of the mesh's own
  /// as it was made (0: never).
  double min_jacobian_ratio = 0.5;
  int order = 2;             ///< of the transfer: 2 with limited gradients, 1 cell averages
  double size_factor = 1.0;  ///< the new meshes' cell sizes over those of the mesh as given
  bool enabled() const { return every > 0 || min_volume_ratio > 0.0 || min_jacobian_ratio > 0.0; }
};

/// One re-meshing: when, why, what it gave and what it cost.
struct RemeshRecord {
  int step = 0;  ///< the physical steps done before it
  double time = 0.0;
  std::string reason;
  double min_volume_ratio = 0.0, min_scaled_jacobian = 0.0;  ///< of the motion that triggered it
  double min_scaled_jacobian_after = 0.0;                    ///< of the new mesh
  TransferReport transfer;
  double seconds = 0.0;  ///< wall time of the mesh generation and the transfer
};

/// What the coupling needs besides the solver's settings.
struct CouplingGeometry {
  std::vector<std::string> body_patches{"body"};  ///< wall patches whose loads act on the body
  Vector3 cg = Vector3::Zero();                   ///< the body's CG in mesh coordinates (pitch 0)
  double depth = 1.0;                             ///< 2D: span by which the loads per unit depth are multiplied (m)
  double reference_area = 1.0, reference_length = 1.0;  ///< of the body-axis coefficients
  /// One wall patch per strip, in the order of the strips: the plate meshed with its thickness. Its
  /// root and direction are those of the strip's initial shape (the body's clamp).
  std::vector<std::string> strip_patches{};
  /// The mesh's deformation around the strips (support radius <= 0: 3 x the longest strip).
  mesh::RbfOptions rbf{.support_radius = 0.0, .greedy_tolerance = 1e-3};
  /// A repeated coupling iteration starts its inner iteration from the last one's flow (not from the
  /// step's start), against the first one's residual: the inner iterations accumulate over the coupling
  /// iterations. Off (the default): every repetition reproduces the first bitwise, and the fluid is the
  /// same function of the interface data in every iteration, which the quasi-Newton coupling assumes.
  bool warm_start = false;
  /// Re-meshing (2D meshes with strips; never without strips, whose motion is rigid).
  RemeshPolicy remesh{};
};

/// Declares [fluid.fv.coupling] and [fluid.fv.remesh].
void declare_coupling_schema(io::Schema& schema);

class FvFluidModel final : public FluidModel {
 public:
  /// The mesh is given as the flow solver sees it at pitch 0: free stream along +x, the body's nose
  /// upstream (toward -x), the mirror image in x of the coupling's frame (free stream along -X, nose
  /// toward +X); the model mirrors positions, forces and moments between the two. The free stream of
  /// `settings` is set to flow along +x. Throws core::InputError for a body patch the mesh does not
  /// have or that is not a wall, or a mesh/condition mismatch.
  FvFluidModel(mesh::Mesh mesh, Settings settings, CouplingGeometry geometry);

  std::string name() const override { return "fv"; }
  /// dt = 0 (the initial data): a steady solve with the mesh placed at the body's pose. dt > 0: one
  /// dual-time step with the mesh moved to the body's pose at time + dt; repeated calls before
  /// accept() repeat the step from the state saved at its start.
  FluidLoads solve(double time, double dt, const BodyState& body, const std::vector<StripState>& strips) override;
  void accept() override;
  double flight_speed() const override;
  double dynamic_pressure() const override;
  /// The solver's step (flow, time levels, mesh nodes and motion), the last pose, quality and RBF fit:
  /// load() places the mesh at the initial pose as the initial solve did, then restores them. A model
  /// that has re-meshed also writes the mesh of its last re-meshing (mesh/mesh_checkpoint.hpp: at rest,
  /// and the nodes its solver was built on), the plates' material coordinates on it, the target cell
  /// count and its re-meshings: load() rebuilds the solver and the mesh motion on that mesh, as remesh()
  /// left them, instead of the case's mesh.
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in, const BodyState& initial_body,
            const std::vector<StripState>& initial_strips) override;

  const Solver& solver() const { return *solver_; }
  /// Pseudo-time iterations of the last solve.
  int inner_iterations() const { return inner_; }
  /// The mesh's quality after the last solve's motion, against the reference mesh (strips only; an
  /// all-default value without strips).
  const mesh::MotionQuality& motion_quality() const { return quality_; }
  /// Centres and error of the last RBF fit.
  const mesh::RbfFitReport& rbf_report() const { return rbf_report_; }
  /// The plate interfaces, one per strip (empty before the first solve).
  const std::vector<PlateInterface>& plates() const { return plates_; }
  /// The re-meshings so far, in order.
  const std::vector<RemeshRecord>& remeshings() const { return remeshings_; }

 private:
  void attach_strips(const BodyState& body, const std::vector<StripState>& strips);
  /// The RBF motion around the plates of the reference mesh, and the plates' places in it.
  void build_morph();
  std::vector<Vector3> pose(const BodyState& body, const std::vector<StripState>& strips);
  FluidLoads loads(const BodyState& body, const std::vector<StripState>& strips) const;
  /// Mesh-frame coordinates at the body's pose at rest (the reference frame) of inertial points.
  Vector2 to_reference(const BodyState& body, const Vector2& inertial) const;
  /// Why the mesh should be made again before the next step ("" if not).
  std::string remesh_reason() const;
  /// Makes the mesh again around the current geometry, carries the flow over and re-bases the
  /// mesh motion (the reference mesh, its RBF and the plates) on it.
  void remesh(const std::string& reason);

  mesh::Mesh reference_mesh_;  ///< the mesh at rest: the body at pitch 0, the strips straight
  Settings settings_;
  CouplingGeometry geometry_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<mesh::RbfMeshMotion> morph_;  ///< around the strips' patches
  std::vector<PlateInterface> plates_;
  std::vector<std::vector<std::size_t>> plate_slots_;  ///< per strip: its nodes' places in morph_'s list
  mesh::MotionQuality quality_;
  mesh::RbfFitReport rbf_report_;
  StepSnapshot accepted_;
  bool trial_ = false;           ///< a step was solved since the last accept()
  double step_reference_ = 0.0;  ///< the inner residual of the step's first coupling iteration
  int inner_ = 0;
  BodyState last_body_{};              ///< the body of the last solve: the pose of the mesh as it is now
  int steps_since_remesh_ = 0;         ///< accepted steps since the mesh was last made
  mesh::Index initial_cells_ = 0;      ///< of the mesh as given: every re-meshing's target count
  std::vector<Vector3> solver_nodes_;  ///< after a re-meshing: the nodes the solver was built on
  std::vector<RemeshRecord> remeshings_;
};

/// The model fluid.model = "fv" describes: the mesh of [mesh], the solver of [fluid.fv], the
/// coupling geometry of [fluid.fv.coupling] and the body's reference values of [fluid.body].
/// `n_strips` strips are coupled: fluid.fv.coupling.strip_patches must name one patch for each.
std::unique_ptr<FvFluidModel> fv_fluid_model_from_case(const io::Case& config, std::size_t n_strips);

}  // namespace bfsi::fluid::fv
