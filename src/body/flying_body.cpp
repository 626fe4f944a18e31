// The flying body: rigid body + clamped strips, one generalized-alpha step by Newton on the body accelerations.
#include "body/flying_body.hpp"

#include <fmt/format.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/strings.hpp"

namespace bfsi::body {
namespace {

Matrix2 rotation2(double angle) {
  Matrix2 r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

using core::cross2;
using core::perp;

/// Forward-difference Jacobian of f at x (f(x) = fx given), step h = relative_step max(|x|_inf, 1).
template <class Function>
Eigen::MatrixXd difference_jacobian(const Function& f, const Eigen::VectorXd& x, const Eigen::VectorXd& fx,
                                    double relative_step) {
  Eigen::MatrixXd jacobian(fx.size(), x.size());
  const double h = relative_step * std::max(x.lpNorm<Eigen::Infinity>(), 1.0);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd shifted = x;
    shifted(i) += h;
    jacobian.col(i) = (f(shifted) - fx) / h;
  }
  return jacobian;
}

structure::StripLoads zero_loads(const structure::StripModel& strip) {
  const std::size_t n = strip.stations().size();
  structure::StripLoads loads;
  loads.tangential.assign(n, 0.0);
  loads.normal.assign(n, 0.0);
  return loads;
}

}  // namespace

structure::GeneralizedAlpha flying_body_scheme(double rho_infinity) {
  BFSI_REQUIRE(rho_infinity >= 0.0 && rho_infinity <= 1.0,
               core::InputError(fmt::format("body.rho_inf = {} must be in [0, 1]", rho_infinity)));
  return rho_infinity == 1.0 ? structure::GeneralizedAlpha::newmark()
                             : structure::GeneralizedAlpha::from_rho_infinity(rho_infinity);
}

structure::RootReaction integrate_strip_loads(const std::vector<double>& stations, const std::vector<Vector2>& points,
                                              const structure::StripLoads& loads) {
  const std::size_t n = stations.size();
  BFSI_REQUIRE(
      points.size() == n && loads.tangential.size() == n && loads.normal.size() == n &&
          (loads.pressure.empty() || loads.pressure.size() == n),
      core::LogicError(fmt::format("strip loads: {} stations, {} points, {} + {} + {} load values", n, points.size(),
                                   loads.tangential.size(), loads.normal.size(), loads.pressure.size())));
  // Load per unit length at each station; a follower pressure acts along the deformed normal k x t
  // (tangent by differences of the station positions).
  std::vector<Vector2> load(n);
  for (std::size_t i = 0; i < n; ++i) {
    load[i] = Vector2(loads.tangential[i], loads.normal[i]);
    if (!loads.pressure.empty() && n > 1) {
      const Vector2 tangent = points[std::min(i + 1, n - 1)] - points[i > 0 ? i - 1 : 0];
      if (tangent.norm() > 0.0) load[i] += loads.pressure[i] * perp(tangent.normalized());
    }
  }
  structure::RootReaction total;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = stations[i + 1] - stations[i];
    const Vector2& fa = load[i];
    const Vector2 df = load[i + 1] - fa;
    const Vector2& ra = points[i];
    const Vector2 dr = points[i + 1] - ra;
    total.force += h * (fa + 0.5 * df);
    // integral over the segment of (ra + t dr) x (fa + t df), t in [0, 1], times h
    total.moment += h * (cross2(ra, fa) + 0.5 * (cross2(ra, df) + cross2(dr, fa)) + cross2(dr, df) / 3.0);
  }
  if (n > 0) {
    total.force += loads.tip_force;
    total.moment += cross2(points.back(), loads.tip_force);
  }
  return total;
}

Vector2 FlyingBody::moment_arm(const BodyState& state) const {
  // Moments are taken about the inertial origin, or about the fixed CG of a pitching or fixed body
  // (where the pivot's force has no moment).
  if (body_.motion() == BodyMotion::pitch || body_.motion() == BodyMotion::fixed) return Vector2::Zero();
  return state.position.head<2>();
}

FlyingBody::StripRoot FlyingBody::strip_root(std::size_t j, const BodyState& state) const {
  StripRoot root;
  root.arm = rotation2(state.pitch) * clamps_[j].point;
  root.rotation = rotation2(state.pitch + clamps_[j].direction);
  root.position = moment_arm(state) + root.arm;
  root.velocity = state.velocity.head<2>() + state.angular_velocity.z() * perp(root.arm);
  return root;
}

