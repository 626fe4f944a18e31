// Quasi-steady aerodynamics of the body and its strips (docs/quasi-steady.md).
#include "fluid/quasi_steady/quasi_steady.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace bfsi::fluid::quasi_steady {
double FlowConfig::speed_of_sound() const {
  return std::sqrt(gamma * gas_constant * temperature);
}

double FlowConfig::viscosity() const {
  // Sutherland: mu = mu_ref (T/T_ref)^1.5 (T_ref + S)/(T + S), air: 1.716e-5 Pa s, 273.15 K, S = 110.4 K.
  return 1.716e-5 * std::pow(temperature / 273.15, 1.5) * (273.15 + 110.4) / (temperature + 110.4);
}

QuasiSteady::QuasiSteady(QuasiSteadyConfig config) : config_(std::move(config)), speed_(config_.flow.speed()) {
  compressibility_ = 1.0;
  if (config_.body.prandtl_glauert && config_.body.cn.single_mach()) {
    const double m_table = config_.body.cn.table_mach();
    compressibility_ = std::sqrt(1.0 - m_table * m_table) / std::sqrt(1.0 - config_.flow.mach * config_.flow.mach);
  }
}

Vector3 QuasiSteady::body_coefficients(double alpha) const {
  const auto& b = config_.body;
  const double mach = config_.flow.mach;
  const double ca = b.ca(alpha, mach);
  const double cn = compressibility_ * b.cn(alpha, mach);
  // Transfer of the moment from the table's reference point to the CG (both on the axis).
  const double cm = compressibility_ * b.cm(alpha, mach) + cn * (b.cg - b.moment_reference) / b.reference_length;
  return {ca, cn, cm};
}

double QuasiSteady::friction_coefficient(double length) const {
  if (config_.strip.friction > 0.0) return config_.strip.friction;
  // Mean turbulent flat-plate friction per face, C_f = 0.074 Re_L^-0.2 (Schlichting).
  const double reynolds = config_.flow.density * speed_ * length / config_.flow.viscosity();
  return 0.074 * std::pow(std::max(reynolds, 1.0), -0.2);
}

std::vector<Vector2> QuasiSteady::strip_loads(const StripState& strip) const {
  const std::size_t n = strip.stations.size();
  if (strip.positions.size() != n || strip.velocities.size() != n) {
    throw core::LogicError("quasi_steady: strip positions and velocities differ from its stations");
  }
  std::vector<Vector2> loads(n, Vector2::Zero());
  if (n < 2) return loads;
  const auto& s = config_.strip;
  const double rho = config_.flow.density;
  const double tangential_coefficient = 2.0 * friction_coefficient(strip.stations.back()) + s.flutter_drag;

  for (std::size_t i = 0; i < n; ++i) {
    // Local tangent of the deformed strip, by differences of neighbouring stations.
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    Vector2 tangent = strip.positions[hi] - strip.positions[lo];
    if (tangent.norm() < 1e-300) continue;
    tangent.normalize();
    const Vector2 normal(-tangent.y(), tangent.x());
    // Air in the body's frame of flight, slowed in the base wake, relative to the material point.
    const double deficit = s.wake_length > 0 ? s.wake_deficit * std::exp(-strip.stations[i] / s.wake_length) : 0.0;
    const Vector2 relative = free_stream(speed_ * (1.0 - deficit)) - strip.velocities[i];
    const double u_t = relative.dot(tangent), u_n = relative.dot(normal);
    // Resistive force per unit length: crossflow drag along the normal, friction + flutter drag along the strip.
    loads[i] = 0.5 * rho * strip.width *
               (s.cd_normal * std::abs(u_n) * u_n * normal + tangential_coefficient * std::abs(u_t) * u_t * tangent);
  }
  return loads;
}

FluidLoads QuasiSteady::solve(double, double, const BodyState& body, const std::vector<StripState>& strips) {
  const auto& b = config_.body;
  FluidLoads loads;
  const Vector2 nose(std::cos(body.pitch), std::sin(body.pitch));
  const Vector2 up(-nose.y(), nose.x());
  // Incidence: angle from the flight direction (air velocity seen by the CG, reversed) to the body axis.
  const Vector2 flight = -(free_stream(speed_) - body.cg_velocity);
  const double alpha = std::remainder(body.pitch - std::atan2(flight.y(), flight.x()), 2.0 * M_PI);
  const double airspeed = flight.norm();
  const double q = 0.5 * config_.flow.density * airspeed * airspeed;
  const Vector3 c = body_coefficients(alpha);
  const double damping = airspeed > 0 ? b.cmq * body.pitch_rate * b.reference_length / (2.0 * airspeed) : 0.0;
  loads.incidence = alpha;
  loads.c_axial = c[0];
  loads.c_normal = c[1];
  loads.c_moment = c[2] + damping;
  loads.body_force = q * b.reference_area * (-c[0] * nose + c[1] * up);
  loads.body_moment = q * b.reference_area * b.reference_length * loads.c_moment;
  loads.strips.reserve(strips.size());
  for (const auto& strip : strips) loads.strips.push_back(strip_loads(strip));
  return loads;
}

}  // namespace bfsi::fluid::quasi_steady

