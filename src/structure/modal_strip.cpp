// The linear modal strip: generalised forces, modal time integration and root reactions.
#include "structure/modal_strip.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace bfsi::structure {

namespace {

using core::cross2;

// The value at station j of an optional per-station load (empty: zero).
double at(const std::vector<double>& values, std::size_t j) {
  return values.empty() ? 0.0 : values[j];
}

}  // namespace

ModalStrip::ModalStrip(ModeSet modes, ModalOptions options) : modes_(std::move(modes)), options_(std::move(options)) {
  const int n = modes_.n_modes();
  BFSI_REQUIRE(n >= 1 && modes_.n_stations() >= 2, core::LogicError("ModalStrip: needs modes and two stations"));
  BFSI_REQUIRE(options_.integrator == StripIntegrator::exact || options_.integrator == StripIntegrator::automatic ||
                   options_.integrator == StripIntegrator::generalized_alpha ||
                   options_.integrator == StripIntegrator::newmark,
               core::LogicError("ModalStrip: unknown integrator"));
  if (options_.integrator == StripIntegrator::automatic) options_.integrator = StripIntegrator::exact;
  alpha_ = options_.integrator == StripIntegrator::newmark ? GeneralizedAlpha::newmark()
                                                           : GeneralizedAlpha::from_rho_infinity(options_.rho_infinity);
  damping_.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto last = options_.damping_ratios.empty() ? 0 : static_cast<int>(options_.damping_ratios.size()) - 1;
    const double zeta =
        options_.damping_ratios.empty() ? 0.0 : options_.damping_ratios[static_cast<std::size_t>(std::min(i, last))];
    damping_[i] = 2.0 * zeta * modes_.omega[i];
  }
  set_modal_state(Vector::Zero(n), Vector::Zero(n));
}

std::string ModalStrip::name() const {
  return fmt::format("linear modal Euler-Bernoulli, {} {} modes, {} integrator", modes_.n_modes(), modes_.source,
                     to_string(options_.integrator));
}

void ModalStrip::check_loads(const StripLoads& loads) const {
  const std::size_t n = modes_.stations.size();
  for (const auto* values : {&loads.tangential, &loads.normal, &loads.pressure}) {
    BFSI_REQUIRE(values->empty() || values->size() == n,
                 core::LogicError(fmt::format("strip loads: {} values for {} stations", values->size(), n)));
  }
}

Vector ModalStrip::generalized_forces(const StripLoads& loads) const {
  check_loads(loads);
  const std::size_t n = modes_.stations.size();
  Vector f(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) f[static_cast<Eigen::Index>(j)] = at(loads.normal, j) + at(loads.pressure, j);
  return modes_.load * f + modes_.tip_shape * loads.tip_force.y();
}

void ModalStrip::set_modal_load(State& state, const StripLoads& loads, const BaseMotion& base) const {
  // q_base: the base accelerations (generalized-alpha: at t_{n+1-alpha_m}); the state terms of the
  // base acceleration go with the loads (at t_{n+1-alpha_f}).
  state.q_base = -modes_.participation * (base.acceleration.y() - base.state_terms.y()) -
                 modes_.rotation_participation * base.angular_acceleration;
  state.q = generalized_forces(loads) - modes_.participation * base.state_terms.y() + state.q_base;
  state.omega = base.angular_velocity;
  state.omega_sq = base.angular_velocity * base.angular_velocity;
}