structure::BaseMotion FlyingBody::base_motion(const StripRoot& root, const Vector2& cg_acceleration, double rate,
                                              double alpha) const {
  structure::BaseMotion base;
  base.state_terms = root.rotation.transpose() * (-rate * rate * root.arm - body_.gravity().head<2>());
  base.acceleration = root.rotation.transpose() * (cg_acceleration + alpha * perp(root.arm)) + base.state_terms;
  base.angular_velocity = rate;
  base.angular_acceleration = alpha;
  return base;
}

struct FlyingBody::Kinematics {
  BodyState state;
};

FlyingBody::FlyingBody(RigidBody body, std::vector<Clamp> clamps,
                       std::vector<std::unique_ptr<structure::StripModel>> strips, FlyingBodySettings settings)
    : body_(std::move(body)),
      clamps_(std::move(clamps)),
      strips_(std::move(strips)),
      settings_(settings),
      scheme_(flying_body_scheme(settings.rho_infinity)) {
  BFSI_REQUIRE(body_.motion() != BodyMotion::six_dof || strips_.empty(),
               core::InputError("body.motion = \"6dof\" cannot carry strips: the strip models are planar; use "
                                "\"pitch\" or \"planar\""));
  BFSI_REQUIRE(clamps_.size() == strips_.size(),
               core::InputError(fmt::format("flying body: {} clamps for {} strips; give one [[body.clamp]] per strip",
                                            clamps_.size(), strips_.size())));
  for (const auto& strip : strips_) {
    BFSI_REQUIRE(strip != nullptr, core::LogicError("flying body: null strip"));
    strip->set_time_integration(scheme_);
  }
  n_unknowns_ = n_dofs(body_.motion());  // 1 (pitch), 3 (planar) or 0 (fixed)
  loads_n_.body = body_.accepted_loads();
  for (const auto& strip : strips_) loads_n_.strips.push_back(zero_loads(*strip));
  loads_trial_ = loads_n_;
  start_accelerations();
}

void FlyingBody::set_accepted_loads(const FlyingBodyLoads& loads) {
  loads_n_ = loads;
  if (loads_n_.strips.empty()) {
    for (const auto& strip : strips_) loads_n_.strips.push_back(zero_loads(*strip));
  }
  BFSI_REQUIRE(loads_n_.strips.size() == strips_.size(),
               core::LogicError("FlyingBody::set_accepted_loads: one StripLoads per strip"));
  body_.set_accepted_loads(loads_n_.body);
  loads_trial_ = loads_n_;
  start_accelerations();
}

namespace {

void save_loads(io::CheckpointWriter& out, const FlyingBodyLoads& loads) {
  save(out, loads.body);
  out.integer(static_cast<std::int64_t>(loads.strips.size()));
  for (const structure::StripLoads& strip : loads.strips) structure::save(out, strip);
  out.boolean(loads.strip_loads_inertial);
}

void load_loads(io::CheckpointReader& in, FlyingBodyLoads& loads, std::size_t n_strips) {
  load(in, loads.body);
  if (const auto n = in.integer(); n != static_cast<std::int64_t>(n_strips)) {
    in.fail(fmt::format("the checkpoint holds loads of {} strips, this case has {}", n, n_strips));
  }
  loads.strips.assign(n_strips, {});
  for (structure::StripLoads& strip : loads.strips) structure::load(in, strip);
  loads.strip_loads_inertial = in.boolean();
}

}  // namespace

void FlyingBody::save(io::CheckpointWriter& out) const {
  out.tag("flying body");
  out.integer(static_cast<std::int64_t>(strips_.size()));
  body_.save(out);
  for (const auto& strip : strips_) strip->save(out);
  save_loads(out, loads_n_);
  save_loads(out, loads_trial_);
  for (const Resultants* r : {&external_n_, &filtered_n_, &filtered_trial_}) {
    out.vector2(r->force);
    out.real(r->moment);
  }
  out.vector2(invariants_n_.linear_momentum);
  for (double v :
       {invariants_n_.angular_momentum, invariants_n_.kinetic_energy, invariants_n_.strain_energy,
        invariants_n_.potential_energy, velocity_scale_, rate_scale_, velocity_floor_, rate_floor_, last_residual_}) {
    out.real(v);
  }
  out.boolean(fresh_);
  out.integer(last_iterations_);
}