// ---- Case-file keys ------------------------------------------------------------------------------
namespace bfsi::fluid::quasi_steady {

void declare_schema(io::Schema& schema) {
  schema.add_real("fluid.mach", 0.4).range(0.0, 0.95).unit("-").doc("Flight Mach number");
  schema.add_real("fluid.density", 1.16).positive().unit("kg/m^3").doc("Free-stream density (paper: 1.16)");
  schema.add_real("fluid.temperature", 288.15).positive().unit("K").doc("Free-stream static temperature");

  schema.section("fluid.body",
                 "Quasi-steady body aerodynamics: coefficient tables against incidence and Mach "
                 "(defaults: a blunt cylinder of diameter 0.1 m, docs/quasi-steady.md).");
  schema.add_real("fluid.body.reference_area", 7.853981633974483e-3)
      .positive()
      .unit("m^2")
      .doc("Reference area of the coefficients");
  schema.add_real("fluid.body.reference_length", 0.1).positive().unit("m").doc("Reference length of C_m and C_mq");
  schema.add_real("fluid.body.moment_reference", 0.1).unit("m").doc("Point of the C_m table, aft of the nose");
  schema.add_reals("fluid.body.alpha_deg", {0, 5, 10, 15, 20, 30, 45, 60, 75, 90})
      .range(0, 180)
      .min_size(2)
      .unit("deg")
      .doc("Incidences of the tables (rising, 0..180; negative ones by symmetry)");
  schema.add_reals("fluid.body.mach", {0.4})
      .range(0, 0.95)
      .min_size(1)
      .unit("-")
      .doc("Mach numbers of the tables (rising); one value: Prandtl-Glauert scaling");
  schema.add_reals("fluid.body.cn", {0, 0.045, 0.11, 0.2, 0.32, 0.65, 1.45, 2.4, 3.1, 3.3})
      .min_size(2)
      .unit("-")
      .doc("Normal-force coefficient C_N, one row of alpha_deg per Mach");
  schema.add_reals("fluid.body.ca", {1.05, 1.048, 1.04, 1.02, 0.99, 0.9, 0.7, 0.45, 0.2, 0.0})
      .min_size(2)
      .unit("-")
      .doc("Axial-force coefficient C_A (aft positive), one row of alpha_deg per Mach");
  schema.add_reals("fluid.body.cm", {0.0, 0.03506, 0.08, 0.12854, 0.16892, 0.14455, -0.51002, -2.22209, -4.1731, -4.95})
      .min_size(2)
      .unit("-")
      .doc("Pitching-moment coefficient about moment_reference, nose-up positive");
  schema.add_real("fluid.body.cmq", -1.0).unit("1/rad").doc("Pitch damping C_mq + C_m_alphadot, per q l/(2V)");
  schema.add_bool("fluid.body.prandtl_glauert", true).doc("Scale C_N and C_m of a one-Mach table to the flight Mach");

  schema.section("fluid.strip", "Quasi-steady strip loads: resistive forces on each segment.");
  schema.add_real("fluid.strip.cd_normal", 2.0)
      .non_negative()
      .unit("-")
      .doc("Crossflow drag coefficient of the section");
  schema.add_real("fluid.strip.friction", 0.0)
      .non_negative()
      .unit("-")
      .doc("Skin friction per face; 0: turbulent flat plate 0.074 Re^-0.2");
  schema.add_real("fluid.strip.flutter_drag", 0.34)
      .non_negative()
      .unit("-")
      .doc("Mean flutter drag per planform area, along the strip (calibrated to the paper's Table 1)");
  schema.add_real("fluid.strip.wake_deficit", 0.3)
      .range(0.0, 0.99)
      .unit("-")
      .doc("Velocity deficit of the base wake at the strip root");
  schema.add_real("fluid.strip.wake_length", 0.2)
      .non_negative()
      .unit("m")
      .doc("Decay length of the wake deficit along the strip");
}

QuasiSteadyConfig config_from_case(const io::Case& c, double cg_from_nose) {
  QuasiSteadyConfig config;
  config.flow.mach = c.real("fluid.mach");
  config.flow.density = c.real("fluid.density");
  config.flow.temperature = c.real("fluid.temperature");
  auto& b = config.body;
  b.reference_area = c.real("fluid.body.reference_area");
  b.reference_length = c.real("fluid.body.reference_length");
  b.moment_reference = c.real("fluid.body.moment_reference");
  b.cg = cg_from_nose;
  const auto& alpha = c.reals("fluid.body.alpha_deg");
  const auto& mach = c.reals("fluid.body.mach");
  const auto table = [&](const char* key, bool odd) {
    try {
      return CoefficientTable(alpha, mach, c.reals(key), odd, key);
    } catch (const core::InputError& e) {
      throw core::InputError(c.describe(key, e.what()));
    }
  };
  b.cn = table("fluid.body.cn", true);
  b.ca = table("fluid.body.ca", false);
  b.cm = table("fluid.body.cm", true);
  b.cmq = c.real("fluid.body.cmq");
  b.prandtl_glauert = c.boolean("fluid.body.prandtl_glauert");
  auto& s = config.strip;
  s.cd_normal = c.real("fluid.strip.cd_normal");
  s.friction = c.real("fluid.strip.friction");
  s.flutter_drag = c.real("fluid.strip.flutter_drag");
  s.wake_deficit = c.real("fluid.strip.wake_deficit");
  s.wake_length = c.real("fluid.strip.wake_length");
  return config;
}

}  // namespace bfsi::fluid::quasi_steady