void ModalStrip::finish(State& state, const StripLoads& loads, const BaseMotion& base) const {
  // External loads: trapezoidal resultant and the moment of piecewise-linear loads on the chords
  // between the deformed stations (the quadrature the flying body uses for the fluid impulse).
  const std::size_t n = modes_.stations.size();
  const Vector w = modes_.shape * state.x;
  Vector2 force = Vector2::Zero();
  double moment = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double h = modes_.stations[j + 1] - modes_.stations[j];
    const Vector2 fa(at(loads.tangential, j), at(loads.normal, j) + at(loads.pressure, j));
    const Vector2 fb(at(loads.tangential, j + 1), at(loads.normal, j + 1) + at(loads.pressure, j + 1));
    const Vector2 ra(modes_.stations[j], w[static_cast<Eigen::Index>(j)]);
    const Vector2 dr = Vector2(modes_.stations[j + 1], w[static_cast<Eigen::Index>(j) + 1]) - ra;
    const Vector2 df = fb - fa;
    force += 0.5 * h * (fa + fb);
    moment += h * (cross2(ra, fa) + 0.5 * (cross2(ra, df) + cross2(dr, fa)) + cross2(dr, df) / 3.0);
  }
  const Vector2 tip(modes_.length, modes_.tip_shape.dot(state.x));
  force += loads.tip_force;
  moment += cross2(tip, loads.tip_force);
  state.load_force = force;
  state.load_moment = moment;

  // Reaction = integral of (f - rhoA a_abs) and its moment, with a_abs = a0 + alpha k x r - Omega^2 r
  // + 2 Omega k x v_rel + a_rel for r = (s, w), v_rel = (0, w'), a_rel = (0, w''):
  //   F_x = F_ext,x - m a0_x + alpha S_y + Omega^2 S_x + 2 Omega p_y
  //   F_y = F_ext,y - m a0_y - alpha S_x + Omega^2 S_y - L . eta''
  //   M   = M_ext - S x a0 - alpha J - M . eta'' - Omega dJ/dt,  J = I_ss + eta . eta.
  const double sx = modes_.first_moment;
  const double sy = modes_.participation.dot(state.x);
  const double py = modes_.participation.dot(state.v);
  const double J = modes_.second_moment + state.x.squaredNorm();
  const double J_rate = 2.0 * state.x.dot(state.v);
  const double Om = base.angular_velocity, al = base.angular_acceleration;
  const Vector2& a0 = base.acceleration;
  RootReaction& r = state.reaction;
  r.force.x() = force.x() - modes_.mass * a0.x() + al * sy + Om * Om * sx + 2.0 * Om * py;
  r.force.y() = force.y() - modes_.mass * a0.y() - al * sx + Om * Om * sy - modes_.participation.dot(state.a);
  r.moment = moment - (sx * a0.y() - sy * a0.x()) - al * J - modes_.rotation_participation.dot(state.a) - Om * J_rate;
}

void ModalStrip::solve(double dt, const StripLoads& loads, const BaseMotion& base) {
  BFSI_REQUIRE(dt > 0.0 && std::isfinite(dt), core::LogicError(fmt::format("ModalStrip::solve: dt = {}", dt)));
  const int n = modes_.n_modes();
  trial_ = accepted_;
  set_modal_load(trial_, loads, base);
  // Mean of Omega^2 over the step for Omega linear in time.
  const double w0 = accepted_.omega, w1 = trial_.omega;
  const double omega_sq_mean = (w0 * w0 + w0 * w1 + w1 * w1) / 3.0;
  for (int i = 0; i < n; ++i) {
    const double k = modes_.omega[i] * modes_.omega[i] - omega_sq_mean;
    const double c = damping_[i];
    const ModalValue start{accepted_.x[i], accepted_.v[i], accepted_.a[i]};
    ModalValue end;
    if (options_.integrator == StripIntegrator::exact) {
      end = exact_step(exact_step_coefficients(k, c, dt), start, accepted_.q[i], trial_.q[i], k, c);
      // The acceleration of the equation at t_{n+1} itself (Omega at t_{n+1}).
      end.a = trial_.q[i] - c * end.v - (modes_.omega[i] * modes_.omega[i] - trial_.omega_sq) * end.x;
    } else if (dt < kVanishingStep * 2.0 * std::numbers::pi / modes_.omega[0]) {
      // The start of a motion: eta and eta' stay, eta'' becomes consistent with the new loads.
      end = ModalValue{start.x, start.v,
                       trial_.q[i] - c * start.v - (modes_.omega[i] * modes_.omega[i] - trial_.omega_sq) * start.x};
    } else {
      // The base acceleration is part of the inertia: at t_{n+1-alpha_m}; the loads and the stiffness
      // omega_i^2 - Omega^2 (Omega at each end, not the mean) at t_{n+1-alpha_f}.
      const double omega_i_sq = modes_.omega[i] * modes_.omega[i];
      ModalStepTerms terms;
      terms.q0 = accepted_.q[i] - accepted_.q_base[i];
      terms.q1 = trial_.q[i] - trial_.q_base[i];
      terms.b0 = accepted_.q_base[i];
      terms.b1 = trial_.q_base[i];
      terms.k0 = omega_i_sq - accepted_.omega_sq;
      terms.k1 = omega_i_sq - trial_.omega_sq;
      terms.c = c;
      end = generalized_alpha_step(alpha_, start, terms, dt);
    }
    trial_.x[i] = end.x;
    trial_.v[i] = end.v;
    trial_.a[i] = end.a;
  }
  finish(trial_, loads, base);
  has_trial_ = true;
}

