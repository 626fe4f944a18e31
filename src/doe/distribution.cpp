// Probability distributions of uncertain factors (uniform, normal, truncated normal, lognormal) over Boost.Math.
#include "doe/distribution.hpp"

#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/uniform.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace bfsi::doe {
namespace {

namespace bm = boost::math;

// Lognormal with E[X] = m and SD[X] = s: sigma^2 = ln(1 + s^2/m^2), mu = ln m - sigma^2/2.
bm::lognormal lognormal_of(double mean, double sd) {
  const double sigma2 = std::log1p((sd * sd) / (mean * mean));
  return bm::lognormal(std::log(mean) - 0.5 * sigma2, std::sqrt(sigma2));
}

// The parent normal N(mean, sd) cut to [low, high]: alpha = (low - mean)/sd, beta = (high - mean)/sd,
// Z = Phi(beta) - Phi(alpha).
struct Truncation {
  bm::normal parent;
  double p_low, p_high;
};

Truncation truncation_of(const Distribution& d) {
  const bm::normal parent(d.mean, d.sd);
  return {parent, bm::cdf(parent, d.low), bm::cdf(parent, d.high)};
}

double number(const std::string& text, const std::string& spec) {
  return core::parse_finite(text, "distribution '" + spec + "'");
}

}  // namespace

const io::EnumRegistry<DistributionKind>& distribution_kinds() {
  static const io::EnumRegistry<DistributionKind> registry(
      "distribution",
      {{DistributionKind::uniform, "uniform", "uniform over [low, high]"},
       {DistributionKind::normal, "normal", "normal (mean, sd)"},
       {DistributionKind::truncated_normal, "truncated_normal", "the normal (mean, sd) cut to [low, high]"},
       {DistributionKind::lognormal, "lognormal", "lognormal with this mean and sd"}},
      {{"truncated-normal", DistributionKind::truncated_normal}});
  return registry;
}

std::string to_string(DistributionKind kind) {
  return distribution_kinds().name(kind);
}

DistributionKind parse_distribution_kind(std::string_view text) {
  return distribution_kinds().parse(text);
}

double Distribution::quantile(double p) const {
  switch (kind) {
    case DistributionKind::uniform:
      return bm::quantile(bm::uniform(low, high), p);
    case DistributionKind::normal:
      return bm::quantile(bm::normal(mean, sd), p);
    case DistributionKind::truncated_normal: {
      // F^-1(p) = Phi^-1(Phi(alpha) + p (Phi(beta) - Phi(alpha))) in the parent's units.
      const Truncation t = truncation_of(*this);
      return std::clamp(bm::quantile(t.parent, t.p_low + p * (t.p_high - t.p_low)), low, high);
    }
    case DistributionKind::lognormal:
      return bm::quantile(lognormal_of(mean, sd), p);
  }
  return std::nan("");
}

double Distribution::cdf(double x) const {
  switch (kind) {
    case DistributionKind::uniform:
      return x <= low ? 0.0 : x >= high ? 1.0 : bm::cdf(bm::uniform(low, high), x);
    case DistributionKind::normal:
      return bm::cdf(bm::normal(mean, sd), x);
    case DistributionKind::truncated_normal: {
      if (x <= low) return 0.0;
      if (x >= high) return 1.0;
      const Truncation t = truncation_of(*this);
      return (bm::cdf(t.parent, x) - t.p_low) / (t.p_high - t.p_low);
    }
    case DistributionKind::lognormal:
      return x <= 0 ? 0.0 : bm::cdf(lognormal_of(mean, sd), x);
  }
  return std::nan("");
}

double Distribution::expected() const {
  switch (kind) {
    case DistributionKind::uniform:
      return 0.5 * (low + high);
    case DistributionKind::normal:
    case DistributionKind::lognormal:
      return mean;
    case DistributionKind::truncated_normal: {
      // E = mu + sd (phi(alpha) - phi(beta)) / Z (Johnson, Kotz & Balakrishnan, Eq. 13.134).
      const bm::normal unit;
      const double a = (low - mean) / sd, b = (high - mean) / sd;
      const double z = bm::cdf(unit, b) - bm::cdf(unit, a);
      return mean + sd * (bm::pdf(unit, a) - bm::pdf(unit, b)) / z;
    }
  }
  return std::nan("");
}

double Distribution::standard_deviation() const {
  switch (kind) {
    case DistributionKind::uniform:
      return (high - low) / std::sqrt(12.0);
    case DistributionKind::normal:
    case DistributionKind::lognormal:
      return sd;
    case DistributionKind::truncated_normal: {
      // Var = sd^2 [1 + (alpha phi(alpha) - beta phi(beta))/Z - ((phi(alpha) - phi(beta))/Z)^2].
      const bm::normal unit;
      const double a = (low - mean) / sd, b = (high - mean) / sd;
      const double z = bm::cdf(unit, b) - bm::cdf(unit, a);
      const double pa = bm::pdf(unit, a), pb = bm::pdf(unit, b);
      return sd * std::sqrt(1.0 + (a * pa - b * pb) / z - std::pow((pa - pb) / z, 2));
    }
  }
  return std::nan("");
}