void FlyingBody::load(io::CheckpointReader& in) {
  in.read_tag("flying body");
  if (const auto n = in.integer(); n != static_cast<std::int64_t>(strips_.size())) {
    in.fail(fmt::format("the checkpoint's body carries {} strips, this case's {}", n, strips_.size()));
  }
  body_.load(in);
  for (auto& strip : strips_) strip->load(in);
  load_loads(in, loads_n_, strips_.size());
  load_loads(in, loads_trial_, strips_.size());
  for (Resultants* r : {&external_n_, &filtered_n_, &filtered_trial_}) {
    r->force = in.vector2();
    r->moment = in.real();
  }
  invariants_n_.linear_momentum = in.vector2();
  for (double* v : {&invariants_n_.angular_momentum, &invariants_n_.kinetic_energy, &invariants_n_.strain_energy,
                    &invariants_n_.potential_energy, &velocity_scale_, &rate_scale_, &velocity_floor_, &rate_floor_,
                    &last_residual_}) {
    *v = in.real();
  }
  fresh_ = in.boolean();
  last_iterations_ = static_cast<int>(in.integer());
}

void FlyingBody::start_accelerations() {
  // Accelerations at t0 consistent with the strips' reactions: m_b a = F + m_b g + sum R_j,
  // I_b alpha = M + sum (M_j + c_j x R_j), each R_j from a strip solve over a vanishing step
  // (its inertia answers the base acceleration at once). Without this the trapezoidal rule would
  // carry a spurious alternating acceleration from the start; with them F*_0 = F_0.
  external_n_ = external_resultants(body_.accepted_state(), loads_n_);
  filtered_n_ = external_n_;
  invariants_n_ = invariants_of(body_.accepted_state());
  fresh_ = true;
  if (strips_.empty()) return;
  const BodyState& s0 = body_.accepted_state();
  const double epsilon = 1e-7;
  if (n_unknowns_ == 0) {
    // A fixed body: the strips accept a vanishing step at rest, which makes the loads at t0 theirs.
    for (std::size_t j = 0; j < strips_.size(); ++j) {
      strips_[j]->solve(epsilon, root_frame_loads(j, s0, loads_n_),
                        base_motion(strip_root(j, s0), Vector2::Zero(), 0.0, 0.0));
      strips_[j]->accept();
    }
    external_n_ = external_resultants(s0, loads_n_);
    filtered_n_ = external_n_;
    invariants_n_ = invariants_of(s0);
    return;
  }
  const Vector2 gravity = body_.gravity().head<2>();
  const double rate = s0.angular_velocity.z();
  const auto balance = [&](const Eigen::VectorXd& x) {
    const Vector2 cg_acceleration = n_unknowns_ == 3 ? Vector2(x(0), x(1)) : Vector2::Zero();
    const double alpha = x(n_unknowns_ - 1);
    Vector2 force = loads_n_.body.force.head<2>() + body_.properties().mass * gravity;
    double moment = loads_n_.body.moment.z();
    for (std::size_t j = 0; j < strips_.size(); ++j) {
      const StripRoot root = strip_root(j, s0);
      strips_[j]->solve(epsilon, root_frame_loads(j, s0, loads_n_), base_motion(root, cg_acceleration, rate, alpha));
      const structure::RootReaction reaction = strips_[j]->root_reaction();
      const Vector2 reaction_force = root.rotation * reaction.force;
      force += reaction_force;
      moment += reaction.moment + cross2(root.arm, reaction_force);
    }
    Eigen::VectorXd balanced(n_unknowns_);
    if (n_unknowns_ == 3) balanced.head<2>() = force / body_.properties().mass;
    balanced(n_unknowns_ - 1) = moment / body_.properties().inertia(2, 2);
    return Eigen::VectorXd(x - balanced);
  };
  // The balance is affine in the accelerations: one Newton step with a difference Jacobian, twice.
  Eigen::VectorXd x(n_unknowns_);
  if (n_unknowns_ == 3) x.head<2>() = s0.acceleration.head<2>();
  x(n_unknowns_ - 1) = s0.angular_acceleration.z();
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::VectorXd r = balance(x);
    x -= difference_jacobian(balance, x, r, 1e-3).partialPivLu().solve(r);
  }
  const Vector3 linear = n_unknowns_ == 3 ? Vector3(x(0), x(1), 0.0) : Vector3::Zero();
  body_.set_accepted_accelerations(linear, Vector3(0.0, 0.0, x(n_unknowns_ - 1)));
  // The strips accept the vanishing step at the consistent accelerations: their accepted base
  // motion and loads are then the body's at t0 (a strip starts with none; a first step ramping the
  // rate from 0 to w0 would be wrong), at the cost of a state advanced by 1e-7 s.
  balance(x);
  for (auto& strip : strips_) strip->accept();
  external_n_ = external_resultants(body_.accepted_state(), loads_n_);
  filtered_n_ = external_n_;
  invariants_n_ = invariants_of(body_.accepted_state());
}

