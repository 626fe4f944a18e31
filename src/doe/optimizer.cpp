// Optimisation of fitted responses within bounds (NLopt): minimise, maximise, hit a target, composite desirability.
#include "doe/optimizer.hpp"

#include <boost/random/sobol.hpp>
#include <nlopt.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {
namespace {

struct Problem {
  const std::vector<Objective>* objectives = nullptr;
  std::vector<std::size_t> free;  // factor indices searched
  Vector base;                    // coded point with the fixed values
  std::size_t evaluations = 0;

  Vector point(const double* x) const {
    Vector p = base;
    for (std::size_t i = 0; i < free.size(); ++i) p(static_cast<Eigen::Index>(free[i])) = x[i];
    return p;
  }
  double cost(const Vector& p) {
    ++evaluations;
    const auto& objs = *objectives;
    if (objs.size() == 1) {
      const double y = objs[0].surrogate.value(p);
      switch (objs[0].goal) {
        case Goal::minimize:
          return y;
        case Goal::maximize:
          return -y;
        case Goal::target:
          return (y - objs[0].target) * (y - objs[0].target);
      }
    }
    // -log of the composite desirability, with a floor so that the search still sees a slope where
    // some d_i is 0.
    double log_sum = 0.0;
    for (const auto& o : objs) log_sum += std::log(std::max(desirability(o, o.surrogate.value(p)), 1e-12));
    return -log_sum / static_cast<double>(objs.size());
  }
};

double nlopt_cost(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free algorithms only
  auto* problem = static_cast<Problem*>(data);
  return problem->cost(problem->point(x));
}

}  // namespace

std::string to_string(Goal goal) {
  switch (goal) {
    case Goal::minimize:
      return "min";
    case Goal::maximize:
      return "max";
    case Goal::target:
      return "target";
  }
  return "min";
}

Goal parse_goal(const std::string& text) {
  if (text == "min" || text == "minimize" || text == "minimise") return Goal::minimize;
  if (text == "max" || text == "maximize" || text == "maximise") return Goal::maximize;
  if (text == "target") return Goal::target;
  throw core::InputError(fmt::format("goal '{}': expected min, max or target", text));
}

Objective parse_objective(const std::string& goal, const std::vector<Surrogate>& surrogates) {
  auto parts = core::split(goal, ':');
  for (auto& p : parts) p = core::trim(p);
  Objective obj;
  std::size_t at = 0;
  const bool named = !(parts[0] == "min" || parts[0] == "max" || parts[0] == "target" || parts[0] == "minimize" ||
                       parts[0] == "maximize");
  const Surrogate* chosen = nullptr;
  if (named) {
    for (const auto& s : surrogates) {
      if (s.response == parts[0]) chosen = &s;
    }
    if (!chosen) throw core::InputError(fmt::format("--goal {}: '{}' is not a response (--response)", goal, parts[0]));
    at = 1;
  } else {
    if (surrogates.size() != 1)
      throw core::InputError(fmt::format("--goal {}: name the response, NAME:{}", goal, goal));
    chosen = &surrogates.front();
  }
  if (at >= parts.size()) throw core::InputError(fmt::format("--goal {}: missing min, max or target", goal));
  obj.surrogate = *chosen;
  obj.goal = parse_goal(parts[at++]);
  if (obj.goal == Goal::target) {
    if (at >= parts.size()) throw core::InputError(fmt::format("--goal {}: target needs a value, target:T", goal));
    obj.target = core::parse_finite(parts[at++], "--goal " + goal);
  }
  if (at < parts.size()) {
    if (at + 1 >= parts.size()) throw core::InputError(fmt::format("--goal {}: give both LOW and HIGH", goal));
    obj.low = core::parse_finite(parts[at], "--goal " + goal);
    obj.high = core::parse_finite(parts[at + 1], "--goal " + goal);
    if (!(obj.high > obj.low)) throw core::InputError(fmt::format("--goal {}: LOW must be below HIGH", goal));
    at += 2;
  }
  if (at < parts.size()) {
    obj.weight = core::parse_finite(parts[at++], "--goal " + goal);
    if (!(obj.weight > 0)) throw core::InputError(fmt::format("--goal {}: the weight must be > 0", goal));
  }
  if (at < parts.size()) throw core::InputError(fmt::format("--goal {}: too many fields", goal));
  return obj;
}

double desirability(const Objective& o, double y) {
  const double lo = o.low, hi = o.high;
  switch (o.goal) {
    case Goal::maximize:
      if (y <= lo) return 0.0;
      if (y >= hi) return 1.0;
      return std::pow((y - lo) / (hi - lo), o.weight);
    case Goal::minimize:
      if (y >= hi) return 0.0;
      if (y <= lo) return 1.0;
      return std::pow((hi - y) / (hi - lo), o.weight);
    case Goal::target:
      if (y < lo || y > hi) return 0.0;
      if (y <= o.target) return o.target > lo ? std::pow((y - lo) / (o.target - lo), o.weight) : 1.0;
      return hi > o.target ? std::pow((hi - y) / (hi - o.target), o.weight) : 1.0;
  }
  return 0.0;
}

