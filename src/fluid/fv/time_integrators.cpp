// Time integrators: steady pseudo-time march, SSP-RK3, BDF2 dual time stepping.
#include "fluid/fv/time_integrators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/log.hpp"

namespace bfsi::fluid::fv {

namespace {

/// SSP-RK3 weights (Shu and Osher 1988): U^(k) = w0 U^n + w1 (U^(k-1) - dt/V R(U^(k-1))).
constexpr double kRk3Weights[3][2] = {{0.0, 1.0}, {0.75, 0.25}, {1.0 / 3.0, 2.0 / 3.0}};
constexpr double kRk3StageTime[3] = {0.0, 1.0, 0.5};

/// A steady run whose density residual exceeds its start-up value (the largest of the first ten
/// iterations, the impulsive start) by this factor is diverging, even while the state is still finite.
constexpr double kDivergenceFactor = 1e3;

/// One SSP-RK3 stage update with per-cell step dt(c).
template <class StepOf>
void rk3_stage(Discretisation& problem, const std::vector<double>& u0, int stage, const StepOf& dt_of) {
  const mesh::Mesh& m = problem.mesh();
  ConservativeValues& u = problem.state().conservative();
  const Residual& r = problem.residual();
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double factor = dt_of(c) / m.cell_volume(c);
    for (int k = 0; k < kNumVars; ++k) {
      const std::size_t i =
          static_cast<std::size_t>(k) * static_cast<std::size_t>(m.n_cells()) + static_cast<std::size_t>(c);
      u.data()[i] = kRk3Weights[stage][0] * u0[i] + kRk3Weights[stage][1] * (u(k, c) - factor * r.values(k, c));
    }
  }
  problem.state_changed();
}

/// The rms over the cells of turbulence variable v's residual per unit volume.
double turbulence_norm(const Discretisation& problem, int v) {
  const mesh::Mesh& m = problem.mesh();
  const ResidualValues& r = problem.residual().values;
  double sum = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double value = r(v, c) / m.cell_volume(c);
    sum += value * value;
  }
  return std::sqrt(sum / static_cast<double>(m.n_cells()));
}

double spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

}  // namespace