FlyingBody::Kinematics FlyingBody::kinematics_from(const Eigen::VectorXd& accelerations, double dt) const {
  const BodyState& s0 = body_.accepted_state();
  Kinematics k{s0};
  BodyState& s1 = k.state;
  s1.time = s0.time + dt;
  // Newmark's relations: u1 = u0 + h v0 + h^2 [(1/2 - beta) a0 + beta a1], v1 = v0 + h [(1 - gamma) a0 + gamma a1].
  const double beta = scheme_.beta, gamma = scheme_.gamma;
  if (body_.motion() == BodyMotion::planar) {
    s1.acceleration = Vector3(accelerations(0), accelerations(1), 0.0);
    s1.velocity = s0.velocity + dt * ((1.0 - gamma) * s0.acceleration + gamma * s1.acceleration);
    s1.position = s0.position + dt * s0.velocity + dt * dt * ((0.5 - beta) * s0.acceleration + beta * s1.acceleration);
  }
  const double alpha = accelerations(n_unknowns_ - 1);
  const double alpha0 = s0.angular_acceleration.z();
  s1.angular_acceleration = Vector3(0.0, 0.0, alpha);
  s1.angular_velocity = Vector3(0.0, 0.0, s0.angular_velocity.z() + dt * ((1.0 - gamma) * alpha0 + gamma * alpha));
  s1.pitch = s0.pitch + dt * s0.angular_velocity.z() + dt * dt * ((0.5 - beta) * alpha0 + beta * alpha);
  s1.attitude = planar_attitude(s1.pitch);
  return k;
}

structure::StripLoads FlyingBody::root_frame_loads(std::size_t j, const BodyState& state,
                                                   const FlyingBodyLoads& loads) const {
  structure::StripLoads local = loads.strips.at(j);
  if (!loads.strip_loads_inertial) return local;
  const Matrix2 to_root = rotation2(state.pitch + clamps_[j].direction).transpose();
  for (std::size_t i = 0; i < local.tangential.size(); ++i) {
    const Vector2 f = to_root * Vector2(local.tangential[i], local.normal[i]);
    local.tangential[i] = f.x();
    local.normal[i] = f.y();
  }
  local.tip_force = to_root * local.tip_force;
  return local;
}

FlyingBody::Resultants FlyingBody::external_resultants(const BodyState& state, const FlyingBodyLoads& loads) const {
  const BodyLoads& body_loads = loads.body;
  // Fluid loads on body and strips and the weight of everything: total force and moment about the
  // inertial origin.
  Resultants total;
  const Vector2 x = moment_arm(state);
  const Vector2 gravity = body_.gravity().head<2>();
  const double body_mass = body_.properties().mass;
  total.force = body_loads.force.head<2>() + body_mass * gravity;
  total.moment = body_loads.moment.z() + cross2(x, total.force);
  for (std::size_t j = 0; j < strips_.size(); ++j) {
    const structure::StripModel& strip = *strips_[j];
    const StripRoot root = strip_root(j, state);
    const structure::RootReaction fluid =
        integrate_strip_loads(strip.stations(), strip.positions(), root_frame_loads(j, state, loads));
    const Vector2 fluid_force = root.rotation * fluid.force;
    const Vector2 weight = strip.mass() * gravity;
    const Vector2 centre = root.position + root.rotation * strip.first_moment_of_mass() / strip.mass();
    total.force += fluid_force + weight;
    total.moment += fluid.moment + cross2(root.position, fluid_force) + cross2(centre, weight);
  }
  return total;
}

