// The geometrically exact strip: assembly in the root frame, Newton inside generalized-alpha steps,
// load-stepped statics, and root reactions by summation of the nodal inertia and loads.
#include "structure/nonlinear_strip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/log.hpp"
#include "structure/cantilever_modes.hpp"

namespace bfsi::structure {

namespace {

using core::cross2;
using core::perp;
// k x u
double at(const std::vector<double>& values, std::size_t j) {
  return values.empty() ? 0.0 : values[j];
}

std::vector<double> blend(const std::vector<double>& a, const std::vector<double>& b, double wa, double wb) {
  if (a.empty() && b.empty()) return {};
  const std::size_t n = std::max(a.size(), b.size());
  std::vector<double> out(n);
  for (std::size_t j = 0; j < n; ++j) out[j] = wa * at(a, j) + wb * at(b, j);
  return out;
}

// wa * a + wb * b for loads and for base motions.
StripLoads blend(const StripLoads& a, const StripLoads& b, double wa, double wb) {
  StripLoads out;
  out.tangential = blend(a.tangential, b.tangential, wa, wb);
  out.normal = blend(a.normal, b.normal, wa, wb);
  out.pressure = blend(a.pressure, b.pressure, wa, wb);
  out.tip_force = wa * a.tip_force + wb * b.tip_force;
  return out;
}

BaseMotion blend(const BaseMotion& a, const BaseMotion& b, double wa, double wb) {
  BaseMotion out;
  out.acceleration = wa * a.acceleration + wb * b.acceleration;
  out.state_terms = wa * a.state_terms + wb * b.state_terms;
  out.angular_velocity = wa * a.angular_velocity + wb * b.angular_velocity;
  out.angular_acceleration = wa * a.angular_acceleration + wb * b.angular_acceleration;
  return out;
}

}  // namespace

NonlinearStrip::NonlinearStrip(const StripConfig& config) : config_(config) {
  config_.validate();
  n_elements_ = config_.n_segments;
  h_ = config_.length / n_elements_;
  stations_ = config_.stations();
  const int n_nodes = n_elements_ + 1;
  mass_diagonal_.assign(static_cast<std::size_t>(n_nodes), 0.0);
  mass_off_.assign(static_cast<std::size_t>(n_elements_), 0.0);
  length_diagonal_.assign(static_cast<std::size_t>(n_nodes), 0.0);
  length_off_.assign(static_cast<std::size_t>(n_elements_), 0.0);
  rotary_diagonal_.assign(static_cast<std::size_t>(n_nodes), 0.0);
  rotary_off_.assign(static_cast<std::size_t>(n_elements_), 0.0);
  // Two Gauss points integrate rhoA (linear in s) N_a N_b exactly.
  const double g = 0.5 / std::sqrt(3.0);
  for (int e = 0; e < n_elements_; ++e) {
    const auto k = static_cast<std::size_t>(e);
    const double s_mid = (e + 0.5) * h_;
    sections_.push_back({config_.EA(s_mid), config_.GA(s_mid), config_.EI(s_mid)});
    for (double xi : {0.5 - g, 0.5 + g}) {
      const double s = (e + xi) * h_;
      const double rho = config_.rhoA(s);
      // Rotary inertia rhoI = rhoA I/A = rhoA EI/EA (rectangular section: rhoA h^2/12).
      const double rho_i = rho * config_.EI(s) / config_.EA(s);
      const double na = 1.0 - xi, nb = xi, w = 0.5 * h_;
      mass_diagonal_[k] += w * rho * na * na;
      mass_diagonal_[k + 1] += w * rho * nb * nb;
      mass_off_[k] += w * rho * na * nb;
      rotary_diagonal_[k] += w * rho_i * na * na;
      rotary_diagonal_[k + 1] += w * rho_i * nb * nb;
      rotary_off_[k] += w * rho_i * na * nb;
    }
    length_diagonal_[k] += h_ / 3.0;
    length_diagonal_[k + 1] += h_ / 3.0;
    length_off_[k] += h_ / 6.0;
  }
  total_mass_ = 0.0;
  for (double m : mass_diagonal_) total_mass_ += m;
  for (double m : mass_off_) total_mass_ += 2.0 * m;
  rotary_inertia_ = 0.0;
  for (double m : rotary_diagonal_) rotary_inertia_ += m;
  for (double m : rotary_off_) rotary_inertia_ += 2.0 * m;

  // auto: Newmark, the trapezoidal rule of FlyingBody's body equations. Paired with that body,
  // generalized-alpha strips went unstable (the body's angular acceleration flipped sign each step).
  if (config_.integrator == StripIntegrator::automatic) config_.integrator = StripIntegrator::newmark;
  if (config_.integrator == StripIntegrator::newmark) {
    alpha_ = GeneralizedAlpha::newmark();
  } else {
    alpha_ = GeneralizedAlpha::from_rho_infinity(config_.rho_infinity);
  }
  StripConfig first = config_;
  first.model = StripModelKind::fe_modal;
  first.n_modes = 1;
  const double omega1 = fe_modes(first).omega[0];
  first_period_ = 2.0 * std::numbers::pi / omega1;
  const double zeta = config_.damping_ratio(0);
  if (zeta > 0.0) retardation_time_ = 2.0 * zeta / omega1;

  const int n_free = 3 * n_elements_;
  accepted_.d = Vector::Zero(n_free);
  for (int node = 1; node <= n_elements_; ++node)
    accepted_.d[3 * (node - 1)] = stations_[static_cast<std::size_t>(node)];
  accepted_.v = Vector::Zero(n_free);
  accepted_.a = Vector::Zero(n_free);
  finish(accepted_);
}

std::string NonlinearStrip::name() const {
  return fmt::format("geometrically exact beam, {} elements, {} integrator", n_elements_,
                     config_.integrator == StripIntegrator::newmark ? "newmark" : "generalized_alpha");
}

Vector2 NonlinearStrip::position(const Vector& d, int node) const {
  return node == 0 ? Vector2::Zero() : Vector2(d[3 * (node - 1)], d[3 * (node - 1) + 1]);
}
Vector2 NonlinearStrip::velocity(const Vector& v, int node) const {
  return position(v, node);
}
double NonlinearStrip::rotation(const Vector& d, int node) const {
  return node == 0 ? 0.0 : d[3 * (node - 1) + 2];
}

void NonlinearStrip::check_loads(const StripLoads& loads) const {
  const std::size_t n = stations_.size();
  for (const auto* values : {&loads.tangential, &loads.normal, &loads.pressure}) {
    BFSI_REQUIRE(values->empty() || values->size() == n,
                 core::LogicError(fmt::format("strip loads: {} values for {} stations", values->size(), n)));
  }
}

std::vector<Vector2> NonlinearStrip::external_forces(const Vector& d, const StripLoads& loads) const {
  const int n_nodes = n_elements_ + 1;
  std::vector<Vector2> force(static_cast<std::size_t>(n_nodes), Vector2::Zero());
  for (int e = 0; e < n_elements_; ++e) {
    const auto a = static_cast<std::size_t>(e), b = a + 1;
    const Vector2 fa(at(loads.tangential, a), at(loads.normal, a));
    const Vector2 fb(at(loads.tangential, b), at(loads.normal, b));
    // Consistent nodal forces of loads linear over the element: h (2 fa + fb)/6 and h (fa + 2 fb)/6.
    force[a] += (2.0 * fa + fb) * h_ / 6.0;
    force[b] += (fa + 2.0 * fb) * h_ / 6.0;
    if (!loads.pressure.empty()) {
      // Follower: p k x r' per unit reference length, i.e. p times the deformed length along the normal.
      const Vector2 normal_chord = perp(position(d, e + 1) - position(d, e));
      force[a] += (loads.pressure[a] / 3.0 + loads.pressure[b] / 6.0) * normal_chord;
      force[b] += (loads.pressure[a] / 6.0 + loads.pressure[b] / 3.0) * normal_chord;
    }
  }
  force.back() += loads.tip_force;
  return force;
}

void NonlinearStrip::assemble(const Evaluation& eval, Vector& residual, BandMatrix* jacobian) const {
  const Vector& d = *eval.d;
  const Vector& v = *eval.v;
  const Vector& acc = *eval.a;
  const int n_nodes = n_elements_ + 1;
  residual.setZero(3 * n_elements_);
  if (jacobian != nullptr) jacobian->set_zero();
  const double Om = eval.base.angular_velocity, al = eval.base.angular_acceleration;
  const Vector2& a0 = eval.base.acceleration;
  const double ca = eval.coefficient_a, cv = eval.coefficient_v, cd = eval.coefficient_d;
  const auto dof = [](int node, int component) { return 3 * (node - 1) + component; };

  // Inertia of the absolute acceleration a_rel + a0 + alpha k x r - Omega^2 r + 2 Omega k x v.
  Matrix2 Z;
  Z << 0.0, -1.0, 1.0, 0.0;
  const Matrix2 G = ca * Matrix2::Identity() + cd * (al * Z - Om * Om * Matrix2::Identity()) + cv * 2.0 * Om * Z;
  std::vector<Vector2> absolute(static_cast<std::size_t>(n_nodes));
  for (int b = 0; b < n_nodes; ++b) {
    const Vector2 r = position(d, b);
    absolute[static_cast<std::size_t>(b)] =
        position(acc, b) + a0 + al * perp(r) - Om * Om * r + 2.0 * Om * perp(velocity(v, b));
  }
  for (int a = 1; a < n_nodes; ++a) {
    for (int b = std::max(0, a - 1); b <= std::min(n_nodes - 1, a + 1); ++b) {
      const double m =
          b == a ? mass_diagonal_[static_cast<std::size_t>(a)] : mass_off_[static_cast<std::size_t>(std::min(a, b))];
      const Vector2 term = m * absolute[static_cast<std::size_t>(b)];
      residual[dof(a, 0)] += term.x();
      residual[dof(a, 1)] += term.y();
      if (jacobian != nullptr && b >= 1) {
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) jacobian->add(dof(a, i), dof(b, j), m * G(i, j));
        }
      }
    }
  }

  // Rotary inertia of the sections: rhoI (alpha + theta'').
  for (int a = 1; a < n_nodes; ++a) {
    for (int b = std::max(0, a - 1); b <= std::min(n_nodes - 1, a + 1); ++b) {
      const double m = b == a ? rotary_diagonal_[static_cast<std::size_t>(a)]
                              : rotary_off_[static_cast<std::size_t>(std::min(a, b))];
      residual[dof(a, 2)] += m * (rotation(acc, b) + al);
      if (jacobian != nullptr && b >= 1) jacobian->add(dof(a, 2), dof(b, 2), m * ca);
    }
  }

  // Elastic forces and Kelvin-Voigt damping of the strain rates.
  const double tau = retardation_time_;
  for (int e = 0; e < n_elements_; ++e) {
    const ReissnerElement element =
        reissner_element(position(d, e), rotation(d, e), position(d, e + 1), rotation(d, e + 1), h_,
                         sections_[static_cast<std::size_t>(e)], jacobian != nullptr);
    Vector6 force = element.force;
    Matrix6 damping = Matrix6::Zero();
    if (tau > 0.0) {
      // Bending only: M_d = tau EI dk/dt with k linear in the rotations, so the tangent is exact.
      const double c = tau * sections_[static_cast<std::size_t>(e)].EI / h_;
      const double rate = rotation(v, e + 1) - rotation(v, e);
      force[2] -= c * rate;
      force[5] += c * rate;
      damping(2, 2) = damping(5, 5) = c;
      damping(2, 5) = damping(5, 2) = -c;
    }
    for (int l = 0; l < 6; ++l) {
      const int node_l = e + l / 3;
      if (node_l == 0) continue;
      const int gl = dof(node_l, l % 3);
      residual[gl] += force[l];
      if (jacobian == nullptr) continue;
      for (int m = 0; m < 6; ++m) {
        const int node_m = e + m / 3;
        if (node_m == 0) continue;
        jacobian->add(gl, dof(node_m, m % 3), cd * element.stiffness(l, m) + cv * damping(l, m));
      }
    }
  }

  // External loads (and the load stiffness of the follower pressure).
  const std::vector<Vector2> external = external_forces(d, eval.loads);
  for (int a = 1; a < n_nodes; ++a) {
    residual[dof(a, 0)] -= external[static_cast<std::size_t>(a)].x();
    residual[dof(a, 1)] -= external[static_cast<std::size_t>(a)].y();
  }
  if (jacobian != nullptr && !eval.loads.pressure.empty()) {
    for (int e = 0; e < n_elements_; ++e) {
      const double pa = eval.loads.pressure[static_cast<std::size_t>(e)];
      const double pb = eval.loads.pressure[static_cast<std::size_t>(e) + 1];
      const double share[2] = {pa / 3.0 + pb / 6.0, pa / 6.0 + pb / 3.0};
      for (int row = 0; row < 2; ++row) {
        const int node_row = e + row;
        if (node_row == 0) continue;
        // F_row = share k x (r_b - r_a): dF/dr_b = share Z, dF/dr_a = -share Z.
        for (int col = 0; col < 2; ++col) {
          const int node_col = e + col;
          if (node_col == 0) continue;
          const double sign = col == 1 ? 1.0 : -1.0;
          for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 2; ++j) {
              jacobian->add(dof(node_row, i), dof(node_col, j), -cd * sign * share[row] * Z(i, j));
            }
          }
        }
      }
    }
  }
}

