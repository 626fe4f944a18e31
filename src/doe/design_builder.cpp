// One entry point that builds any design from a type name and options (the CLI's and a campaign's way in).
#include "doe/design_builder.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/strings.hpp"
#include "doe/factorial.hpp"
#include "doe/orthogonal_array.hpp"
#include "doe/response_surface_design.hpp"
#include "doe/sensitivity_design.hpp"
#include "doe/space_filling.hpp"

namespace bfsi::doe {

const io::EnumRegistry<DesignType>& design_types() {
  using T = DesignType;
  static const io::EnumRegistry<T> registry(
      "design type",
      {{T::full_factorial, "full_factorial", "2^k two-level factorial"},
       {T::general_factorial, "general_factorial", "every combination of the factors' levels"},
       {T::fractional_factorial, "fractional_factorial", "2^(k-p), from generators or a fraction p"},
       {T::plackett_burman, "plackett_burman", "two-level screening in runs (multiple of 4)"},
       {T::taguchi, "taguchi", "a Taguchi orthogonal array (array, columns)"},
       {T::ccd, "ccd", "central composite"},
       {T::box_behnken, "box_behnken", "Box-Behnken (three levels)"},
       {T::lhs, "lhs", "Latin hypercube of runs points"},
       {T::lhs_maximin, "lhs_maximin", "maximin Latin hypercube"},
       {T::sobol, "sobol", "Sobol' points"},
       {T::halton, "halton", "Halton points"},
       {T::sensitivity, "sensitivity", "Saltelli sample for Sobol' indices (runs: base sample N)"},
       {T::morris, "morris", "Morris elementary effects, trajectories (runs: their number)"},
       {T::morris_radial, "morris_radial", "Morris elementary effects, radial blocks"},
       {T::monte_carlo, "monte_carlo", "pseudo-random samples of the factor distributions"},
       {T::quasi_monte_carlo, "quasi_monte_carlo", "scrambled Sobol' samples of the factor distributions"}},
      {{"full-factorial", T::full_factorial},
       {"general-factorial", T::general_factorial},
       {"fractional-factorial", T::fractional_factorial},
       {"plackett-burman", T::plackett_burman},
       {"box-behnken", T::box_behnken},
       {"lhs-maximin", T::lhs_maximin},
       {"morris-radial", T::morris_radial},
       {"monte-carlo", T::monte_carlo},
       {"quasi-monte-carlo", T::quasi_monte_carlo}});
  return registry;
}

bool is_sensitivity_design(DesignType type) {
  return type == DesignType::sensitivity || type == DesignType::morris || type == DesignType::morris_radial ||
         type == DesignType::monte_carlo || type == DesignType::quasi_monte_carlo;
}

Design build_design(const DesignSpec& spec) {
  using T = DesignType;
  // taguchi_L8 (or the old taguchi-L8): taguchi with its array.
  std::string array = spec.array;
  std::string name = spec.type;
  for (const char* prefix : {"taguchi_", "taguchi-"}) {
    if (name.rfind(prefix, 0) == 0 && name.size() > 8) {
      array = name.substr(8);
      name = "taguchi";
    }
  }
  const T type = design_types().parse(name);
  const std::string& label = design_types().name(type);
  auto runs = [&]() {
    if (spec.runs == 0) throw core::InputError(fmt::format("{} needs a number of runs (--runs N)", label));
    return spec.runs;
  };
  if (is_sensitivity_design(type) &&
      (spec.options.replicates != 1 || spec.options.center_points != 0 || spec.options.randomize)) {
    throw core::InputError(
        fmt::format("a {} design keeps its own run order: no replicates, centre points or randomisation", label));
  }
  switch (type) {
    case T::full_factorial:
      return full_factorial(spec.factors, spec.options);
    case T::general_factorial:
      return general_factorial(spec.factors, spec.options);
    case T::fractional_factorial:
      if (!spec.generators.empty()) return fractional_factorial(spec.factors, spec.generators, spec.options);
      if (spec.fraction == 0)
        throw core::InputError("fractional_factorial needs generators or a fraction p (--fraction)");
      return fractional_factorial(spec.factors, default_generators(spec.factors.size(), spec.fraction), spec.options);
    case T::plackett_burman:
      return plackett_burman(spec.factors, spec.runs, spec.options);
    case T::taguchi:
      if (array.empty()) throw core::InputError("taguchi needs an array (--array L8)");
      return taguchi(spec.factors, array, spec.columns, spec.options);
    case T::ccd: {
      CcdOptions ccd;
      ccd.variant = parse_ccd_variant(spec.ccd_variant);
      ccd.alpha = spec.alpha;
      ccd.fraction = spec.fraction;
      return central_composite(spec.factors, ccd, spec.options);
    }
    case T::box_behnken: {
      DesignOptions options = spec.options;
      const int centres = options.center_points > 0 ? options.center_points : 3;
      options.center_points = 0;
      return box_behnken(spec.factors, centres, options);
    }
    case T::lhs:
      return latin_hypercube(spec.factors, runs(), false, spec.options.seed, spec.options);
    case T::lhs_maximin:
      return latin_hypercube(spec.factors, runs(), true, spec.options.seed, spec.options);
    case T::sobol:
      return sobol_points(spec.factors, runs(), 0, spec.options);
    case T::halton:
      return halton_points(spec.factors, runs(), spec.options);
    case T::sensitivity:
      return saltelli_design(spec.factors, spec.distributions, runs(), spec.second_order, spec.options.seed);
    case T::morris:
    case T::morris_radial: {
      const MorrisOptions morris{type == T::morris ? MorrisScheme::trajectory : MorrisScheme::radial, runs(),
                                 spec.levels, spec.options.seed};
      return morris_design(spec.factors, morris);
    }
    case T::monte_carlo:
      return monte_carlo_design(spec.factors, spec.distributions, runs(), SamplingMethod::monte_carlo,
                                spec.options.seed);
    case T::quasi_monte_carlo:
      return monte_carlo_design(spec.factors, spec.distributions, runs(), SamplingMethod::quasi_monte_carlo,
                                spec.options.seed);
  }
  throw core::LogicError("build_design: unhandled design type " + label);
}

}  // namespace bfsi::doe
