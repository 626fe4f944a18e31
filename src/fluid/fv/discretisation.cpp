// The semi-discrete flow problem: evaluation, implicit updates, loads.
#include "fluid/fv/discretisation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mesh/quality.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bfsi::fluid::fv {

namespace {

/// Cell c, where it is, and why it is invalid.
std::string invalid_cell(const mesh::Mesh& mesh, Index c) {
  const Vector3 x = mesh.cell_centre(c);
  return fmt::format(
      "cell {} at ({:.6g}, {:.6g}, {:.6g}) is not a closed, positive element (volume {:.3g}, "
      "|sum of face areas| / area {:.3g})",
      c, x.x(), x.y(), x.z(), mesh.cell_volume(c), mesh::closure_error(mesh, c));
}

void check_cells_closed(const mesh::Mesh& mesh) {
  // An invalid element (inverted, or one that overlaps another) leaves its faces' area vectors with
  // a non-zero sum; the fluxes of such a cell do not balance and a solve would diverge there.
  const Index c = mesh::first_invalid_cell(mesh);
  if (c < 0) return;
  throw core::InputError(
      fmt::format("mesh: {}; the mesh is invalid there (`bfsi mesh` reports its quality)", invalid_cell(mesh, c)));
}

int thread_count(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_max_threads();
#else
  (void)requested;
  return 1;
#endif
}

}  // namespace

Discretisation::Discretisation(const mesh::Mesh& mesh, Settings settings)
    : mesh_(mesh),
      settings_(std::move(settings)),
      threads_(thread_count(settings_.threads)),
      freestream_(settings_.freestream.primitive(settings_.gas)),
      state_(mesh.n_cells(), kNumVars + settings_.turbulence.n_vars()) {
  check_cells_closed(mesh_);
  boundaries_ = std::make_unique<BoundaryTable>(mesh_, settings_, freestream_);
  spatial_ = std::make_unique<SpatialResidual>(mesh_, settings_, *boundaries_, freestream_, threads_);
  pseudo_time_ = std::make_unique<PseudoTimeOperator>(mesh_, settings_, freestream_, threads_);
  pseudo_solver_ = make_pseudo_time_solver(mesh_, settings_, freestream_, threads_);
  if (settings_.turbulence.enabled()) {
    turbulence_ = std::make_unique<TurbulenceTransport>(mesh_, settings_, *boundaries_, freestream_, threads_);
    turbulence_gradients_ = GradientField(mesh_.n_cells(), kNumVars);
    spatial_->set_eddy_viscosity(turbulence_->eddy_viscosity(), settings_.turbulence.prandtl);
    pseudo_time_->set_eddy_viscosity(turbulence_->eddy_viscosity());
    spatial_->set_wall_viscosity(turbulence_->wall_viscosity());
  }
  residual_ = spatial_->make_residual(state_.n_vars());
  load_patches_ = load_patch_names(settings_);
  for (const std::string& p : load_patches_) (void)mesh_.patch(p);  // throws with the list of patches
}

void Discretisation::mesh_moved() {
  const Index c = mesh::first_invalid_cell(mesh_);
  if (c >= 0) {
    throw core::RuntimeError(fmt::format(
        "fv: after the mesh motion {}; the mesh cannot follow this motion (re-mesh it, or move it in smaller steps)",
        invalid_cell(mesh_, c)));
  }
  spatial_->mesh_moved();
  if (turbulence_) turbulence_->mesh_moved();
}

void Discretisation::set_circulation(double gamma) {
  circulation_ = gamma;
  boundaries_->set_circulation(gamma);
}

void Discretisation::evaluate(double t, int order) {
  if (settings_.farfield_vortex && mesh_.dim() == 2 && loads_valid_) {
    // The vortex of the lift of the last evaluation (lagged by one evaluation, like the loads):
    // Gamma = C_L V A_ref / 2.
    set_circulation(0.5 * coefficients(loads()).lift * velocity(freestream_).norm() * settings_.reference_area);
  }
  if (turbulence_) {
    // The eddy viscosity of this state first (so that a restored state gives the same residual).
    spatial_->gradients(state_, t, turbulence_gradients_);
    turbulence_->prepare(state_, turbulence_gradients_);
  }
  spatial_->evaluate(state_, t, order, residual_);
  if (turbulence_) turbulence_->assemble(state_, spatial_->mass_fluxes(), residual_.values, order);
  loads_valid_ = true;
}

void Discretisation::initialise_turbulence() {
  if (!turbulence_) return;
  turbulence_->initialise(state_);
  state_changed();
}