template <class Update>
int NonlinearStrip::newton(Vector& d, Update update) const {
  const int n = 3 * n_elements_;
  BandMatrix jacobian(n, 5);
  Vector residual(n);
  for (int iteration = 1; iteration <= config_.max_newton_iterations; ++iteration) {
    const Evaluation eval = update(d);
    assemble(eval, residual, &jacobian);
    if (!residual.allFinite()) return -1;
    Vector step = jacobian.solve(-residual);
    if (!step.allFinite()) return -1;
    // Limit the rotation increment to 0.5 rad (scaling the whole step) so that a large load step
    // cannot throw the iterate onto another branch.
    double largest_rotation = 0.0;
    for (int i = 2; i < n; i += 3) largest_rotation = std::max(largest_rotation, std::abs(step[i]));
    if (largest_rotation > 0.5) step *= 0.5 / largest_rotation;
    d += step;
    double translation = 0.0, rotation_step = 0.0;
    for (int i = 0; i < n; i += 3) {
      translation = std::max({translation, std::abs(step[i]), std::abs(step[i + 1])});
      rotation_step = std::max(rotation_step, std::abs(step[i + 2]));
    }
    if (translation > 10.0 * config_.length || rotation_step > 10.0) return -1;  // diverging
    if (translation <= config_.newton_tolerance * config_.length && rotation_step <= config_.newton_tolerance) {
      return iteration;
    }
  }
  return -1;
}