Vector2 FlyingBody::strip_momentum(std::size_t j, const BodyState& state, double* angular_momentum_about_origin,
                                   Vector2* term_sizes) const {
  const structure::StripModel& strip = *strips_[j];
  const StripRoot root = strip_root(j, state);
  const double rate = state.angular_velocity.z();
  const Vector2 root_velocity = root.rotation.transpose() * root.velocity;
  const Vector2 first_moment = strip.first_moment_of_mass();
  // P = m v_o + w k x S + p_rel; H_o = S x v_o + w J + h_rel (root frame, about the root)
  const Vector2 momentum_root =
      strip.mass() * root_velocity + rate * perp(first_moment) + strip.relative_linear_momentum();
  const double angular_root = cross2(first_moment, root_velocity) + rate * strip.moment_of_inertia_about_root() +
                              strip.relative_angular_momentum();
  const Vector2 momentum = root.rotation * momentum_root;
  *angular_momentum_about_origin = cross2(root.position, momentum) + angular_root;
  if (term_sizes != nullptr) {
    // The sizes of the terms summed (their round-off, not that of the sum, limits the balances).
    const double linear = strip.mass() * root_velocity.norm() + std::abs(rate) * first_moment.norm() +
                          strip.relative_linear_momentum().norm();
    *term_sizes += Vector2(linear, root.position.norm() * linear + std::abs(cross2(first_moment, root_velocity)) +
                                       std::abs(rate * strip.moment_of_inertia_about_root()) +
                                       std::abs(strip.relative_angular_momentum()));
  }
  return momentum;
}

SystemInvariants FlyingBody::invariants_of(const BodyState& state) const {
  SystemInvariants inv;
  const double body_mass = body_.properties().mass;
  const double inertia = body_.properties().inertia(2, 2);
  const Vector2 x = moment_arm(state);
  const Vector2 v = state.velocity.head<2>();
  const double rate = state.angular_velocity.z();
  const Vector2 gravity = body_.gravity().head<2>();
  inv.linear_momentum = body_mass * v;
  inv.angular_momentum = inertia * rate + body_mass * cross2(x, v);
  inv.kinetic_energy = 0.5 * body_mass * v.squaredNorm() + 0.5 * inertia * rate * rate;
  inv.potential_energy = -body_mass * gravity.dot(x);
  for (std::size_t j = 0; j < strips_.size(); ++j) {
    const structure::StripModel& strip = *strips_[j];
    double angular = 0.0;
    inv.linear_momentum += strip_momentum(j, state, &angular);
    inv.angular_momentum += angular;
    const StripRoot root = strip_root(j, state);
    const Vector2 root_velocity = root.rotation.transpose() * root.velocity;
    const Vector2 first_moment = strip.first_moment_of_mass();
    // T = 1/2 m v_o^2 + v_o . (w k x S + p_rel) + 1/2 w^2 J + w h_rel + T_rel
    inv.kinetic_energy += 0.5 * strip.mass() * root_velocity.squaredNorm() +
                          root_velocity.dot(rate * perp(first_moment) + strip.relative_linear_momentum()) +
                          0.5 * rate * rate * strip.moment_of_inertia_about_root() +
                          rate * strip.relative_angular_momentum() + strip.relative_kinetic_energy();
    inv.strain_energy += strip.strain_energy();
    inv.potential_energy -= gravity.dot(strip.mass() * root.position + root.rotation * first_moment);
  }
  return inv;
}