std::string Distribution::describe() const {
  switch (kind) {
    case DistributionKind::uniform:
      return fmt::format("uniform({}, {})", core::format_number(low), core::format_number(high));
    case DistributionKind::normal:
    case DistributionKind::lognormal:
      return fmt::format("{}(mean {}, sd {})", to_string(kind), core::format_number(mean), core::format_number(sd));
    case DistributionKind::truncated_normal:
      return fmt::format("truncated_normal(mean {}, sd {}, [{}, {}])", core::format_number(mean),
                         core::format_number(sd), core::format_number(low), core::format_number(high));
  }
  return "";
}

Distribution uniform_over(const Factor& factor) {
  Distribution d;
  d.kind = DistributionKind::uniform;
  d.low = std::min(factor.low, factor.high);
  d.high = std::max(factor.low, factor.high);
  d.mean = d.expected();
  d.sd = d.standard_deviation();
  return d;
}

void check_distribution(const Distribution& d, const std::string& what) {
  const bool bounded = d.kind == DistributionKind::uniform || d.kind == DistributionKind::truncated_normal;
  if (bounded && !(d.low < d.high))
    throw core::InputError(fmt::format("{}: {} needs low < high", what, to_string(d.kind)));
  if (d.kind != DistributionKind::uniform && !(d.sd > 0 && std::isfinite(d.sd)))
    throw core::InputError(fmt::format("{}: {} needs sd > 0", what, to_string(d.kind)));
  if (d.kind == DistributionKind::lognormal && !(d.mean > 0))
    throw core::InputError(fmt::format("{}: lognormal needs mean > 0", what));
  if (d.kind == DistributionKind::truncated_normal && d.cdf(d.high) <= 0.0)
    throw core::InputError(fmt::format("{}: truncated_normal leaves no probability in [low, high]", what));
}

void add_distribution_keys(io::Schema& factor_table) {
  // Empty: not given (uniform over [low, high]).
  io::ChoiceList choices = distribution_kinds().choices();
  choices.choices.insert(choices.choices.begin(), {"", "not given: uniform over [low, high]"});
  factor_table.add_string("distribution", "")
      .choices(std::move(choices))
      .doc("Distribution of an uncertain factor (sensitivity, monte_carlo designs)");
  factor_table.add_real("mean", std::nan(""))
      .doc("Mean of a normal or lognormal factor (of the parent normal for truncated_normal), natural units");
  factor_table.add_real("sd", std::nan(""))
      .doc("Standard deviation of a normal or lognormal factor (of the parent normal for truncated_normal)");
}

Distribution distribution_from_table(const io::Case& table, const Factor& factor) {
  const std::string& name = table.string("distribution");
  if (name.empty() || name == "uniform") {
    if (table.is_set("mean") || table.is_set("sd"))
      throw core::InputError(table.describe(table.is_set("mean") ? "mean" : "sd",
                                            "a uniform factor spans [low, high]; mean and sd need a distribution"));
    return uniform_over(factor);
  }
  Distribution d;
  d.kind = distribution_kinds().parse(table, "distribution");
  for (const char* key : {"mean", "sd"}) {
    if (!table.is_set(key) || !std::isfinite(table.real(key)))
      throw core::InputError(table.describe("distribution", fmt::format("{} needs '{}'", name, key)));
  }
  d.mean = table.real("mean");
  d.sd = table.real("sd");
  d.low = std::min(factor.low, factor.high);
  d.high = std::max(factor.low, factor.high);
  try {
    check_distribution(d, fmt::format("factor '{}'", factor.name));
  } catch (const core::InputError& e) {
    throw core::InputError(table.describe("distribution", e.what()));
  }
  return d;
}

std::pair<std::string, Distribution> parse_distribution(const std::string& spec) {
  const auto equals = spec.find('=');
  if (equals == std::string::npos || equals == 0)
    throw core::InputError(fmt::format("distribution '{}': expected NAME=KIND:P1:P2[:LOW:HIGH]", spec));
  const std::string name = core::trim(spec.substr(0, equals));
  const auto parts = core::split(spec.substr(equals + 1), ':');
  Distribution d;
  d.kind = parse_distribution_kind(core::trim(parts.front()));
  std::vector<double> p;
  for (std::size_t i = 1; i < parts.size(); ++i) p.push_back(number(parts[i], spec));
  const std::size_t want = d.kind == DistributionKind::truncated_normal ? 4 : 2;
  if (p.size() != want) {
    throw core::InputError(fmt::format("distribution '{}': {} takes {} numbers ({})", spec, to_string(d.kind), want,
                                       d.kind == DistributionKind::uniform            ? "low:high"
                                       : d.kind == DistributionKind::truncated_normal ? "mean:sd:low:high"
                                                                                      : "mean:sd"));
  }
  if (d.kind == DistributionKind::uniform) {
    d.low = p[0];
    d.high = p[1];
    d.mean = d.expected();
    d.sd = d.standard_deviation();
  } else {
    d.mean = p[0];
    d.sd = p[1];
    if (want == 4) {
      d.low = p[2];
      d.high = p[3];
    }
  }
  check_distribution(d, fmt::format("distribution '{}'", spec));
  return {name, d};
}

}  // namespace bfsi::doe