Index Discretisation::begin_physical_step(const PhysicalStep& step) {
  return turbulence_ ? turbulence_->begin_physical_step(step) : 0;
}

void Discretisation::end_physical_step() {
  if (turbulence_) turbulence_->end_physical_step();
}

ResidualNorms Discretisation::residual_norms() const {
  // Serial sums in cell order: the norms, and so the convergence decisions, do not depend on the
  // number of threads. (A decomposed mesh reduces them over the ranks here.)
  ResidualNorms norms;
  const Index n = state_.n_owned();
  for (int k = 0; k < kNumVars; ++k) {
    double sum = 0.0;
    for (Index c = 0; c < n; ++c) {
      const double r = residual_.values(k, c) / mesh_.cell_volume(c);
      sum += r * r;
    }
    norms.rms[static_cast<std::size_t>(k)] = std::sqrt(sum / static_cast<double>(n));
  }
  return norms;
}

void Discretisation::check_finite(const ResidualNorms& norms, int iteration, double time) const {
  for (double r : norms.rms) {
    if (std::isfinite(r)) continue;
    Index worst = 0;
    for (Index c = 0; c < mesh_.n_cells(); ++c) {
      if (!std::isfinite(residual_.values(0, c))) {
        worst = c;
        break;
      }
    }
    const Vector3 x = mesh_.cell_centre(worst);
    throw core::RuntimeError(
        fmt::format("fv: diverged at iteration {}, t = {} s: residual is not finite at cell {} "
                    "(x = {:.4g}, {:.4g}, {:.4g}); lower the CFL number or start at first order",
                    iteration, time, worst, x.x(), x.y(), x.z()));
  }
}

int Discretisation::implicit_update(double t, int order, const std::vector<State>& rhs, double cfl, double physical_dt,
                                    double physical_coefficient) {
  pseudo_time_->update(state_, *boundaries_, spatial_->grid_speeds(), t, cfl, physical_dt, physical_coefficient);
  const ImplicitStep step{state_, t, order, *pseudo_time_, *boundaries_, *spatial_, residual_};
  std::vector<State> du;
  linear_iterations_ += pseudo_solver_->solve(step, rhs, du);
  const int damped = apply_update(du);
  if (turbulence_) {
    turbulence_->update(state_, *pseudo_time_);
    state_changed();
  }
  return damped;
}

int Discretisation::apply_update(const std::vector<State>& du) {
  // Each cell takes the update scaled so that density and pressure change by at most 20 % (the
  // start-up transient of a large pseudo-time step), halved further if it is still unphysical.
  constexpr double kMaxChange = 0.2;
  int damped = 0;
  const IdealGas& gas = settings_.gas;
  for (Index c = 0; c < mesh_.n_cells(); ++c) {
    const State u = state_.conservative(c);
    const State& d = du[static_cast<std::size_t>(c)];
    const Primitive w = state_.primitive(c);
    double alpha = 1.0;
    State next = u + d;
    Primitive wn = to_primitive(next, gas);
    const double change = std::max(std::abs(wn[0] - w[0]) / w[0], std::abs(wn[4] - w[4]) / w[4]);
    if (!(change <= kMaxChange)) {
      alpha = std::isfinite(change) ? kMaxChange / change : 0.5;
      next = u + alpha * d;
      wn = to_primitive(next, gas);
      ++damped;
    }
    for (int halvings = 0; !physical(wn) && halvings < 12; ++halvings) {
      alpha *= 0.5;
      next = u + alpha * d;
      wn = to_primitive(next, gas);
    }
    if (!physical(wn)) next = u;
    state_.set_conservative(c, next);
  }
  state_changed();
  return damped;
}

void Discretisation::restore(const Snapshot& snapshot) {
  BFSI_REQUIRE(snapshot.conservative.size() == state_.conservative().data().size(),
               core::LogicError(fmt::format("a snapshot of {} values for a state of {}", snapshot.conservative.size(),
                                            state_.conservative().data().size())));
  state_.conservative().data() = snapshot.conservative;
  state_changed();
  residual_ = snapshot.residual;
  loads_valid_ = snapshot.has_residual;
  set_circulation(snapshot.circulation);
}

std::vector<PatchLoads> Discretisation::loads() const {
  return patch_loads(mesh_, residual_, load_patches_, settings_.moment_point);
}

Coefficients Discretisation::coefficients(const std::vector<PatchLoads>& loads) const {
  return load_coefficients(loads, settings_, freestream_);
}

}  // namespace bfsi::fluid::fv