Eigen::VectorXd FlyingBody::evaluate(const Eigen::VectorXd& accelerations, double dt, const FlyingBodyLoads& loads) {
  const Kinematics k = kinematics_from(accelerations, dt);
  const BodyState& s0 = body_.accepted_state();
  const BodyState& s1 = k.state;
  const double rate = s1.angular_velocity.z();
  const double alpha = s1.angular_acceleration.z();
  for (std::size_t j = 0; j < strips_.size(); ++j) {
    const StripRoot root = strip_root(j, s1);
    strips_[j]->solve(dt, root_frame_loads(j, s1, loads), base_motion(root, s1.acceleration.head<2>(), rate, alpha));
  }
  const Resultants external = external_resultants(s1, loads);
  // F*_{n+1} from (1 - alpha_m) F*_{n+1} + alpha_m F*_n = (1 - alpha_f) F_{n+1} + alpha_f F_n.
  const double am = scheme_.alpha_m, af = scheme_.alpha_f, gamma = scheme_.gamma;
  filtered_trial_.force = ((1.0 - af) * external.force + af * external_n_.force - am * filtered_n_.force) / (1.0 - am);
  filtered_trial_.moment =
      ((1.0 - af) * external.moment + af * external_n_.moment - am * filtered_n_.moment) / (1.0 - am);
  const Resultants impulse{dt * ((1.0 - gamma) * filtered_n_.force + gamma * filtered_trial_.force),
                           dt * ((1.0 - gamma) * filtered_n_.moment + gamma * filtered_trial_.moment)};
  Vector2 strips_momentum = Vector2::Zero();
  double strips_angular = 0.0;
  Vector2 term_sizes = Vector2::Zero();
  for (std::size_t j = 0; j < strips_.size(); ++j) {
    double angular = 0.0;
    strips_momentum += strip_momentum(j, s1, &angular, &term_sizes);
    strips_angular += angular;
  }
  const double body_mass = body_.properties().mass;
  const double inertia = body_.properties().inertia(2, 2);
  Eigen::VectorXd balanced(n_unknowns_);
  Vector2 velocity = Vector2::Zero();
  if (body_.motion() == BodyMotion::planar) {
    const Vector2 momentum = invariants_n_.linear_momentum + impulse.force;
    velocity = (momentum - strips_momentum) / body_mass;
    velocity_scale_ = std::max(momentum.norm(), strips_momentum.norm()) / body_mass;
    velocity_floor_ = std::max(velocity_scale_, term_sizes.x() / body_mass);
    balanced.head<2>() =
        (velocity - s0.velocity.head<2>() - dt * (1.0 - gamma) * s0.acceleration.head<2>()) / (gamma * dt);
  }
  const double angular = invariants_n_.angular_momentum + impulse.moment;
  const double orbital = body_mass * cross2(moment_arm(s1), velocity);
  const double body_rate = (angular - strips_angular - orbital) / inertia;
  rate_scale_ = std::max({std::abs(angular), std::abs(strips_angular), std::abs(orbital)}) / inertia;
  rate_floor_ = std::max(rate_scale_, term_sizes.y() / inertia);
  balanced(n_unknowns_ - 1) =
      (body_rate - s0.angular_velocity.z() - dt * (1.0 - gamma) * s0.angular_acceleration.z()) / (gamma * dt);
  return balanced;
}