void NonlinearStrip::solve(double dt, const StripLoads& loads, const BaseMotion& base) {
  BFSI_REQUIRE(dt > 0.0 && std::isfinite(dt), core::LogicError(fmt::format("NonlinearStrip::solve: dt = {}", dt)));
  check_loads(loads);
  const State& start = accepted_;
  if (dt < kVanishingStep * first_period_) {
    // The start of a motion (FlyingBody's first, vanishing step): positions and velocities stay,
    // the accelerations become consistent with the new loads and base motion, M a = f_ext - f_int
    // - M (frame terms). Generalized-alpha's own update would leave them off by 1/(1 - alpha_m).
    const Vector zero = Vector::Zero(start.d.size());
    Evaluation eval;
    eval.d = &start.d;
    eval.v = &start.v;
    eval.a = &zero;
    eval.coefficient_a = 1.0;
    eval.coefficient_v = 0.0;
    eval.coefficient_d = 0.0;
    eval.base = base;
    eval.loads = loads;
    Vector residual;
    BandMatrix mass(static_cast<int>(start.d.size()), 5);
    assemble(eval, residual, &mass);
    trial_ = start;
    trial_.a = mass.solve(-residual);
    trial_.loads = loads;
    trial_.base = base;
    trial_.iterations = 1;
    finish(trial_);
    has_trial_ = true;
    return;
  }
  const GeneralizedAlpha& g = alpha_;
  const double af = g.alpha_f, am = g.alpha_m;
  Evaluation eval;
  // The base accelerations are part of the absolute acceleration (the inertia): at t_{n+1-alpha_m};
  // the rate (centripetal, Coriolis) and the base's state terms with the positions and velocities,
  // at t_{n+1-alpha_f}.
  eval.base = blend(base, start.base, 1.0 - am, am);
  const BaseMotion at_f = blend(base, start.base, 1.0 - af, af);
  eval.base.acceleration += at_f.state_terms - eval.base.state_terms;
  eval.base.state_terms = at_f.state_terms;
  eval.base.angular_velocity = at_f.angular_velocity;
  eval.loads = blend(loads, start.loads, 1.0 - af, af);
  eval.coefficient_a = (1.0 - am) / (g.beta * dt * dt);
  eval.coefficient_v = (1.0 - af) * g.gamma / (g.beta * dt);
  eval.coefficient_d = 1.0 - af;
  // Newmark: a1 = (d1 - d_pred) / (beta dt^2), v1 = v_n + dt ((1 - gamma) a_n + gamma a1).
  const Vector d_pred = start.d + dt * start.v + dt * dt * (0.5 - g.beta) * start.a;
  Vector d_eval, v_eval, a_eval, a1, v1;
  const auto update = [&](const Vector& d1) {
    a1 = (d1 - d_pred) / (g.beta * dt * dt);
    v1 = start.v + dt * ((1.0 - g.gamma) * start.a + g.gamma * a1);
    d_eval = (1.0 - af) * d1 + af * start.d;
    v_eval = (1.0 - af) * v1 + af * start.v;
    a_eval = (1.0 - am) * a1 + am * start.a;
    Evaluation out = eval;
    out.d = &d_eval;
    out.v = &v_eval;
    out.a = &a_eval;
    return out;
  };
  Vector d1 = start.d + dt * start.v + 0.5 * dt * dt * start.a;
  const int iterations = newton(d1, update);
  BFSI_REQUIRE(iterations > 0, core::RuntimeError(fmt::format(
                                   "nonlinear strip: Newton did not converge in {} iterations (dt = {} s); reduce "
                                   "the time step or raise strip.max_iterations",
                                   config_.max_newton_iterations, dt)));
  update(d1);
  trial_.d = d1;
  trial_.v = v1;
  trial_.a = a1;
  trial_.loads = loads;
  trial_.base = base;
  trial_.iterations = iterations;
  finish(trial_);
  has_trial_ = true;
}

