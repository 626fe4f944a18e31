// The [strip] section: keys, the settings they give, and the model they select.
#include "structure/strip_case.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "structure/cantilever_modes.hpp"
#include "structure/modal_strip.hpp"
#include "structure/nonlinear_strip.hpp"

namespace bfsi::structure {

void declare_schema(io::Schema& schema) {
  schema.section("strip", "The flexible strip clamped to the body: geometry, material, model and its discretisation.");
  schema.add_string("strip.model", to_string(StripModelKind::modal))
      .choices(strip_model_kinds())
      .doc("Structural model of the strip");
  schema.add_real("strip.length", 0.45).range(1e-4, 100.0).unit("m").doc("Length from the clamp to the free end");
  schema.add_real("strip.width", 0.02).range(1e-5, 10.0).unit("m").doc("Width at the root (span of the strip)");
  schema.add_real("strip.thickness", 1e-3).range(1e-7, 1.0).unit("m").doc("Thickness at the root");
  schema.add_real("strip.E", 4e9).range(1.0, 1e13).unit("Pa").doc("Young's modulus");
  schema.add_real("strip.density", 1390.0).range(1e-3, 1e5).unit("kg/m^3").doc("Density of the material");
  schema.add_real("strip.poisson", 0.35).range(0.0, 0.4999).unit("-").doc("Poisson ratio (shear modulus)");
  schema.add_bool("strip.plane_strain", false)
      .doc(
          "Bend and stretch with E / (1 - poisson^2): a plate as wide as the span of a 2D set-up (the FSI "
          "benchmarks' plane-strain flag), not a narrow beam");
  schema.add_real("strip.EI", 0.0)
      .non_negative()
      .unit("N m^2")
      .doc("Bending stiffness at the root; 0: E width thickness^3 / 12");
  schema.add_real("strip.rhoA", 0.0)
      .non_negative()
      .unit("kg/m")
      .doc("Mass per length at the root; 0: density width thickness");
  schema.add_real("strip.EA", 0.0).non_negative().unit("N").doc("Axial stiffness at the root; 0: E width thickness");
  schema.add_real("strip.tip_width_ratio", 1.0)
      .range(0.01, 100.0)
      .unit("-")
      .doc("Width at the tip / width at the root (linear taper)");
  schema.add_real("strip.tip_thickness_ratio", 1.0)
      .range(0.01, 100.0)
      .unit("-")
      .doc("Thickness at the tip / thickness at the root (linear taper)");
  schema.add_integer("strip.modes", 4).range(1, 50).doc("Number of modes of the modal models");
  schema.add_reals("strip.damping", {0.0})
      .range(0.0, 0.99)
      .min_size(1)
      .unit("-")
      .doc(
          "Modal damping ratios, one per mode, the last for the rest; nonlinear: the first, as Kelvin-Voigt "
          "damping that gives this ratio at the first mode");
  schema.add_integer("strip.segments", 40)
      .range(1, 1000)
      .doc("Equal segments along the strip: stations for loads and shapes, and FE elements");
  schema.add_string("strip.integrator", to_string(StripIntegrator::automatic))
      .choices(strip_integrators())
      .doc(
          "Time integrator of a strip alone (on a flying body the body's generalized-alpha step integrates the "
          "strips, body.rho_inf)");
  schema.add_real("strip.rho_inf", 0.9)
      .range(0.0, 1.0)
      .unit("-")
      .doc("A strip alone: generalized-alpha spectral radius at high frequency (on a flying body: body.rho_inf)");
  schema.add_real("strip.newton_tolerance", 1e-10)
      .range(1e-15, 1e-2)
      .unit("-")
      .doc("Nonlinear model: Newton tolerance on the relative residual and increment");
  schema.add_integer("strip.max_iterations", 30).range(1, 1000).doc("Nonlinear model: Newton iterations per step");
}

StripConfig strip_config_from_case(const io::Case& config) {
  StripConfig out;
  out.model = strip_model_kinds().parse(config, "strip.model");
  out.integrator = strip_integrators().parse(config, "strip.integrator");
  out.length = config.real("strip.length");
  const double width = config.real("strip.width"), thickness = config.real("strip.thickness");
  const double nu = config.real("strip.poisson");
  const double E = config.real("strip.E") / (config.boolean("strip.plane_strain") ? 1.0 - nu * nu : 1.0);
  const double area = width * thickness;
  out.bending_stiffness =
      config.real("strip.EI") > 0.0 ? config.real("strip.EI") : E * width * thickness * thickness * thickness / 12.0;
  out.mass_per_length =
      config.real("strip.rhoA") > 0.0 ? config.real("strip.rhoA") : config.real("strip.density") * area;
  out.axial_stiffness = config.real("strip.EA") > 0.0 ? config.real("strip.EA") : E * area;
  // Shear stiffness kappa G A with kappa = 5/6 (rectangle); scaled with EA when EA is given.
  out.shear_stiffness = out.axial_stiffness * (5.0 / 6.0) / (2.0 * (1.0 + nu));
  out.tip_width_ratio = config.real("strip.tip_width_ratio");
  out.tip_thickness_ratio = config.real("strip.tip_thickness_ratio");
  out.n_modes = static_cast<int>(config.integer("strip.modes"));
  out.damping_ratios = config.reals("strip.damping");
  out.n_segments = static_cast<int>(config.integer("strip.segments"));
  out.rho_infinity = config.real("strip.rho_inf");
  out.newton_tolerance = config.real("strip.newton_tolerance");
  out.max_newton_iterations = static_cast<int>(config.integer("strip.max_iterations"));
  if (out.model == StripModelKind::modal && !out.uniform()) {
    throw core::InputError(config.describe("strip.model",
                                           "the analytic modes need a uniform strip (tip ratios 1); "
                                           "use model = \"fe_modal\" for a tapered strip"));
  }
  if (out.model == StripModelKind::nonlinear && out.integrator == StripIntegrator::exact) {
    throw core::InputError(config.describe("strip.integrator",
                                           "exact is for the modal models; use generalized_alpha "
                                           "or newmark with model = \"nonlinear\""));
  }
  if (out.model == StripModelKind::fe_modal && out.n_modes > 2 * out.n_segments) {
    throw core::InputError(config.describe(
        "strip.modes", fmt::format("{} FE modes need strip.segments >= {}", out.n_modes, (out.n_modes + 1) / 2)));
  }
  out.validate();
  return out;
}

std::unique_ptr<StripModel> make_strip_model(const StripConfig& config) {
  config.validate();
  std::unique_ptr<StripModel> model;
  if (config.model == StripModelKind::nonlinear) {
    model = std::make_unique<NonlinearStrip>(config);
  } else {
    ModalOptions options;
    options.integrator = config.integrator;
    options.rho_infinity = config.rho_infinity;
    options.damping_ratios = config.damping_ratios;
    model = std::make_unique<ModalStrip>(compute_modes(config), options);
  }
  core::logger("strip")->debug("strip model: {}", model->name());
  return model;
}

}  // namespace bfsi::structure
