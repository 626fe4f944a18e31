// The finite-volume solver facade: initial conditions, steps, snapshots, checkpoints, output.
#include "fluid/fv/solver.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "core/error.hpp"
#include "fluid/fv/ale.hpp"
#include "fluid/fv/vtu.hpp"
#include "io/checkpoint.hpp"

namespace bfsi::fluid::fv {

Solver::Solver(mesh::Mesh mesh, Settings settings)
    : mesh_(std::move(mesh)), reference_volume_(mesh_.total_volume()), problem_(mesh_, std::move(settings)) {
  set_uniform(problem_.freestream());
}

void Solver::set_uniform(const Primitive& w) {
  set_state([&](const Vector3&) { return w; });
}

void Solver::set_state(const std::function<Primitive(const Vector3&)>& field) {
  const mesh::Mesh& m = mesh();
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Primitive w = field(m.cell_centre(c));
    BFSI_REQUIRE(physical(w),
                 core::InputError(fmt::format("initial state at cell {} has rho {} and p {}", c, w[0], w[4])));
    problem_.state().set_conservative(c, to_conservative(w, settings().gas));
  }
  problem_.state_changed();
  problem_.initialise_turbulence();
  dual_time_.reset();
  steps_ = 0;
}

void Solver::set_dirichlet(std::function<Primitive(const Vector3&, double)> exact) {
  problem_.boundaries().set_dirichlet(std::move(exact));
}

void Solver::set_source(const std::function<State(const Vector3&)>& source) {
  problem_.spatial().set_source(source);
}

void Solver::set_face_grid_speeds(std::vector<double> speeds) {
  problem_.spatial().set_face_grid_speeds(std::move(speeds));
}

void Solver::set_wall_velocity(const std::string& patch, std::span<const Vector3> velocities) {
  problem_.boundaries().set_wall_velocity(patch, velocities);
}

void Solver::compute_residual(double t) {
  problem_.evaluate(t, settings().order);
}

SteadyResult Solver::solve_steady(const Monitor& monitor) {
  BFSI_REQUIRE(!moving_, core::LogicError("fv: a steady solve on a moving mesh (use dual time steps)"));
  return fv::solve_steady(problem_, time_, monitor);
}

double Solver::stable_time_step(double cfl) {
  compute_residual(time_);
  PseudoTimeOperator& op = problem_.pseudo_time();
  op.update(problem_.state(), problem_.boundaries(), problem_.spatial().grid_speeds(), time_, cfl, 0.0, 0.0);
  return op.smallest_time_step();
}

void Solver::step_explicit(double dt) {
  BFSI_REQUIRE(!moving_, core::LogicError("fv: explicit steps on a moving mesh (ALE needs dual time steps)"));
  rk3_step(problem_, time_, dt);
  time_ += dt;
  problem_.check_finite(problem_.residual_norms(), steps_, time_);
  ++steps_;
}

int Solver::step_dual_time(double dt, std::span<const Vector3> next_nodes, DualTimeWarmStart warm) {
  BFSI_REQUIRE(next_nodes.empty() || next_nodes.size() == static_cast<std::size_t>(mesh_.n_nodes()),
               core::LogicError(fmt::format("step_dual_time: {} node positions for a mesh of {} nodes",
                                            next_nodes.size(), mesh_.n_nodes())));
  if (next_nodes.empty() && !moving_) {
    const int inner = dual_time_.step(problem_, time_, dt, warm);
    time_ += dt;
    ++steps_;
    return inner;
  }
  std::vector<Vector3> current = mesh_.nodes();
  std::vector<double> swept = prepare_motion(dt, current, next_nodes);
  const int inner = dual_time_.step(problem_, time_, dt, warm);
  TimeLevels& levels = dual_time_.levels();
  levels.nodes_previous = std::move(current);
  levels.swept_previous = std::move(swept);
  time_ += dt;
  ++steps_;
  return inner;
}

void Solver::place_nodes(const std::vector<Vector3>& nodes) {
  std::vector<Vector3> old = mesh_.nodes();
  try {
    mesh_.set_nodes(nodes);
    problem_.mesh_moved();
  } catch (const std::runtime_error& e) {
    mesh_.set_nodes(std::move(old));
    problem_.mesh_moved();
    throw core::RuntimeError(fmt::format("fv: step {} (t = {:.6g}): {}", steps_ + 1, time_, e.what()));
  }
}