void NonlinearStrip::set_time_integration(const GeneralizedAlpha& method) {
  config_.integrator = StripIntegrator::generalized_alpha;
  alpha_ = method;
}

void NonlinearStrip::accept() {
  if (has_trial_) accepted_ = trial_;
  has_trial_ = false;
}

void NonlinearStrip::save(io::CheckpointWriter& out) const {
  const State& s = accepted_;
  out.tag("nonlinear strip");
  out.integer(n_elements_);
  for (const Vector* v : {&s.d, &s.v, &s.a}) out.vector(*v);
  structure::save(out, s.loads);
  structure::save(out, s.base);
  structure::save(out, s.reaction);
  out.integer(s.iterations);
}

void NonlinearStrip::load(io::CheckpointReader& in) {
  in.read_tag("nonlinear strip");
  if (const auto n = in.integer(); n != n_elements_) {
    in.fail(fmt::format("the checkpoint's nonlinear strip has {} elements, this case's {}", n, n_elements_));
  }
  State s;
  const Eigen::Index n_dofs = 3 * static_cast<Eigen::Index>(n_elements_);
  for (Vector* v : {&s.d, &s.v, &s.a}) *v = in.vector(n_dofs, "the strip's degrees of freedom");
  structure::load(in, s.loads);
  structure::load(in, s.base);
  structure::load(in, s.reaction);
  s.iterations = static_cast<int>(in.integer());
  accepted_ = std::move(s);
  has_trial_ = false;
}