SteadyResult solve_steady(Discretisation& problem, double t, const Monitor& monitor) {
  auto log = core::logger("fv");
  const Settings& s = problem.settings();
  const mesh::Mesh& m = problem.mesh();
  const Primitive& inf = problem.freestream();
  SteadyResult result;
  double reference = 0.0;
  double cfl = s.cfl;
  std::vector<State> rhs(static_cast<std::size_t>(m.n_cells()));
  std::vector<double> lift, drag;  // the last coefficient_window iterations
  // A density residual at round-off of the free-stream mass flux per unit volume is converged.
  const double round_off = 1e-13 * inf[0] * (velocity(inf).norm() + sound_speed(inf, s.gas)) / s.reference_length;
  // With a turbulence model, a density residual at round-off (a uniform stream, a fluid at rest) is converged
  // only once the turbulence equations are too: each residual by `tolerance` from its largest of the first
  // iterations, or at round-off of rho_inf phi_inf (|u| + c) / L.
  const TurbulenceTransport* turbulence = problem.turbulence();
  std::array<double, 2> turbulence_reference{}, turbulence_floor{};
  if (turbulence != nullptr) {
    const double rate = inf[0] * (velocity(inf).norm() + sound_speed(inf, s.gas)) / s.reference_length;
    turbulence_floor = {1e-13 * rate * turbulence->freestream().k, 1e-13 * rate * turbulence->freestream_second()};
  }
  auto turbulence_converged = [&](int it) {
    if (turbulence == nullptr) return true;
    bool converged = true;
    for (int v = 0; v < 2; ++v) {
      const auto vi = static_cast<std::size_t>(v);
      const double norm = turbulence_norm(problem, TurbulenceTransport::kK + v);
      if (it < 10 || it == s.first_order_iterations)
        turbulence_reference[vi] = std::max(turbulence_reference[vi], norm);
      converged = converged && (norm <= turbulence_floor[vi] || norm < s.tolerance * turbulence_reference[vi]);
    }
    return converged;
  };
  int order = s.order;
  for (int it = 0; it < s.max_iterations; ++it) {
    order = it < s.first_order_iterations ? 1 : s.order;
    problem.evaluate(t, order);
    const ResidualNorms norms = problem.residual_norms();
    problem.check_finite(norms, it, t);
    if (it < 10 || it == s.first_order_iterations) reference = std::max(reference, norms.density());
    const bool turbulence_done = turbulence_converged(it);
    if (norms.density() > kDivergenceFactor * reference) {
      throw core::RuntimeError(fmt::format(
          "fv: diverged at iteration {}: the density residual {:.3g} is more than {:g} times its start-up value "
          "{:.3g}; lower fluid.fv.time.cfl_max or run more first-order iterations",
          it, norms.density(), kDivergenceFactor, reference));
    }
    result.history.push_back(norms.density());
    result.iterations = it;
    result.residual_drop = reference > 0.0 ? norms.density() / reference : 0.0;
    if (monitor && !monitor(it, norms)) break;
    if (it % std::max(1, s.monitor_interval) == 0) {
      log->debug("iteration {:6d}  density residual {:.3e}  drop {:.3e}  CFL {:.3g}", it, norms.density(),
                 result.residual_drop, cfl);
    }
    // A turbulent run starts impulsively from the free stream: its density residual is at round-off in
    // the first iteration, while the walls' momentum residual is not.
    const bool at_round_off = norms.density() <= round_off && (it > 0 || !s.turbulence.enabled()) && turbulence_done;
    if (at_round_off || (it >= s.first_order_iterations && result.residual_drop < s.tolerance)) {
      result.converged = true;
      break;
    }
    if (s.coefficient_tolerance > 0.0 && it >= s.first_order_iterations) {
      const Coefficients c = problem.coefficients(problem.loads());
      lift.push_back(c.lift);
      drag.push_back(c.drag);
      const auto window = static_cast<std::size_t>(s.coefficient_window);
      if (lift.size() > window) {
        lift.erase(lift.begin());
        drag.erase(drag.begin());
      }
      if (lift.size() == window && spread(lift) < s.coefficient_tolerance && spread(drag) < s.coefficient_tolerance) {
        result.converged = true;
        result.coefficients_converged = true;
        break;
      }
    }
    if (s.scheme == TimeScheme::explicit_rk3) {
      // SSP-RK3 with the local time steps frozen over the step.
      PseudoTimeOperator& op = problem.pseudo_time();
      op.update(problem.state(), problem.boundaries(), problem.spatial().grid_speeds(), t, s.cfl, 0.0, 0.0);
      const std::vector<double> u0 = problem.state().conservative().data();
      for (int stage = 0; stage < 3; ++stage) {
        if (stage > 0) problem.evaluate(t, order);
        rk3_stage(problem, u0, stage, [&op](Index c) { return op.time_step(c); });
      }
    } else {
      // CFL control: grow while the residual falls, back off when it rises (by half after a jump,
      // by 0.7 after any rise: with a first-order Jacobian a second-order residual can creep up
      // slowly at a very large CFL number) or when updates are damped.
      if (it > 0) {
        const double previous = result.history[result.history.size() - 2];
        if (norms.density() > 2.0 * previous)
          cfl = std::max(s.cfl, 0.5 * cfl);
        else if (norms.density() > previous)
          cfl = std::max(s.cfl, 0.7 * cfl);
        else
          cfl = std::min(s.cfl_max, cfl * s.cfl_growth);
      }
      for (Index c = 0; c < m.n_cells(); ++c) rhs[static_cast<std::size_t>(c)] = -problem.residual().cell(c);
      const int damped = problem.implicit_update(t, order, rhs, cfl, 0.0, 0.0);
      if (damped > m.n_cells() / 100) cfl = std::max(s.cfl, 0.5 * cfl);
    }
  }
  problem.evaluate(t, order);
  return result;
}

void rk3_step(Discretisation& problem, double t, double dt) {
  const std::vector<double> u0 = problem.state().conservative().data();
  const int order = problem.settings().order;
  for (int stage = 0; stage < 3; ++stage) {
    problem.evaluate(t + kRk3StageTime[stage] * dt, order);
    rk3_stage(problem, u0, stage, [dt](Index) { return dt; });
  }
}

BdfCoefficients bdf_coefficients(double dt, double dt_previous, bool has_previous) {
  if (!has_previous || dt_previous <= 0.0) return {};
  const double omega = dt / dt_previous;
  // Variable-step BDF2 is zero-stable only for step ratios below 1 + sqrt(2) (Grigorieff 1983): a step
  // that grows faster (a change of time scale, a flow left to settle) is taken with BDF1.
  if (omega >= kBdf2MaximumStepRatio) return {};
  return {(1.0 + 2.0 * omega) / (1.0 + omega), 1.0 + omega, omega * omega / (1.0 + omega)};
}