void FlyingBody::solve(double dt, const FlyingBodyLoads& loads_in) {
  BFSI_REQUIRE(dt > 0.0, core::LogicError("FlyingBody::solve: dt must be > 0"));
  FlyingBodyLoads loads = loads_in;
  if (loads.strips.empty()) {
    for (const auto& strip : strips_) loads.strips.push_back(zero_loads(*strip));
  }
  BFSI_REQUIRE(loads.strips.size() == strips_.size(),
               core::LogicError(
                   fmt::format("FlyingBody::solve: {} StripLoads for {} strips", loads.strips.size(), strips_.size())));
  loads.body.force.z() = 0.0;
  loads.body.moment.head<2>().setZero();
  const BodyState& s0 = body_.accepted_state();
  if (n_unknowns_ == 0) {
    // A fixed body: each strip steps alone with its root at rest.
    BodyState s1 = s0;
    s1.time = s0.time + dt;
    for (std::size_t j = 0; j < strips_.size(); ++j) {
      strips_[j]->solve(dt, root_frame_loads(j, s1, loads), base_motion(strip_root(j, s1), Vector2::Zero(), 0.0, 0.0));
    }
    filtered_trial_ = external_resultants(s1, loads);
    last_iterations_ = 0;
    last_residual_ = 0.0;
    body_.set_trial(s1, loads.body);
    loads_trial_ = loads;
    fresh_ = false;
    return;
  }
  Eigen::VectorXd x(n_unknowns_);
  if (n_unknowns_ == 3) x.head<2>() = s0.acceleration.head<2>();
  x(n_unknowns_ - 1) = s0.angular_acceleration.z();

  const auto residual_of = [&](const Eigen::VectorXd& trial) -> Eigen::VectorXd {
    return trial - evaluate(trial, dt, loads);
  };
  // The residual measured as a velocity error, gamma dt (a - a_balanced), relative to the momenta the
  // balance adds up (divided by the body's mass or inertia); against the sizes of the terms summed
  // (`floor`), the scale of its round-off.
  const auto size_of = [&](const Eigen::VectorXd& residual, bool floor) {
    double worst = 0.0;
    if (n_unknowns_ == 3) {
      worst = scheme_.gamma * dt * residual.head<2>().lpNorm<Eigen::Infinity>() /
              std::max(floor ? velocity_floor_ : velocity_scale_, 1e-300);
    }
    return std::max(worst, scheme_.gamma * dt * std::abs(residual(n_unknowns_ - 1)) /
                               std::max(floor ? rate_floor_ : rate_scale_, 1e-300));
  };
  Eigen::VectorXd residual = residual_of(x);
  double relative = size_of(residual, false);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool have_jacobian = false;
  int iteration = 0;
  double previous = relative;
  while (relative > settings_.tolerance && residual.lpNorm<Eigen::Infinity>() > 0.0) {
    // Round-off floor: a fresh Newton step no longer reduces a residual that is already tiny.
    if (iteration >= 2 && relative > 0.5 * previous && size_of(residual, true) < 1e3 * settings_.tolerance) break;
    if (iteration >= settings_.max_iterations) {
      throw core::RuntimeError(fmt::format(
          "flying body: the body-strip step did not converge at t = {} s in {} Newton iterations (relative residual "
          "{:.3e} > {:.1e}); reduce the time step or raise body.max_iterations",
          core::format_number(s0.time + dt), iteration, relative, settings_.tolerance));
    }
    if (!have_jacobian || relative > 0.25 * previous) {
      // Finite-difference Jacobian of the residual (the strips respond affinely to accelerations).
      lu.compute(difference_jacobian(residual_of, x, residual, 1e-6));
      have_jacobian = true;
    }
    x -= lu.solve(residual);
    previous = relative;
    residual = residual_of(x);
    relative = size_of(residual, false);
    ++iteration;
  }
  last_iterations_ = iteration;
  last_residual_ = relative;
  const Kinematics k = kinematics_from(x, dt);
  body_.set_trial(k.state, loads.body);
  loads_trial_ = loads;
  fresh_ = false;
}

void FlyingBody::accept() {
  if (fresh_) return;  // no solve() since the last accept: nothing to commit
  fresh_ = true;
  body_.accept();
  for (auto& strip : strips_) strip->accept();
  loads_n_ = loads_trial_;
  external_n_ = external_resultants(body_.accepted_state(), loads_n_);
  filtered_n_ = filtered_trial_;
  invariants_n_ = invariants_of(body_.accepted_state());
}

SystemInvariants FlyingBody::invariants() const {
  return fresh_ ? invariants_n_ : invariants_of(body_.state());
}

Vector2 FlyingBody::root_position(std::size_t j) const {
  const BodyState& s = body_.state();
  return s.position.head<2>() + rotation2(s.pitch) * clamps_.at(j).point;
}

double FlyingBody::root_angle(std::size_t j) const {
  return body_.state().pitch + clamps_.at(j).direction;
}

std::vector<Vector2> FlyingBody::station_positions(std::size_t j) const {
  const Matrix2 rotation = rotation2(root_angle(j));
  const Vector2 root = root_position(j);
  std::vector<Vector2> points;
  for (const Vector2& r : strips_.at(j)->positions()) points.push_back(root + rotation * r);
  return points;
}

std::vector<Vector2> FlyingBody::station_velocities(std::size_t j) const {
  const BodyState& s = body_.state();
  const Matrix2 rotation = rotation2(root_angle(j));
  const double rate = s.angular_velocity.z();
  const Vector2 cg_velocity = s.velocity.head<2>();
  const Vector2 cg = s.position.head<2>();
  const std::vector<Vector2> points = station_positions(j);
  const std::vector<Vector2> relative = strips_.at(j)->velocities();
  std::vector<Vector2> velocities;
  for (std::size_t i = 0; i < points.size(); ++i) {
    velocities.push_back(cg_velocity + rate * perp(points[i] - cg) + rotation * relative[i]);
  }
  return velocities;
}

structure::RootReaction FlyingBody::root_reaction_inertial(std::size_t j) const {
  structure::RootReaction reaction = strips_.at(j)->root_reaction();
  reaction.force = rotation2(root_angle(j)) * reaction.force;
  return reaction;
}

}  // namespace bfsi::body