void NonlinearStrip::solve_static(const StripLoads& loads, const BaseMotion& base) {
  check_loads(loads);
  BaseMotion steady = base;
  const int n = 3 * n_elements_;
  const Vector zero = Vector::Zero(n);
  // Load stepping from the undeformed strip: lambda scales loads, a0, alpha and Omega^2.
  Vector d = Vector::Zero(n);
  for (int node = 1; node <= n_elements_; ++node) d[3 * (node - 1)] = stations_[static_cast<std::size_t>(node)];
  double lambda = 0.0, increment = 1.0;
  int iterations = 0;
  while (lambda < 1.0) {
    const double target = std::min(1.0, lambda + increment);
    Evaluation eval;
    eval.loads = blend(loads, StripLoads{}, target, 0.0);
    eval.base = blend(steady, BaseMotion{}, target, 0.0);
    eval.base.angular_velocity = base.angular_velocity * std::sqrt(target);
    eval.coefficient_d = 1.0;
    Vector trial = d;
    const auto update = [&](const Vector& current) {
      Evaluation out = eval;
      out.d = &current;
      out.v = &zero;
      out.a = &zero;
      return out;
    };
    const int used = newton(trial, update);
    if (used > 0) {
      d = trial;
      lambda = target;
      iterations = used;
      increment = std::min(2.0 * increment, 1.0);
    } else {
      increment *= 0.5;
      BFSI_REQUIRE(increment > 1e-4, core::RuntimeError(fmt::format(
                                         "nonlinear strip: no static equilibrium found beyond {:.4f} of the load "
                                         "(buckling or a load beyond the strip's capacity?)",
                                         lambda)));
    }
  }
  accepted_.d = d;
  accepted_.v = zero;
  accepted_.a = zero;
  accepted_.loads = loads;
  accepted_.base = base;
  accepted_.iterations = iterations;
  finish(accepted_);
  has_trial_ = false;
}