std::vector<double> Solver::prepare_motion(double dt, std::span<const Vector3> current, std::span<const Vector3> next) {
  TimeLevels& levels = dual_time_.levels();
  const auto n = static_cast<std::size_t>(mesh_.n_cells());
  if (levels.volume_current.size() != n) {
    // The integrator's V^n: the volumes before this first motion.
    levels.volume_current.resize(n);
    for (std::size_t c = 0; c < n; ++c) levels.volume_current[c] = mesh_.cell_volume(static_cast<Index>(c));
  }
  std::vector<double> swept = next.empty() ? std::vector<double>(static_cast<std::size_t>(mesh_.n_faces()), 0.0)
                                           : swept_volumes(mesh_, current, next);
  if (!next.empty()) place_nodes(std::vector<Vector3>(next.begin(), next.end()));
  moving_ = true;
  const BdfCoefficients bdf = bdf_coefficients(dt, levels.dt_previous, levels.has_previous());
  std::vector<double> speeds = dgcl_grid_speeds(mesh_, bdf, dt, swept, levels.swept_previous);
  BoundaryTable& table = problem_.boundaries();
  for (const mesh::Patch& patch : mesh_.patches()) {
    if (patch.n_faces == 0 || !table.no_slip(patch.first_face)) continue;
    table.set_wall_velocity(patch.name,
                            wall_face_velocities(mesh_, patch, bdf, dt, current, levels.nodes_previous, speeds));
  }
  problem_.spatial().set_face_grid_speeds(std::move(speeds));
  return swept;
}

StepSnapshot Solver::save_step() const {
  StepSnapshot s;
  s.time = time_;
  s.steps = steps_;
  s.discrete = problem_.save();
  s.levels = dual_time_.levels();
  s.nodes = mesh_.nodes();
  s.moving = moving_;
  const FaceSpeeds speeds = problem_.spatial().grid_speeds();
  s.grid_speeds.assign(speeds.speeds.begin(), speeds.speeds.end());
  s.wall_velocities = problem_.boundaries().wall_velocities();
  return s;
}

void Solver::restore_step(const StepSnapshot& snapshot) {
  if (!snapshot.nodes.empty() && snapshot.nodes != mesh_.nodes()) place_nodes(snapshot.nodes);
  moving_ = snapshot.moving;
  problem_.spatial().set_face_grid_speeds(snapshot.grid_speeds);
  if (!snapshot.wall_velocities.empty()) problem_.boundaries().set_wall_velocities(snapshot.wall_velocities);
  problem_.restore(snapshot.discrete);
  dual_time_.set_levels(snapshot.levels);
  time_ = snapshot.time;
  steps_ = snapshot.steps;
}

namespace {

constexpr const char* kMagic = "bfsi-fv-ckpt-v3";  // v3: io/checkpoint.hpp records with the size trailer

}  // namespace

void Solver::save(io::CheckpointWriter& w) const {
  const StepSnapshot s = save_step();
  const mesh::Mesh& m = mesh();
  w.integer(m.n_cells());
  w.integer(m.n_faces());
  w.integer(problem_.state().n_vars());
  w.real(reference_volume_);
  w.real(s.time);
  w.integer(s.steps);
  w.real(s.discrete.circulation);
  w.boolean(s.discrete.has_residual);
  w.reals(s.discrete.conservative);
  w.reals(s.discrete.residual.values.data());
  w.vectors(s.discrete.residual.pressure_force);
  w.vectors(s.discrete.residual.viscous_force);
  w.boolean(s.levels.has_previous());
  w.real(s.levels.dt_previous);
  if (s.levels.has_previous()) {
    w.reals(s.levels.previous);
    w.reals(s.levels.volume_previous);
    w.reals(s.levels.volume_current);
  }
  // A moving mesh: where it is, how it moves, and the motion of the previous step.
  w.boolean(s.moving);
  if (s.moving) {
    w.vectors(s.nodes);
    w.reals(s.grid_speeds);
    w.vectors(s.wall_velocities);
    w.boolean(!s.levels.nodes_previous.empty());
    if (!s.levels.nodes_previous.empty()) {
      w.vectors(s.levels.nodes_previous);
      w.reals(s.levels.swept_previous);
    }
  }
}