void ModalStrip::accept() {
  if (has_trial_) accepted_ = trial_;
  has_trial_ = false;
}

void ModalStrip::save(io::CheckpointWriter& out) const {
  const State& s = accepted_;
  out.tag("modal strip");
  for (const Vector* v : {&s.x, &s.v, &s.a, &s.q, &s.q_base}) out.vector(*v);
  out.real(s.omega_sq);
  out.real(s.omega);
  out.vector2(s.load_force);
  out.real(s.load_moment);
  structure::save(out, s.reaction);
}

void ModalStrip::load(io::CheckpointReader& in) {
  in.read_tag("modal strip");
  State s;
  const Eigen::Index n_modes = modes_.omega.size();
  for (Vector* v : {&s.x, &s.v, &s.a}) *v = in.vector(n_modes, "the strip's modal coordinates");
  for (Vector* v : {&s.q, &s.q_base}) *v = in.vector();
  s.omega_sq = in.real();
  s.omega = in.real();
  s.load_force = in.vector2();
  s.load_moment = in.real();
  structure::load(in, s.reaction);
  accepted_ = std::move(s);
  has_trial_ = false;
}

void ModalStrip::set_time_integration(const GeneralizedAlpha& method) {
  options_.integrator = StripIntegrator::generalized_alpha;
  alpha_ = method;
}

void ModalStrip::solve_static(const StripLoads& loads, const BaseMotion& base) {
  State state = accepted_;
  set_modal_load(state, loads, base);
  for (int i = 0; i < modes_.n_modes(); ++i) {
    const double k = modes_.omega[i] * modes_.omega[i] - state.omega_sq;
    BFSI_REQUIRE(k > 0.0, core::RuntimeError(fmt::format("strip: no static equilibrium, the root rate {} rad/s "
                                                         "exceeds the frequency {} rad/s of mode {}",
                                                         state.omega, modes_.omega[i], i + 1)));
    state.x[i] = state.q[i] / k;
  }
  state.v.setZero();
  state.a.setZero();
  finish(state, loads, base);
  accepted_ = state;
  has_trial_ = false;
}

void ModalStrip::set_modal_state(const Vector& displacement, const Vector& velocity) {
  const int n = modes_.n_modes();
  BFSI_REQUIRE(displacement.size() == n && velocity.size() == n,
               core::LogicError("ModalStrip::set_modal_state: one value per mode"));
  State state;
  state.x = displacement;
  state.v = velocity;
  state.q = Vector::Zero(n);
  state.q_base = Vector::Zero(n);
  state.a = -damping_.cwiseProduct(velocity) - modes_.omega.cwiseAbs2().cwiseProduct(displacement);
  finish(state, StripLoads{}, BaseMotion{});
  accepted_ = state;
  has_trial_ = false;
}

std::vector<Vector2> ModalStrip::positions() const {
  const Vector w = modes_.shape * current().x;
  std::vector<Vector2> points(modes_.stations.size());
  for (std::size_t j = 0; j < points.size(); ++j)
    points[j] = Vector2(modes_.stations[j], w[static_cast<Eigen::Index>(j)]);
  return points;
}

std::vector<Vector2> ModalStrip::velocities() const {
  const Vector w = modes_.shape * current().v;
  std::vector<Vector2> points(modes_.stations.size());
  for (std::size_t j = 0; j < points.size(); ++j) points[j] = Vector2(0.0, w[static_cast<Eigen::Index>(j)]);
  return points;
}

double ModalStrip::relative_kinetic_energy() const {
  return 0.5 * current().v.squaredNorm();
}

double ModalStrip::strain_energy() const {
  return 0.5 * modes_.omega.cwiseAbs2().dot(current().x.cwiseAbs2());
}

Vector2 ModalStrip::first_moment_of_mass() const {
  return Vector2(modes_.first_moment, modes_.participation.dot(current().x));
}

double ModalStrip::moment_of_inertia_about_root() const {
  return modes_.second_moment + current().x.squaredNorm();
}

Vector2 ModalStrip::relative_linear_momentum() const {
  return Vector2(0.0, modes_.participation.dot(current().v));
}

double ModalStrip::relative_angular_momentum() const {
  return modes_.rotation_participation.dot(current().v);
}

}  // namespace bfsi::structure