OptimizeResult optimize(std::vector<Objective> objectives, const OptimizeOptions& options) {
  if (objectives.empty()) throw core::InputError("optimize needs at least one response goal");
  const std::vector<Factor>& factors = objectives.front().surrogate.factors;
  const std::size_t k = factors.size();
  for (const auto& o : objectives) {
    if (o.surrogate.factors.size() != k) throw core::InputError("optimize: every response must use the same factors");
    if (o.goal == Goal::target && !std::isfinite(o.target)) {
      throw core::InputError(
          fmt::format("optimize: response '{}' has goal target but no target value", o.surrogate.response));
    }
  }
  Vector lo = options.coded_low.size() ? options.coded_low : Vector::Constant(static_cast<Eigen::Index>(k), -1.0);
  Vector hi = options.coded_high.size() ? options.coded_high : Vector::Constant(static_cast<Eigen::Index>(k), 1.0);
  Vector fixed = options.fixed.size()
                     ? options.fixed
                     : Vector::Constant(static_cast<Eigen::Index>(k), std::numeric_limits<double>::quiet_NaN());
  Problem problem;
  problem.objectives = &objectives;
  problem.base = Vector::Zero(static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < k; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    if (std::isfinite(fixed(jj))) {
      problem.base(jj) = fixed(jj);
      continue;
    }
    if (!(hi(jj) > lo(jj))) {
      throw core::InputError(fmt::format("optimize: bounds of '{}' must have low < high", factors[j].name));
    }
    problem.free.push_back(j);
    problem.base(jj) = 0.5 * (lo(jj) + hi(jj));
  }
  // Desirability ranges not given: the observed range of the response, else its range over samples of the box.
  if (objectives.size() > 1) {
    for (auto& o : objectives) {
      if (std::isfinite(o.low) && std::isfinite(o.high)) continue;
      double ymin = 0, ymax = 0;
      if (o.surrogate.fit) {
        ymin = o.surrogate.fit->y.minCoeff();
        ymax = o.surrogate.fit->y.maxCoeff();
      } else {
        boost::random::sobol engine(std::max<std::size_t>(problem.free.size(), 1));
        ymin = std::numeric_limits<double>::infinity();
        ymax = -ymin;
        for (int s = 0; s < 1024; ++s) {
          Vector p = problem.base;
          for (std::size_t i = 0; i < problem.free.size(); ++i) {
            const auto jj = static_cast<Eigen::Index>(problem.free[i]);
            const double u = static_cast<double>(engine()) / (static_cast<double>(boost::random::sobol::max()) + 1.0);
            p(jj) = lo(jj) + u * (hi(jj) - lo(jj));
          }
          const double y = o.surrogate.value(p);
          ymin = std::min(ymin, y);
          ymax = std::max(ymax, y);
        }
      }
      if (!std::isfinite(o.low)) o.low = ymin;
      if (!std::isfinite(o.high)) o.high = ymax;
      if (!(o.high > o.low)) o.high = o.low + 1.0;
    }
  }
  OptimizeResult result;
  const std::size_t n = problem.free.size();
  Vector best = problem.base;
  double best_cost = problem.cost(best);
  if (n > 0) {
    std::vector<double> lower(n), upper(n);
    for (std::size_t i = 0; i < n; ++i) {
      lower[i] = lo(static_cast<Eigen::Index>(problem.free[i]));
      upper[i] = hi(static_cast<Eigen::Index>(problem.free[i]));
    }
    auto run = [&](nlopt::algorithm algorithm, std::vector<double> x, std::size_t budget) {
      nlopt::opt opt(algorithm, static_cast<unsigned>(n));
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);
      opt.set_min_objective(nlopt_cost, &problem);
      opt.set_maxeval(static_cast<int>(budget));
      opt.set_xtol_rel(1e-10);
      opt.set_ftol_abs(1e-14);
      double value = 0;
      try {
        opt.optimize(x, value);
      } catch (const std::exception& e) {
        core::logger("doe")->debug("optimize: NLopt stopped early: {}", e.what());
        value = problem.cost(problem.point(x.data()));
      }
      const Vector p = problem.point(x.data());
      const double c = problem.cost(p);
      if (c < best_cost) {
        best_cost = c;
        best = p;
      }
      return x;
    };
    const std::size_t budget = std::max<std::size_t>(options.max_evaluations / (options.starts + 2), 200);
    std::vector<double> centre(n);
    for (std::size_t i = 0; i < n; ++i) centre[i] = 0.5 * (lower[i] + upper[i]);
    const auto global = run(nlopt::GN_DIRECT_L, centre, budget);
    run(nlopt::LN_SBPLX, global, budget);
    boost::random::sobol engine(n);
    for (std::size_t s = 0; s < options.starts; ++s) {
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double u = static_cast<double>(engine()) / (static_cast<double>(boost::random::sobol::max()) + 1.0);
        x[i] = lower[i] + u * (upper[i] - lower[i]);
      }
      run(nlopt::LN_SBPLX, x, budget);
    }
    // Polish the best point once more.
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = best(static_cast<Eigen::Index>(problem.free[i]));
    run(nlopt::LN_SBPLX, x, budget);
  }
  result.coded = best;
  result.natural.resize(static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < k; ++j)
    result.natural(static_cast<Eigen::Index>(j)) = factors[j].to_natural(best(static_cast<Eigen::Index>(j)));
  double log_sum = 0;
  for (const auto& o : objectives) {
    const double y = o.surrogate.value(best);
    result.responses.push_back(y);
    const double d =
        std::isfinite(o.low) && std::isfinite(o.high) ? desirability(o, y) : std::numeric_limits<double>::quiet_NaN();
    result.desirabilities.push_back(d);
    log_sum += std::log(std::max(d, 1e-300));
  }
  result.desirability = std::exp(log_sum / static_cast<double>(objectives.size()));
  result.objective_value = best_cost;
  result.evaluations = problem.evaluations;
  result.method = n > 0 ? "NLopt GN_DIRECT_L + LN_SBPLX multistart" : "all factors fixed";
  return result;
}

}  // namespace bfsi::doe