void NonlinearStrip::finish(State& state) const {
  // Reaction = sum over nodes of (f_ext - M a_abs), and its moment about the root.
  const int n_nodes = n_elements_ + 1;
  const std::vector<Vector2> external = external_forces(state.d, state.loads);
  const double Om = state.base.angular_velocity, al = state.base.angular_acceleration;
  std::vector<Vector2> absolute(static_cast<std::size_t>(n_nodes));
  for (int b = 0; b < n_nodes; ++b) {
    const Vector2 r = position(state.d, b);
    absolute[static_cast<std::size_t>(b)] = position(state.a, b) + state.base.acceleration + al * perp(r) -
                                            Om * Om * r + 2.0 * Om * perp(velocity(state.v, b));
  }
  RootReaction reaction;
  for (int a = 0; a < n_nodes; ++a) {
    Vector2 inertia = mass_diagonal_[static_cast<std::size_t>(a)] * absolute[static_cast<std::size_t>(a)];
    if (a > 0) inertia += mass_off_[static_cast<std::size_t>(a) - 1] * absolute[static_cast<std::size_t>(a) - 1];
    if (a + 1 < n_nodes) inertia += mass_off_[static_cast<std::size_t>(a)] * absolute[static_cast<std::size_t>(a) + 1];
    const Vector2 net = external[static_cast<std::size_t>(a)] - inertia;
    reaction.force += net;
    reaction.moment += cross2(position(state.d, a), net);
    double spin = rotary_diagonal_[static_cast<std::size_t>(a)] * (rotation(state.a, a) + al);
    if (a > 0) spin += rotary_off_[static_cast<std::size_t>(a) - 1] * (rotation(state.a, a - 1) + al);
    if (a + 1 < n_nodes) spin += rotary_off_[static_cast<std::size_t>(a)] * (rotation(state.a, a + 1) + al);
    reaction.moment -= spin;
  }
  state.reaction = reaction;
}

