// The finite-volume fluid model of the coupled simulation: rigid mesh motion with the body, RBF
// deformation around the strips, repeated dual-time steps, body and strip loads from the wall faces.
#include "fluid/fv/fv_fluid_model.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "mesh/mesh_case.hpp"
#include "mesh/mesh_checkpoint.hpp"
#include "mesh/remesh.hpp"

namespace bfsi::fluid::fv {

void declare_coupling_schema(io::Schema& schema) {
  schema.section("fluid.fv.coupling",
                 "fluid.model = \"fv\": how the mesh sits on the body. The mesh is given as the flow solver "
                 "sees it, free stream along +x and the body's nose upstream (toward -x) at pitch 0; it moves "
                 "rigidly with the body (docs/fv.md).");
  schema.add_strings("fluid.fv.coupling.body_patches", {"body"})
      .min_size(1)
      .doc("Wall patches of the mesh whose loads act on the body");
  schema.add_reals("fluid.fv.coupling.cg", {0.0, 0.0, 0.0})
      .min_size(3)
      .unit("m")
      .doc("The body's centre of gravity in mesh coordinates at pitch 0 (the mesh's pivot and moment point)");
  schema.add_real("fluid.fv.coupling.depth", 1.0)
      .positive()
      .unit("m")
      .doc("2D meshes: span by which the loads per unit depth are multiplied before they act on the body");
  schema.add_strings("fluid.fv.coupling.strip_patches", {"strip"})
      .doc(
          "Wall patches of the strips' plates (the plate meshed with its thickness), one per strip in order; "
          "the mesh deforms around them with each strip's shape, and their tractions times the strip's width "
          "are its loads");
  schema.add_bool("fluid.fv.coupling.warm_start", false)
      .doc(
          "A repeated coupling iteration starts the inner (pseudo-time) iteration from the last one's flow "
          "and its tolerance from the first one's residual (false: from the step's start, every repetition "
          "reproducing the first bitwise). With inner iterations that stop unconverged it makes the fluid's "
          "answer depend on the iteration, which can stall IQN-ILS");
  schema.add_real("fluid.fv.coupling.rbf_support_radius", 0.0)
      .non_negative()
      .unit("m")
      .doc("Support radius of the Wendland C2 mesh deformation around the strips (0: 3 x the longest strip)");
  schema.add_real("fluid.fv.coupling.rbf_greedy_tolerance", 1e-3)
      .range(0.0, 0.5)
      .unit("-")
      .doc(
          "Greedy reduction of the RBF centres: largest error at the boundary nodes over the largest "
          "displacement (0: every boundary node is a centre)");

  schema.section("fluid.fv.remesh",
                 "fluid.model = \"fv\" with strips: re-meshing between two steps. Gmsh makes the mesh again inside "
                 "the same boundary with the current cell sizes, and the flow and its time levels are carried over "
                 "conservatively (docs/fv.md)");
  schema.add_integer("fluid.fv.remesh.every", 0)
      .non_negative()
      .doc("Re-mesh every this many steps (0: only when the quality limits below are crossed)");
  schema.add_real("fluid.fv.remesh.min_volume_ratio", 0.1)
      .range(0.0, 1.0)
      .unit("-")
      .doc("Re-mesh once a cell's area has shrunk below this fraction of its area on the mesh as made (0: never)");
  schema.add_real("fluid.fv.remesh.min_jacobian_ratio", 0.5)
      .range(0.0, 1.0)
      .unit("-")
      .doc(
          "Re-mesh once the smallest corner scaled Jacobian of the moved mesh has fallen below this fraction of "
          "that of the mesh as made (0: never)");
  schema.add_integer("fluid.fv.remesh.order", 2)
      .range(1, 2)
      .doc("Order of the conservative transfer: 2 (linear in each cell, limited gradients) or 1 (cell averages)");
  schema.add_real("fluid.fv.remesh.size_factor", 1.0)
      .positive()
      .unit("-")
      .doc(
          "Cell sizes of the new meshes over those of the mesh as given (their cell count: the given mesh's over "
          "this squared)");
}

FvFluidModel::FvFluidModel(mesh::Mesh mesh, Settings settings, CouplingGeometry geometry)
    : reference_mesh_(mesh), settings_(std::move(settings)), geometry_(std::move(geometry)) {
  // The mesh's frame is the coupling's mirrored in x (the stream along +x, not -x): the pitch angle turns
  // the mesh clockwise, and forces and moments are mirrored back (Fx and Mz change sign).
  settings_.freestream.alpha_deg = 0.0;
  settings_.freestream.beta_deg = 0.0;
  settings_.farfield_vortex = false;
  settings_.moment_point = geometry_.cg;
  if (settings_.load_patches.empty()) settings_.load_patches = geometry_.body_patches;
  std::vector<std::string> walls = geometry_.body_patches;
  walls.insert(walls.end(), geometry_.strip_patches.begin(), geometry_.strip_patches.end());
  for (const std::string& p : walls) {
    const mesh::Patch& patch = mesh.patch(p);  // throws with the list of patches
    const auto spec = std::find_if(settings_.boundaries.begin(), settings_.boundaries.end(),
                                   [&p](const BoundarySpec& b) { return b.patch == p; });
    if (spec == settings_.boundaries.end() ||
        (spec->type != BoundaryType::slip_wall && spec->type != BoundaryType::wall_adiabatic &&
         spec->type != BoundaryType::wall_isothermal)) {
      throw core::InputError(
          fmt::format("fluid.fv.coupling: patch '{}' is not a wall (give it a slip_wall or wall condition in "
                      "fluid.fv.boundaries)",
                      patch.name));
    }
  }
  for (const std::string& p : geometry_.strip_patches) {
    if (std::count(walls.begin(), walls.end(), p) > 1) {
      throw core::InputError(fmt::format(
          "fluid.fv.coupling.strip_patches: patch '{}' is named twice (as a strip and a body patch, or for two "
          "strips)",
          p));
    }
  }
  if (!geometry_.strip_patches.empty()) {
    if (mesh.dim() != 2) {
      throw core::InputError("fluid.fv.coupling.strip_patches: strips can be coupled to 2D meshes only");
    }
  }
  // Build once here, so that a bad mesh or condition is an input error before anything runs.
  solver_ = std::make_unique<Solver>(std::move(mesh), settings_);
}

double FvFluidModel::flight_speed() const {
  return velocity(solver_->freestream()).norm();
}

double FvFluidModel::dynamic_pressure() const {
  const Primitive& w = solver_->freestream();
  return 0.5 * w[0] * velocity(w).squaredNorm();
}

Vector2 FvFluidModel::to_reference(const BodyState& body, const Vector2& inertial) const {
  // The inertial origin is the mesh's CG at rest, mirrored in x; pose() maps a reference point r to
  // x = cg + shift + R(-pitch) (r - cg), which this inverts.
  const Vector2 cg = geometry_.cg.head<2>();
  const Vector2 x = cg + Vector2(-inertial.x(), inertial.y());
  const Vector2 shift(-body.cg_position.x(), body.cg_position.y());
  return cg + Eigen::Rotation2D<double>(body.pitch).toRotationMatrix() * (x - cg - shift);
}

void FvFluidModel::attach_strips(const BodyState& body, const std::vector<StripState>& strips) {
  if (strips.size() != geometry_.strip_patches.size()) {
    throw core::InputError(fmt::format(
        "fluid.fv.coupling.strip_patches: {} patches for {} strips; name one wall patch of the mesh per strip",
        geometry_.strip_patches.size(), strips.size()));
  }
  if (!plates_.empty() || strips.empty()) return;
  // Each plate's root and direction in the reference frame: the strip's initial root and first chord
  // (the clamp's direction for a strip that starts straight).
  for (std::size_t j = 0; j < strips.size(); ++j) {
    const StripState& strip = strips[j];
    if (strip.positions.size() < 2 || strip.positions.size() != strip.stations.size()) {
      throw core::LogicError("FvFluidModel: a strip state needs two or more stations");
    }
    const Vector2 root = to_reference(body, strip.positions[0]);
    const Vector2 chord = to_reference(body, strip.positions[1]) - root;
    PlateGeometry g{geometry_.strip_patches[j], Vector3(root.x(), root.y(), 0.0), std::atan2(chord.y(), chord.x()),
                    strip.stations.back() - strip.stations.front()};
    plates_.emplace_back(reference_mesh_, std::move(g));
  }
  if (geometry_.rbf.support_radius <= 0.0) {
    double longest = 0.0;
    for (const PlateInterface& p : plates_) longest = std::max(longest, p.geometry().length);
    geometry_.rbf.support_radius = 3.0 * longest;
  }
  build_morph();
}

void FvFluidModel::build_morph() {
  morph_ = std::make_unique<mesh::RbfMeshMotion>(reference_mesh_, geometry_.strip_patches, geometry_.rbf);
  const std::vector<mesh::Index>& moving = morph_->moving_nodes();
  plate_slots_.clear();
  for (const PlateInterface& p : plates_) {
    std::vector<std::size_t> slots;
    for (const mesh::Index v : p.nodes()) {
      slots.push_back(static_cast<std::size_t>(std::lower_bound(moving.begin(), moving.end(), v) - moving.begin()));
    }
    plate_slots_.push_back(std::move(slots));
  }
}

std::vector<Vector3> FvFluidModel::pose(const BodyState& body, const std::vector<StripState>& strips) {
  // Nose-up in the coupling's frame is clockwise in the mirrored mesh frame, and x displacements flip.
  const Vector3 shift(-body.cg_position.x(), body.cg_position.y(), 0.0);
  const mesh::RigidMotion rigid = mesh::RigidMotion::planar(geometry_.cg, -body.pitch, shift);
  if (plates_.empty()) return mesh::move_rigidly(reference_mesh_.nodes(), rigid);
  // The strips' deformation in the reference frame (the body at rest), then the body's rigid motion.
  std::vector<Vector3> displacements(morph_->moving_nodes().size(), Vector3::Zero());
  for (std::size_t j = 0; j < plates_.size(); ++j) {
    std::vector<Vector2> points(strips[j].positions.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = to_reference(body, strips[j].positions[i]);
    const std::vector<Vector3> placed = plates_[j].positions(strips[j].stations, points);
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const std::size_t slot = plate_slots_[j][k];
      displacements[slot] = placed[k] - reference_mesh_.nodes()[static_cast<std::size_t>(morph_->moving_nodes()[slot])];
    }
  }
  const std::vector<Vector3> deformed = morph_->deform(displacements, &rbf_report_);
  quality_ = mesh::assess_motion(reference_mesh_, deformed);
  if (!quality_.valid()) {
    throw core::RuntimeError(fmt::format(
        "the strips' deflection folds {} cells of the fluid mesh (first: cell {}; smallest volume ratio {:.3g}); "
        "raise fluid.fv.coupling.rbf_support_radius (now {} m) or refine the mesh around the strip",
        quality_.n_invalid, quality_.first_invalid, quality_.min_volume_ratio,
        core::format_number(geometry_.rbf.support_radius)));
  }
  return mesh::move_rigidly(deformed, rigid);
}

FluidLoads FvFluidModel::loads(const BodyState& body, const std::vector<StripState>& strips) const {
  const mesh::Mesh& m = solver_->mesh();
  const double scale = m.dim() == 2 ? geometry_.depth : 1.0;
  const Vector3 cg = geometry_.cg + Vector3(-body.cg_position.x(), body.cg_position.y(), 0.0);
  Vector3 force = Vector3::Zero();
  double moment = 0.0;
  for (const std::string& name : geometry_.body_patches) {
    const mesh::Patch& patch = m.patch(name);
    const std::vector<Vector3> f = solver_->face_forces(name);
    for (mesh::Index k = 0; k < patch.n_faces; ++k) {
      const Vector3& fk = f[static_cast<std::size_t>(k)];
      const Vector3 r = m.face_centre(patch.first_face + k) - cg;
      force += fk;
      moment += r.x() * fk.y() - r.y() * fk.x();
    }
  }
  FluidLoads out;
  out.body_force = scale * Vector2(-force.x(), force.y());  // mirrored into the coupling's frame
  out.body_moment = -scale * moment;
  // Body axes: axial aft positive, normal up; the incidence against the air's velocity relative to the CG.
  const Vector2 nose(std::cos(body.pitch), std::sin(body.pitch));
  const Vector2 up(-nose.y(), nose.x());
  const Vector2 air = free_stream(flight_speed()) - body.cg_velocity;
  out.incidence = body.pitch - std::atan2(-air.y(), -air.x());
  const double qs = dynamic_pressure() * geometry_.reference_area;
  out.c_axial = -out.body_force.dot(nose) / qs;
  out.c_normal = out.body_force.dot(up) / qs;
  out.c_moment = out.body_moment / (qs * geometry_.reference_length);
  // The strips: per unit length of strip, inertial; a 2D mesh's tractions are per unit depth, and the
  // strip spans its width of it.
  for (std::size_t j = 0; j < plates_.size(); ++j) {
    const std::vector<Vector3> f = solver_->face_forces(plates_[j].geometry().patch);
    // The stations in the frame of the face forces, the mesh's as it is now: the inertial origin at the
    // CG's place at rest, mirrored in x.
    std::vector<Vector2> points(strips[j].positions.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      points[i] = geometry_.cg.head<2>() + Vector2(-strips[j].positions[i].x(), strips[j].positions[i].y());
    }
    std::vector<Vector2> q = plates_[j].station_loads(strips[j].stations, f, points);
    for (Vector2& qi : q) qi = strips[j].width * Vector2(-qi.x(), qi.y());
    out.strips.push_back(std::move(q));
  }
  return out;
}

std::string FvFluidModel::remesh_reason() const {
  const RemeshPolicy& policy = geometry_.remesh;
  if (plates_.empty() || !policy.enabled()) return {};
  if (policy.every > 0 && steps_since_remesh_ >= policy.every) return fmt::format("every {} steps", policy.every);
  if (quality_.n_cells == 0) return {};
  if (quality_.min_volume_ratio < policy.min_volume_ratio) {
    return fmt::format("a cell's area ratio {:.3g} < {}", quality_.min_volume_ratio,
                       core::format_number(policy.min_volume_ratio));
  }
  if (quality_.min_scaled_jacobian < policy.min_jacobian_ratio * quality_.min_scaled_jacobian_reference) {
    return fmt::format("scaled Jacobian {:.3g} < {} x {:.3g}", quality_.min_scaled_jacobian,
                       core::format_number(policy.min_jacobian_ratio), quality_.min_scaled_jacobian_reference);
  }
  return {};
}

void FvFluidModel::remesh(const std::string& reason) {
  const auto start = std::chrono::steady_clock::now();
  const RemeshPolicy& policy = geometry_.remesh;
  RemeshRecord record;
  record.step = solver_->physical_steps();
  record.time = solver_->time();
  record.reason = reason;
  record.min_volume_ratio = quality_.min_volume_ratio;
  record.min_scaled_jacobian = quality_.min_scaled_jacobian;
  // The new mesh around the geometry as it is now (the mesh frame), with the same boundary nodes.
  const mesh::Mesh& current = solver_->mesh();
  // The first mesh's cell count (over size_factor^2) is the target of every re-meshing of the run.
  if (initial_cells_ == 0) initial_cells_ = current.n_cells();
  const double target = initial_cells_ / (policy.size_factor * policy.size_factor);
  mesh::Mesh fresh(mesh::remesh(current, {.size_factor = policy.size_factor, .target_cells = target}));
  const std::vector<mesh::Index> new_of_old = mesh::match_nodes(current, fresh);
  std::unique_ptr<Solver> next = transfer_solution(*solver_, fresh, policy.order, &record.transfer);
  solver_nodes_ = fresh.nodes();  // what the solver was built on: a checkpoint rebuilds it there
  // The new reference mesh: the new mesh seen from the body at rest (its strips as they are bent now),
  // the inverse of pose()'s rigid motion.
  const Vector3 shift(-last_body_.cg_position.x(), last_body_.cg_position.y(), 0.0);
  const mesh::RigidMotion back = mesh::RigidMotion::planar(geometry_.cg, last_body_.pitch);
  std::vector<Vector3> nodes = fresh.nodes();
  for (Vector3& x : nodes) x = back.apply(x - shift);
  fresh.set_nodes(std::move(nodes));
  for (PlateInterface& p : plates_) p = p.rebased(fresh, new_of_old);
  reference_mesh_ = std::move(fresh);
  build_morph();
  solver_ = std::move(next);
  quality_ = mesh::assess_motion(reference_mesh_, reference_mesh_.nodes());
  record.min_scaled_jacobian_after = quality_.min_scaled_jacobian;
  steps_since_remesh_ = 0;
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  core::logger("fv")->info(
      "re-meshed at t = {:.6g} ({}): {} -> {} cells in {:.3f} s, conservation errors mass {:.1e}, momentum {:.1e}, "
      "energy {:.1e}{}",
      record.time, reason, record.transfer.cells_before, record.transfer.cells_after, record.seconds,
      record.transfer.mass_error, record.transfer.momentum_error, record.transfer.energy_error,
      record.transfer.kept_history ? "" : "; the next step is BDF1");
  remeshings_.push_back(std::move(record));
}

FluidLoads FvFluidModel::solve(double /*time*/, double dt, const BodyState& body,
                               const std::vector<StripState>& strips) {
  attach_strips(body, strips);
  if (dt <= 0.0) {
    // The initial flow: steady at the body's initial pose. The mesh is placed there by a first "step"
    // that is then forgotten (set_state resets the time levels and the motion).
    if (solver_->mesh_moving() || solver_->physical_steps() > 0) {
      throw core::LogicError("FvFluidModel: the initial solve after time steps");
    }
    std::unique_ptr<Solver> placed;
    {
      mesh::Mesh m = solver_->mesh();
      m.set_nodes(pose(body, strips));
      placed = std::make_unique<Solver>(std::move(m), settings_);
    }
    solver_ = std::move(placed);
    solver_->set_freestream();
    const SteadyResult r = solver_->solve_steady();
    inner_ = r.iterations;
    accepted_ = solver_->save_step();
    trial_ = false;
    last_body_ = body;
    return loads(body, strips);
  }
  std::vector<double> last;
  DualTimeWarmStart warm;
  if (trial_) {
    if (geometry_.warm_start) {
      last = solver_->conservative_values();
      warm.guess = &last;
    }
    solver_->restore_step(accepted_);
  } else {
    const std::string reason = remesh_reason();
    if (!reason.empty()) remesh(reason);  // around the mesh as it is now, at the pose of last_body_
    accepted_ = solver_->save_step();
    step_reference_ = 0.0;
  }
  if (geometry_.warm_start) warm.reference = &step_reference_;
  trial_ = true;
  inner_ = solver_->step_dual_time(dt, pose(body, strips), warm);
  last_body_ = body;
  return loads(body, strips);
}

void FvFluidModel::save(io::CheckpointWriter& out) const {
  out.tag("fv fluid");
  out.integer(static_cast<std::int64_t>(remeshings_.size()));
  if (!remeshings_.empty()) {
    // The mesh the last re-meshing made: at rest (the reference of the motion) and the nodes the solver
    // was built on; the plates' material coordinates on it, the target cell count and the re-meshings.
    mesh::save_mesh(out, reference_mesh_);
    out.vectors(solver_nodes_);
    out.integer(initial_cells_);
    out.real(geometry_.rbf.support_radius);
    out.integer(static_cast<std::int64_t>(plates_.size()));
    for (const PlateInterface& p : plates_) p.save(out);
    for (const RemeshRecord& r : remeshings_) {
      out.integer(r.step);
      out.real(r.time);
      out.text(r.reason);
      out.real(r.min_volume_ratio);
      out.real(r.min_scaled_jacobian);
      out.real(r.min_scaled_jacobian_after);
      out.integer(r.transfer.cells_before);
      out.integer(r.transfer.cells_after);
      out.real(r.transfer.mass_error);
      out.real(r.transfer.momentum_error);
      out.real(r.transfer.energy_error);
      out.boolean(r.transfer.kept_history);
      out.real(r.seconds);
    }
  }
  solver_->save(out);
  for (double v : {last_body_.cg_position.x(), last_body_.cg_position.y(), last_body_.cg_velocity.x(),
                   last_body_.cg_velocity.y(), last_body_.pitch, last_body_.pitch_rate}) {
    out.real(v);
  }
  out.integer(steps_since_remesh_);
  out.integer(inner_);
  out.real(step_reference_);
  out.integer(quality_.n_cells);
  out.integer(quality_.n_invalid);
  out.integer(quality_.first_invalid);
  for (double v : {quality_.min_volume_ratio, quality_.max_volume_ratio, quality_.min_scaled_jacobian,
                   quality_.min_scaled_jacobian_reference}) {
    out.real(v);
  }
  out.integer(rbf_report_.n_control_points);
  out.integer(rbf_report_.n_centres);
  out.integer(rbf_report_.iterations);
  out.real(rbf_report_.max_displacement);
  out.real(rbf_report_.max_error);
}

void FvFluidModel::load(io::CheckpointReader& in, const BodyState& initial_body,
                        const std::vector<StripState>& initial_strips) {
  in.read_tag("fv fluid");
  const std::int64_t n_remeshings = in.integer();
  if (n_remeshings < 0 || n_remeshings > 100000000) in.fail("the checkpoint is corrupt (the re-meshing count)");
  if (n_remeshings == 0) {
    // The mesh placed at the initial pose, as the initial solve placed it; then the saved step on it.
    attach_strips(initial_body, initial_strips);
    mesh::Mesh m = solver_->mesh();
    m.set_nodes(pose(initial_body, initial_strips));
    solver_ = std::make_unique<Solver>(std::move(m), settings_);
  } else {
    // The mesh of the last re-meshing, not the case's: the solver is rebuilt on it as the transfer built
    // it, the motion re-based on it as remesh() re-based it.
    if (initial_strips.size() != geometry_.strip_patches.size() || initial_strips.empty()) {
      in.fail("the checkpoint of a re-meshed run does not match this case's strips");
    }
    reference_mesh_ = mesh::load_mesh(in);
    solver_nodes_ = in.vectors(static_cast<std::size_t>(reference_mesh_.n_nodes()), "the solver's mesh nodes");
    initial_cells_ = static_cast<mesh::Index>(in.integer());
    geometry_.rbf.support_radius = in.real();
    if (in.integer() != static_cast<std::int64_t>(geometry_.strip_patches.size())) {
      in.fail("the checkpoint's plate interfaces do not match this case's strips");
    }
    plates_.clear();
    for (std::size_t j = 0; j < geometry_.strip_patches.size(); ++j) {
      plates_.push_back(PlateInterface::load(in, reference_mesh_));
      if (plates_.back().geometry().patch != geometry_.strip_patches[j]) {
        in.fail("the checkpoint's plate interfaces do not match this case's strip patches");
      }
    }
    remeshings_.clear();
    for (std::int64_t i = 0; i < n_remeshings; ++i) {
      RemeshRecord r;
      r.step = static_cast<int>(in.integer());
      r.time = in.real();
      r.reason = in.text();
      r.min_volume_ratio = in.real();
      r.min_scaled_jacobian = in.real();
      r.min_scaled_jacobian_after = in.real();
      r.transfer.cells_before = static_cast<Index>(in.integer());
      r.transfer.cells_after = static_cast<Index>(in.integer());
      r.transfer.mass_error = in.real();
      r.transfer.momentum_error = in.real();
      r.transfer.energy_error = in.real();
      r.transfer.kept_history = in.boolean();
      r.seconds = in.real();
      remeshings_.push_back(std::move(r));
    }
    build_morph();
    mesh::Mesh m = reference_mesh_;
    m.set_nodes(solver_nodes_);
    solver_ = std::make_unique<Solver>(std::move(m), settings_);
  }
  solver_->set_freestream();
  solver_->load(in);
  for (double* v : {&last_body_.cg_position.x(), &last_body_.cg_position.y(), &last_body_.cg_velocity.x(),
                    &last_body_.cg_velocity.y(), &last_body_.pitch, &last_body_.pitch_rate}) {
    *v = in.real();
  }
  steps_since_remesh_ = static_cast<int>(in.integer());
  inner_ = static_cast<int>(in.integer());
  step_reference_ = in.real();
  quality_.n_cells = static_cast<mesh::Index>(in.integer());
  quality_.n_invalid = static_cast<mesh::Index>(in.integer());
  quality_.first_invalid = static_cast<mesh::Index>(in.integer());
  for (double* v : {&quality_.min_volume_ratio, &quality_.max_volume_ratio, &quality_.min_scaled_jacobian,
                    &quality_.min_scaled_jacobian_reference}) {
    *v = in.real();
  }
  rbf_report_.n_control_points = static_cast<mesh::Index>(in.integer());
  rbf_report_.n_centres = static_cast<mesh::Index>(in.integer());
  rbf_report_.iterations = static_cast<int>(in.integer());
  rbf_report_.max_displacement = in.real();
  rbf_report_.max_error = in.real();
  accepted_ = solver_->save_step();
  trial_ = false;
}

void FvFluidModel::accept() {
  if (trial_) ++steps_since_remesh_;
  trial_ = false;
}

std::unique_ptr<FvFluidModel> fv_fluid_model_from_case(const io::Case& config, std::size_t n_strips) {
  CouplingGeometry g;
  g.body_patches = config.strings("fluid.fv.coupling.body_patches");
  const auto& cg = config.reals("fluid.fv.coupling.cg");
  g.cg = Vector3(cg[0], cg[1], cg[2]);
  g.depth = config.real("fluid.fv.coupling.depth");
  g.reference_area = config.real("fluid.body.reference_area");
  g.reference_length = config.real("fluid.body.reference_length");
  if (n_strips > 0) {
    g.strip_patches = config.strings("fluid.fv.coupling.strip_patches");
    if (g.strip_patches.size() != n_strips) {
      throw core::InputError(
          config.describe("fluid.fv.coupling.strip_patches",
                          fmt::format("{} patches for {} strips; name one wall patch of the mesh per strip",
                                      g.strip_patches.size(), n_strips)));
    }
  }
  g.warm_start = config.boolean("fluid.fv.coupling.warm_start");
  g.rbf.support_radius = config.real("fluid.fv.coupling.rbf_support_radius");
  g.rbf.greedy_tolerance = config.real("fluid.fv.coupling.rbf_greedy_tolerance");
  g.remesh.every = static_cast<int>(config.integer("fluid.fv.remesh.every"));
  g.remesh.min_volume_ratio = config.real("fluid.fv.remesh.min_volume_ratio");
  g.remesh.min_jacobian_ratio = config.real("fluid.fv.remesh.min_jacobian_ratio");
  g.remesh.order = static_cast<int>(config.integer("fluid.fv.remesh.order"));
  g.remesh.size_factor = config.real("fluid.fv.remesh.size_factor");
  return std::make_unique<FvFluidModel>(mesh::Mesh(mesh::mesh_data_from_case(config)), settings_from_case(config),
                                        std::move(g));
}

}  // namespace bfsi::fluid::fv
