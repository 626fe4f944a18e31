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

std::vector<std::string> design_types() {
  std::vector<std::string> types = {"full-factorial",
                                    "general-factorial",
                                    "fractional-factorial",
                                    "plackett-burman",
                                    "taguchi",
                                    "ccd",
                                    "box-behnken",
                                    "lhs",
                                    "lhs-maximin",
                                    "sobol",
                                    "halton"};
  for (const auto& t : sensitivity_design_types()) types.push_back(t);
  return types;
}

Design build_design(const DesignSpec& spec) {
  const std::string& type = spec.type;
  auto runs = [&](const char* what) {
    if (spec.runs == 0) throw core::InputError(fmt::format("{} needs a number of runs (--runs N)", what));
    return spec.runs;
  };
  if (type == "full-factorial") return full_factorial(spec.factors, spec.options);
  if (type == "general-factorial") return general_factorial(spec.factors, spec.options);
  if (type == "fractional-factorial") {
    if (!spec.generators.empty()) return fractional_factorial(spec.factors, spec.generators, spec.options);
    if (spec.fraction == 0)
      throw core::InputError("fractional-factorial needs generators or a fraction p (--fraction)");
    return fractional_factorial(spec.factors, default_generators(spec.factors.size(), spec.fraction), spec.options);
  }
  if (type == "plackett-burman") return plackett_burman(spec.factors, spec.runs, spec.options);
  if (type == "taguchi" || type.rfind("taguchi-", 0) == 0) {
    const std::string array = type == "taguchi" ? spec.array : type.substr(8);
    if (array.empty()) throw core::InputError("taguchi needs an array (--array L8)");
    return taguchi(spec.factors, array, spec.columns, spec.options);
  }
  if (type == "ccd") {
    CcdOptions ccd;
    ccd.variant = parse_ccd_variant(spec.ccd_variant);
    ccd.alpha = spec.alpha;
    ccd.fraction = spec.fraction;
    return central_composite(spec.factors, ccd, spec.options);
  }
  if (type == "box-behnken") {
    DesignOptions options = spec.options;
    const int centres = options.center_points > 0 ? options.center_points : 3;
    options.center_points = 0;
    return box_behnken(spec.factors, centres, options);
  }
  if (type == "lhs") return latin_hypercube(spec.factors, runs("lhs"), false, spec.options.seed, spec.options);
  if (type == "lhs-maximin")
    return latin_hypercube(spec.factors, runs("lhs-maximin"), true, spec.options.seed, spec.options);
  if (type == "sobol") return sobol_points(spec.factors, runs("sobol"), 0, spec.options);
  if (type == "halton") return halton_points(spec.factors, runs("halton"), spec.options);
  for (const auto& t : sensitivity_design_types()) {
    if (type != t) continue;
    if (spec.options.replicates != 1 || spec.options.center_points != 0 || spec.options.randomize)
      throw core::InputError(
          fmt::format("a {} design keeps its own run order: no replicates, centre points or randomisation", type));
    if (type == "sensitivity")
      return saltelli_design(spec.factors, spec.distributions, runs("sensitivity"), spec.second_order,
                             spec.options.seed);
    if (type == "morris" || type == "morris-radial") {
      const MorrisOptions morris{type == "morris" ? MorrisScheme::trajectory : MorrisScheme::radial, runs("morris"),
                                 spec.levels, spec.options.seed};
      return morris_design(spec.factors, morris);
    }
    return monte_carlo_design(spec.factors, spec.distributions, runs(type.c_str()), parse_sampling_method(type),
                              spec.options.seed);
  }
  const auto types = design_types();
  const auto guess = core::closest_match(type, types);
  throw core::InputError(
      fmt::format("unknown design type '{}': one of {}{}", type, fmt::join(types, ", "), core::did_you_mean(guess)));
}

}  // namespace bfsi::doe
