// The finite-volume flow solver: one object that a flow run or a coupling participant drives. It
// owns its mesh (a moving mesh is moved in place) and composes the discretisation (state, boundary
// conditions, residual, pseudo-time operator and solver) with the time integrators, and adds what a
// run needs around them: the time and step count, mesh motion (ALE), saving and restoring a physical
// step in memory (implicit coupling repeats a step), checkpoints on disk, loads and field output.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fluid/fv/discretisation.hpp"
#include "fluid/fv/time_integrators.hpp"
#include "io/checkpoint.hpp"

namespace bfsi::fluid::fv {

/// The whole state of a physical step: the time, the step count, the discretisation's snapshot, the
/// time levels of dual time stepping, and the mesh's position and motion.
struct StepSnapshot {
  double time = 0.0;
  int steps = 0;
  Discretisation::Snapshot discrete;
  TimeLevels levels;
  std::vector<Vector3> nodes;
  bool moving = false;
  std::vector<double> grid_speeds;
  std::vector<Vector3> wall_velocities;
};

class Solver {
 public:
  /// The solver keeps its own copy of the mesh. Throws core::InputError when a patch has no boundary
  /// condition, a condition names no patch, or the mesh has an invalid element.
  Solver(mesh::Mesh mesh, Settings settings);
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// The mesh at the current time (moved by step_dual_time on a moving mesh).
  const mesh::Mesh& mesh() const { return mesh_; }
  const Settings& settings() const { return problem_.settings(); }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  /// Physical steps done (explicit or dual time).
  int physical_steps() const { return steps_; }

  /// Initial conditions (they also forget the time levels of dual time stepping).
  void set_uniform(const Primitive& w);
  void set_state(const std::function<Primitive(const Vector3&)>& field);
  /// The free stream everywhere.
  void set_freestream() { set_uniform(problem_.freestream()); }
  /// The state of `dirichlet` patches, as a function of position and time (verification).
  void set_dirichlet(std::function<Primitive(const Vector3&, double)> exact);
  /// A volume source S(x) added to the conservation laws (manufactured solutions).
  void set_source(const std::function<State(const Vector3&)>& source);
  /// Normal speeds of the faces (ALE; one per face, in the direction of the face area vector).
  void set_face_grid_speeds(std::vector<double> speeds);
  /// Velocity of each face of a no-slip patch (a moving or deforming wall), in the patch's face order.
  void set_wall_velocity(const std::string& patch, std::span<const Vector3> velocities);

  Primitive primitive(Index c) const { return problem_.state().primitive(c); }
  State conservative(Index c) const { return problem_.state().conservative(c); }
  /// Every conservative value of every cell (the flow and any turbulence variables), variable-major as the
  /// state stores them (structure of arrays: variable k of cell c at k n_cells + c).
  const std::vector<double>& conservative_values() const { return problem_.state().conservative().data(); }
  const Primitive& freestream() const { return problem_.freestream(); }

  /// Evaluates R(U) at time t (sum of outward fluxes minus the source) into residual().
  void compute_residual(double t);
  /// Residual of cell c after compute_residual.
  State residual(Index c) const { return problem_.residual().cell(c); }
  ResidualNorms residual_norms() const { return problem_.residual_norms(); }

  using Monitor = fv::Monitor;
  /// Steady solve with the settings' scheme (rk3 with local time steps, or implicit).
  SteadyResult solve_steady(const Monitor& monitor = {});
  /// One explicit SSP-RK3 step of size dt (time-accurate, global time step).
  void step_explicit(double dt);
  /// The largest stable global time step at the given CFL number.
  double stable_time_step(double cfl);
  /// One dual-time step (BDF2; BDF1 for the first step): returns the pseudo-time iterations done.
  /// With `next_nodes`, the node positions at t + dt, the mesh moves there, linearly in time over the
  /// step (ALE): the face grid speeds come from the swept volumes so that the discrete geometric
  /// conservation law of the BDF step holds, and no-slip walls move with their faces (the velocity
  /// of the motion replaces the patch's configured wall velocity). A mesh that has moved keeps that
  /// treatment when it comes to rest (BDF2 still sees the last motion).
  /// `warm`: a repeated coupling step may start its inner iteration from the last attempt's state, and
  /// keep the first attempt's residual as the inner tolerance's reference (DualTimeWarmStart).
  int step_dual_time(double dt, std::span<const Vector3> next_nodes = {}, DualTimeWarmStart warm = {});
  /// True once the mesh has moved.
  bool mesh_moving() const { return moving_; }

  /// The whole state of the current physical step, and its restoration (a repeated coupling step
  /// from a restored snapshot reproduces the first attempt bitwise).
  StepSnapshot save_step() const;
  void restore_step(const StepSnapshot& snapshot);
  /// The step snapshot as checkpoint records (io/checkpoint.hpp), and back: load() checks that they
  /// were written for this mesh (io::CheckpointReader::fail otherwise).
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);
  /// Writes the step snapshot to a file, atomically (a temporary file, fsync, rename).
  void write_checkpoint(const std::filesystem::path& file) const;
  /// Reads a checkpoint written by write_checkpoint for the same mesh; throws core::InputError
  /// naming the file when it is not one, or was written for another mesh.
  void read_checkpoint(const std::filesystem::path& file);

  /// Loads on the wall patches (the load_patches of the settings; all walls if empty), from the
  /// last residual evaluation.
  std::vector<PatchLoads> loads() const { return problem_.loads(); }
  /// Totals of loads() as coefficients.
  Coefficients coefficients(const std::vector<PatchLoads>& loads) const { return problem_.coefficients(loads); }
  /// Traction force (pressure part with p - p_inf, and viscous part) on each face of a patch.
  std::vector<Vector3> face_forces(const std::string& patch) const {
    return patch_face_forces(mesh(), problem_.residual(), patch);
  }

  /// Writes the cell fields (density, velocity, pressure, temperature, Mach, pressure coefficient,
  /// vorticity) as a VTU file for ParaView. Leaves the numerical state untouched.
  void write_vtu(const std::filesystem::path& file) const;

  /// Linear-solver iterations summed over the run.
  int linear_iterations() const { return problem_.linear_iterations(); }
  /// Number of threads the loops use.
  int n_threads() const { return problem_.n_threads(); }

  Discretisation& discretisation() { return problem_; }
  const Discretisation& discretisation() const { return problem_; }

 private:
  /// Moves the mesh from `current` (its nodes now) to `next` (empty: keeps it) for a step dt and sets
  /// the grid speeds and the moving walls' velocities; returns the swept volumes.
  std::vector<double> prepare_motion(double dt, std::span<const Vector3> current, std::span<const Vector3> next);
  /// Puts the nodes at `nodes` and updates the discretisation; a motion that inverts a cell is undone
  /// and reported as core::RuntimeError.
  void place_nodes(const std::vector<Vector3>& nodes);

  mesh::Mesh mesh_;
  double reference_volume_ = 0.0;  ///< of the mesh as given (checkpoints name it)
  Discretisation problem_;
  DualTimeBdf2 dual_time_;
  double time_ = 0.0;
  int steps_ = 0;
  bool moving_ = false;
};

}  // namespace bfsi::fluid::fv