std::vector<Vector2> NonlinearStrip::positions() const {
  std::vector<Vector2> out;
  for (int a = 0; a <= n_elements_; ++a) out.push_back(position(current().d, a));
  return out;
}

std::vector<Vector2> NonlinearStrip::velocities() const {
  std::vector<Vector2> out;
  for (int a = 0; a <= n_elements_; ++a) out.push_back(velocity(current().v, a));
  return out;
}

std::vector<double> NonlinearStrip::rotations() const {
  std::vector<double> out;
  for (int a = 0; a <= n_elements_; ++a) out.push_back(rotation(current().d, a));
  return out;
}

std::vector<Vector3> NonlinearStrip::element_stresses() const {
  std::vector<Vector3> out;
  const Vector& d = current().d;
  for (int e = 0; e < n_elements_; ++e) {
    out.push_back(reissner_element(position(d, e), rotation(d, e), position(d, e + 1), rotation(d, e + 1), h_,
                                   sections_[static_cast<std::size_t>(e)], false)
                      .stress);
  }
  return out;
}

double NonlinearStrip::strain_energy() const {
  double energy = 0.0;
  const Vector& d = current().d;
  for (int e = 0; e < n_elements_; ++e) {
    energy += reissner_element(position(d, e), rotation(d, e), position(d, e + 1), rotation(d, e + 1), h_,
                               sections_[static_cast<std::size_t>(e)], false)
                  .energy;
  }
  return energy;
}

namespace {

// Sum over node pairs of M_ab f(u_a, w_b) for the tridiagonal consistent mass.
template <class F>
double mass_pairs(const std::vector<double>& diagonal, const std::vector<double>& off, int n_nodes, F f) {
  double sum = 0.0;
  for (int a = 0; a < n_nodes; ++a) {
    sum += diagonal[static_cast<std::size_t>(a)] * f(a, a);
    if (a + 1 < n_nodes) sum += off[static_cast<std::size_t>(a)] * (f(a, a + 1) + f(a + 1, a));
  }
  return sum;
}

}  // namespace

double NonlinearStrip::relative_kinetic_energy() const {
  const Vector& v = current().v;
  return 0.5 * mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1,
                          [&](int a, int b) { return velocity(v, a).dot(velocity(v, b)); }) +
         0.5 * mass_pairs(rotary_diagonal_, rotary_off_, n_elements_ + 1,
                          [&](int a, int b) { return rotation(v, a) * rotation(v, b); });
}

Vector2 NonlinearStrip::first_moment_of_mass() const {
  const Vector& d = current().d;
  return Vector2(
      mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1, [&](int, int b) { return position(d, b).x(); }),
      mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1, [&](int, int b) { return position(d, b).y(); }));
}

double NonlinearStrip::moment_of_inertia_about_root() const {
  const Vector& d = current().d;
  return mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1,
                    [&](int a, int b) { return position(d, a).dot(position(d, b)); }) +
         rotary_inertia_;
}

Vector2 NonlinearStrip::relative_linear_momentum() const {
  const Vector& v = current().v;
  return Vector2(
      mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1, [&](int, int b) { return velocity(v, b).x(); }),
      mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1, [&](int, int b) { return velocity(v, b).y(); }));
}

double NonlinearStrip::relative_angular_momentum() const {
  const Vector& d = current().d;
  const Vector& v = current().v;
  return mass_pairs(mass_diagonal_, mass_off_, n_elements_ + 1,
                    [&](int a, int b) { return cross2(position(d, a), velocity(v, b)); }) +
         mass_pairs(rotary_diagonal_, rotary_off_, n_elements_ + 1, [&](int, int b) { return rotation(v, b); });
}

}  // namespace bfsi::structure