int DualTimeBdf2::step(Discretisation& problem, double t, double dt, DualTimeWarmStart warm) {
  const Settings& s = problem.settings();
  const mesh::Mesh& m = problem.mesh();
  const auto n = static_cast<std::size_t>(m.n_cells());
  const std::vector<double> u_n = problem.state().conservative().data();
  if (warm.guess != nullptr) {
    BFSI_REQUIRE(warm.guess->size() == u_n.size(), core::LogicError("DualTimeBdf2: a guess of the wrong size"));
    problem.state().conservative().data() = *warm.guess;
    problem.state_changed();
  }
  std::vector<double> volume_new(n);
  for (std::size_t c = 0; c < n; ++c) volume_new[c] = m.cell_volume(static_cast<Index>(c));
  if (levels_.volume_current.size() != n) levels_.volume_current = volume_new;  // a fixed mesh so far
  const BdfCoefficients bdf = bdf_coefficients(dt, levels_.dt_previous, levels_.has_previous());
  const double t_new = t + dt;
  const int order = s.order;
  std::vector<State> rhs(n);
  double reference = 0.0;
  const double cfl_start = s.inner_cfl > 0.0 ? s.inner_cfl : s.cfl;
  double cfl = cfl_start;
  int inner = 0;
  const ConservativeValues& u = problem.state().conservative();
  auto level = [n](const std::vector<double>& values, int k, std::size_t c) {
    return values[static_cast<std::size_t>(k) * n + c];
  };
  // The turbulence equations take their physical time term from the same levels (loosely coupled).
  PhysicalStep physical{bdf.a, bdf.b, bdf.c, dt, u_n, {}};
  if (bdf.c != 0.0) physical.u_previous = levels_.previous;
  problem.begin_physical_step(physical);
  struct EndPhysicalStep {  // also when the step throws
    explicit EndPhysicalStep(Discretisation& p) : problem(p) {}
    EndPhysicalStep(const EndPhysicalStep&) = delete;
    EndPhysicalStep& operator=(const EndPhysicalStep&) = delete;
    ~EndPhysicalStep() { problem.end_physical_step(); }
    Discretisation& problem;
  };
  std::optional<EndPhysicalStep> physical_scope{std::in_place, problem};
  // A density residual at round-off of the free-stream mass flux per unit volume, or of rho / dt (the
  // time term's own), is converged (as in solve_steady). Turbulent runs also converge each turbulence equation,
  // relative to its own first inner iteration (a fluid at rest has no density residual while its turbulence decays),
  // down to round-off of rho phi / dt.
  const Primitive& inf = problem.freestream();
  const double round_off =
      1e-13 * inf[0] * ((velocity(inf).norm() + sound_speed(inf, s.gas)) / s.reference_length + 1.0 / dt);
  const bool turbulent = problem.turbulence() != nullptr;
  constexpr int kFirstTurbulent = TurbulenceTransport::kK;
  std::array<double, 2> turbulence_reference{}, turbulence_floor{};
  auto rms = [n](auto&& value_of) {
    double sum = 0.0;
    for (std::size_t c = 0; c < n; ++c) sum += value_of(c) * value_of(c);
    return std::sqrt(sum / static_cast<double>(n));
  };
  if (turbulent) {
    for (int v = 0; v < 2; ++v) {
      turbulence_floor[static_cast<std::size_t>(v)] =
          1e-12 / dt * rms([&](std::size_t c) { return level(u_n, kFirstTurbulent + v, c); });
    }
  }
  for (; inner < s.inner_iterations; ++inner) {
    problem.evaluate(t_new, order);
    double sum = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      const auto ci = static_cast<Index>(c);
      State unsteady;
      for (int k = 0; k < kNumVars; ++k) {
        double value = bdf.a * volume_new[c] * u(k, ci) - bdf.b * levels_.volume_current[c] * level(u_n, k, c);
        if (bdf.c != 0.0) value += bdf.c * levels_.volume_previous[c] * level(levels_.previous, k, c);
        unsteady[k] = value / dt;
      }
      rhs[c] = -(problem.residual().cell(ci) + unsteady);
      sum += rhs[c][0] * rhs[c][0] / (volume_new[c] * volume_new[c]);
    }
    const double norm = std::sqrt(sum / static_cast<double>(n));
    if (!std::isfinite(norm)) {
      ResidualNorms bad;
      bad.rms[0] = norm;
      problem.check_finite(bad, inner, t_new);
    }
    if (inner == 0) {
      reference = warm.reference != nullptr && *warm.reference > 0.0 ? *warm.reference : norm;
      if (warm.reference != nullptr) *warm.reference = reference;
    }
    bool converged = reference == 0.0 || (inner > 0 && (norm <= round_off || norm < s.inner_tolerance * reference));
    for (int v = 0; turbulent && v < 2; ++v) {
      const auto vi = static_cast<std::size_t>(v);
      const ResidualValues& r = problem.residual().values;
      const double turbulence_norm =
          rms([&](std::size_t c) { return r(kFirstTurbulent + v, static_cast<Index>(c)) / volume_new[c]; });
      if (inner == 0) turbulence_reference[vi] = turbulence_norm;
      converged = converged && (turbulence_norm <= turbulence_floor[vi] ||
                                (inner > 0 && turbulence_norm < s.inner_tolerance * turbulence_reference[vi]));
    }
    if (converged) break;
    const int damped = problem.implicit_update(t_new, order, rhs, cfl, dt, bdf.a / dt);
    cfl = damped > m.n_cells() / 100 ? std::max(std::min(s.cfl, cfl_start), 0.5 * cfl)
                                     : std::min(std::max(s.cfl_max, cfl_start), cfl * s.cfl_growth);
  }
  physical_scope.reset();
  levels_.previous = u_n;  // becomes U^(n-1) of the next step
  levels_.volume_previous = levels_.volume_current;
  levels_.volume_current = volume_new;
  levels_.dt_previous = dt;
  problem.evaluate(t_new, order);
  return inner;
}

}  // namespace bfsi::fluid::fv