void Solver::load(io::CheckpointReader& r) {
  const mesh::Mesh& m = mesh();
  const std::int64_t cells = r.integer(), faces = r.integer(), vars = r.integer();
  const double volume = r.real();
  if (cells != m.n_cells() || faces != m.n_faces() || vars != problem_.state().n_vars() ||
      !(std::abs(volume - reference_volume_) <= 1e-12 * std::abs(volume))) {
    r.fail(
        fmt::format("the checkpoint was written for a mesh of {} cells and {} faces (volume {:.10g}); this case "
                    "has {} cells and {} faces (volume {:.10g})",
                    cells, faces, volume, m.n_cells(), m.n_faces(), reference_volume_));
  }
  StepSnapshot s;
  s.time = r.real();
  s.steps = static_cast<int>(r.integer());
  s.discrete.circulation = r.real();
  s.discrete.has_residual = r.boolean();
  const std::size_t n_values = problem_.state().conservative().data().size();
  const auto n_boundary = static_cast<std::size_t>(m.n_boundary_faces());
  const auto n_cells = static_cast<std::size_t>(m.n_cells());
  s.discrete.conservative = r.reals(n_values, "the flow");
  s.discrete.residual = problem_.spatial().make_residual(problem_.state().n_vars());
  s.discrete.residual.values.data() = r.reals(n_values, "the residual");
  s.discrete.residual.pressure_force = r.vectors(n_boundary, "the wall pressure forces");
  s.discrete.residual.viscous_force = r.vectors(n_boundary, "the wall viscous forces");
  const bool has_previous = r.boolean();
  s.levels.dt_previous = r.real();
  if (has_previous) {
    s.levels.previous = r.reals(n_values, "the previous time level");
    s.levels.volume_previous = r.reals(n_cells, "the previous cell volumes");
    s.levels.volume_current = r.reals(n_cells, "the cell volumes");
  }
  s.moving = r.boolean();
  s.nodes = m.nodes();
  if (s.moving) {
    const auto n_nodes = static_cast<std::size_t>(m.n_nodes());
    const auto n_faces = static_cast<std::size_t>(m.n_faces());
    s.nodes = r.vectors(n_nodes, "the mesh nodes");
    s.grid_speeds = r.reals(n_faces, "the grid speeds");
    s.wall_velocities = r.vectors(n_boundary, "the wall velocities");
    if (r.boolean()) {
      s.levels.nodes_previous = r.vectors(n_nodes, "the previous mesh nodes");
      s.levels.swept_previous = r.reals(n_faces, "the previous swept volumes");
    }
  }
  restore_step(s);
}

void Solver::write_checkpoint(const std::filesystem::path& file) const {
  io::CheckpointWriter w(file, kMagic);
  save(w);
  w.commit();
}

void Solver::read_checkpoint(const std::filesystem::path& file) {
  io::CheckpointReader r(file, kMagic, "a bfsi flow checkpoint");
  load(r);
}

void Solver::write_vtu(const std::filesystem::path& file) const {
  const mesh::Mesh& m = mesh();
  GradientField grad(m.n_cells(), kNumVars);
  problem_.spatial().gradients(problem_.state(), time_, grad);
  const IdealGas& gas = settings().gas;
  const Primitive& inf = freestream();
  const double speed = velocity(inf).norm();
  const double q = 0.5 * inf[0] * std::max(speed * speed, 1e-300);
  CellField rho{"density", 1, {}}, vel{"velocity", 3, {}}, p{"pressure", 1, {}}, t{"temperature", 1, {}},
      mach{"mach", 1, {}}, cp{"pressure_coefficient", 1, {}}, vort{"vorticity", 3, {}};
  for (CellField* field : {&rho, &vel, &p, &t, &mach, &cp, &vort})  // the fields add to the run's peak memory
    field->values.reserve(static_cast<std::size_t>(field->n_components) * static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Primitive w = primitive(c);
    rho.values.push_back(w[0]);
    for (int k = 1; k <= 3; ++k) vel.values.push_back(w[k]);
    p.values.push_back(w[4]);
    t.values.push_back(temperature(w, gas));
    mach.values.push_back(velocity(w).norm() / sound_speed(w, gas));
    cp.values.push_back((w[4] - inf[4]) / q);
    // omega = curl u from the velocity gradients (variables 1-3, directions 0-2).
    vort.values.push_back(grad(3, 1, c) - grad(2, 2, c));
    vort.values.push_back(grad(1, 2, c) - grad(3, 0, c));
    vort.values.push_back(grad(2, 0, c) - grad(1, 1, c));
  }
  std::vector<CellField> fields{std::move(rho),  std::move(vel), std::move(p),   std::move(t),
                                std::move(mach), std::move(cp),  std::move(vort)};
  if (const TurbulenceTransport* turbulence = problem_.turbulence()) {
    const bool k_epsilon = turbulence->settings().model == TurbulenceModel::k_epsilon;
    CellField mu_t{"eddy_viscosity", 1, {}}, k{"turbulent_kinetic_energy", 1, {}},
        omega{k_epsilon ? "turbulent_dissipation_rate" : "specific_dissipation_rate", 1, {}}, d{"wall_distance", 1, {}},
        f1{"sst_f1", 1, {}};
    const PrimitiveValues& w = problem_.state().primitive();
    for (Index c = 0; c < m.n_cells(); ++c) {
      mu_t.values.push_back(turbulence->eddy_viscosity()[static_cast<std::size_t>(c)]);
      k.values.push_back(w(TurbulenceTransport::kK, c));
      omega.values.push_back(w(TurbulenceTransport::kOmega, c));
      d.values.push_back(turbulence->wall_distance().distance(c));
      f1.values.push_back(turbulence->blending_f1(c));
    }
    for (CellField* field : {&mu_t, &k, &omega, &d}) fields.push_back(std::move(*field));
    if (!k_epsilon) fields.push_back(std::move(f1));
  }
  fv::write_vtu(file, m, std::move(fields));
}

}  // namespace bfsi::fluid::fv
