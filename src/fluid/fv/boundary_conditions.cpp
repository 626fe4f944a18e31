// Boundary-condition objects and the per-face table.
#include "fluid/fv/boundary_conditions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

FarFieldCondition::FarFieldCondition(const Settings& settings, const Primitive& freestream)
    : freestream_(freestream),
      gas_(settings.gas),
      // Preconditioned runs take the flux against the reference state: its dissipation P |P^-1 A| picks
      // the incoming characteristics of the preconditioned (pseudo-time) system. The Riemann-invariant
      // state picks those of the physical system, which at low Mach number makes second-order steady
      // solves diverge from the far field (docs/fv.md).
      characteristic_(settings.characteristic_farfield && !settings.preconditioning.enabled),
      vortex_(settings.farfield_vortex),
      vortex_centre_(settings.farfield_vortex_centre),
      alpha_rad_(settings.freestream.alpha_deg * std::numbers::pi / 180.0) {}

Primitive FarFieldCondition::reference(const BoundaryFace& face) const {
  if (!vortex_ || circulation_ == 0.0) return freestream_;
  return farfield_vortex_state(freestream_, face.centre - vortex_centre_, circulation_, alpha_rad_, gas_);
}

Primitive FarFieldCondition::ghost(const BoundaryFace& face, const Primitive& inside) const {
  // Without the Riemann-invariant state the flux against the reference itself picks the incoming
  // characteristics; that avoids the switch of the invariant state, which can stall a steady solve.
  const Primitive ref = reference(face);
  return characteristic_ ? farfield_state(inside, ref, face.normal, face.grid_speed, gas_) : ref;
}

namespace {

/// Subsonic inflow at total pressure and temperature along a direction.
class InflowTotalCondition final : public BoundaryCondition {
 public:
  InflowTotalCondition(double p0, double t0, const Vector3& direction, const IdealGas& gas)
      : p0_(p0), t0_(t0), direction_(direction), gas_(gas) {}
  BoundaryType type() const override { return BoundaryType::inflow_total; }
  Primitive ghost(const BoundaryFace&, const Primitive& inside) const override {
    return inflow_total_state(inside, p0_, t0_, direction_, gas_);
  }

 private:
  double p0_, t0_;
  Vector3 direction_;
  IdealGas gas_;
};

/// Subsonic inflow at a prescribed velocity (uniform or a parabolic channel profile) and temperature.
class InflowVelocityCondition final : public BoundaryCondition {
 public:
  InflowVelocityCondition(const BoundarySpec& spec, const IdealGas& gas)
      : velocity_(spec.wall_velocity),
        temperature_(spec.temperature),
        parabolic_(spec.profile == InflowProfile::parabolic),
        axis_(spec.profile_axis),
        low_(spec.profile_low),
        high_(spec.profile_high),
        gas_(gas) {}
  BoundaryType type() const override { return BoundaryType::inflow_velocity; }
  Primitive ghost(const BoundaryFace& face, const Primitive& inside) const override {
    double factor = 1.0;
    if (parabolic_) {
      const double s = std::clamp((face.centre[axis_] - low_) / (high_ - low_), 0.0, 1.0);
      factor = 4.0 * s * (1.0 - s);
    }
    return inflow_velocity_state(inside, factor * velocity_, temperature_, gas_);
  }
  bool prescribes_face_value() const override { return true; }

 private:
  Vector3 velocity_;
  double temperature_;
  bool parabolic_;
  int axis_;
  double low_, high_;
  IdealGas gas_;
};

/// Subsonic outflow at static pressure.
class OutflowPressureCondition final : public BoundaryCondition {
 public:
  OutflowPressureCondition(double p, const IdealGas& gas) : p_(p), gas_(gas) {}
  BoundaryType type() const override { return BoundaryType::outflow_pressure; }
  Primitive ghost(const BoundaryFace& face, const Primitive& inside) const override {
    return outflow_pressure_state(inside, p_, face.normal, gas_);
  }

 private:
  double p_;
  IdealGas gas_;
};

/// Slip wall or symmetry plane: the mirror state; the face value is the mean of the two sides.
class MirrorCondition final : public BoundaryCondition {
 public:
  explicit MirrorCondition(BoundaryType type) : type_(type) {}
  BoundaryType type() const override { return type_; }
  Primitive ghost(const BoundaryFace& face, const Primitive& inside) const override {
    return mirror_state(inside, face.normal, face.grid_speed);
  }
  Primitive face_value(const BoundaryFace& face, const Primitive& inside) const override {
    return 0.5 * (inside + ghost(face, inside));
  }
  bool mirrored() const override { return true; }
  bool viscous() const override { return false; }

 private:
  BoundaryType type_;
};

/// No-slip wall moving with the face's wall velocity, adiabatic (t_wall = 0) or isothermal.
class NoSlipCondition final : public BoundaryCondition {
 public:
  NoSlipCondition(double t_wall, const IdealGas& gas) : t_wall_(t_wall), gas_(gas) {}
  BoundaryType type() const override {
    return t_wall_ > 0.0 ? BoundaryType::wall_isothermal : BoundaryType::wall_adiabatic;
  }
  Primitive ghost(const BoundaryFace& face, const Primitive& inside) const override {
    return no_slip_state(inside, face.wall_velocity, t_wall_, gas_);
  }
  Primitive face_value(const BoundaryFace& face, const Primitive& inside) const override {
    Primitive w = inside;
    w[1] = face.wall_velocity.x();
    w[2] = face.wall_velocity.y();
    w[3] = face.wall_velocity.z();
    if (t_wall_ > 0.0) w[0] = inside[4] / (gas_.gas_constant * t_wall_);
    return w;
  }
  bool mirrored() const override { return true; }
  bool prescribes_face_value() const override { return true; }
  bool conducts_heat() const override { return t_wall_ > 0.0; }

 private:
  double t_wall_;
  IdealGas gas_;
};

}  // namespace

/// The exact state of a verification problem on the face.
class DirichletCondition final : public BoundaryCondition {
 public:
  BoundaryType type() const override { return BoundaryType::dirichlet; }
  Primitive ghost(const BoundaryFace& face, const Primitive&) const override {
    BFSI_REQUIRE(static_cast<bool>(exact_), core::LogicError("dirichlet patch without set_dirichlet()"));
    return exact_(face.centre, face.time);
  }
  bool prescribes_face_value() const override { return true; }
  void set(std::function<Primitive(const Vector3&, double)> exact) { exact_ = std::move(exact); }

 private:
  std::function<Primitive(const Vector3&, double)> exact_;
};

BoundaryTable::BoundaryTable(const mesh::Mesh& mesh, const Settings& settings, const Primitive& freestream)
    : mesh_(mesh) {
  const auto& patches = mesh_.patches();
  std::vector<const BoundarySpec*> of_patch(patches.size(), nullptr);
  for (const BoundarySpec& b : settings.boundaries) {
    bool found = false;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      if (patches[p].name == b.patch) {
        of_patch[p] = &b;
        found = true;
      }
    }
    if (!found) (void)mesh_.patch(b.patch);  // throws with the list of patches
  }
  const IdealGas& gas = settings.gas;
  conditions_.resize(patches.size());
  patch_of_.assign(static_cast<std::size_t>(mesh_.n_boundary_faces()), 0);
  wall_velocity_.assign(static_cast<std::size_t>(mesh_.n_boundary_faces()), Vector3::Zero());
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (patches[p].n_faces == 0) continue;
    const BoundarySpec* spec = of_patch[p];
    BFSI_REQUIRE(spec != nullptr,
                 core::InputError(fmt::format("patch '{}' has no boundary condition: add a [[fluid.fv.boundary]] "
                                              "table with patch = \"{}\"",
                                              patches[p].name, patches[p].name)));
    std::unique_ptr<BoundaryCondition> bc;
    switch (spec->type) {
      case BoundaryType::farfield: {
        auto far = std::make_unique<FarFieldCondition>(settings, freestream);
        farfields_.push_back(far.get());
        bc = std::move(far);
        break;
      }
      case BoundaryType::inflow_total: {
        const double m2 = settings.freestream.mach * settings.freestream.mach;
        const double ratio = 1.0 + 0.5 * (gas.gamma - 1.0) * m2;
        const double p0 = spec->pressure > 0.0
                              ? spec->pressure
                              : settings.freestream.pressure * std::pow(ratio, gas.gamma / (gas.gamma - 1.0));
        const double t0 = spec->temperature > 0.0 ? spec->temperature : settings.freestream.temperature * ratio;
        const Vector3 direction =
            spec->direction.norm() > 0.0 ? Vector3(spec->direction.normalized()) : settings.freestream.direction();
        bc = std::make_unique<InflowTotalCondition>(p0, t0, direction, gas);
        break;
      }
      case BoundaryType::inflow_velocity:
        bc = std::make_unique<InflowVelocityCondition>(*spec, gas);
        break;
      case BoundaryType::outflow_pressure:
        bc = std::make_unique<OutflowPressureCondition>(spec->pressure, gas);
        break;
      case BoundaryType::slip_wall:
      case BoundaryType::symmetry:
        bc = std::make_unique<MirrorCondition>(spec->type);
        break;
      case BoundaryType::wall_adiabatic:
        bc = std::make_unique<NoSlipCondition>(0.0, gas);
        break;
      case BoundaryType::wall_isothermal:
        bc = std::make_unique<NoSlipCondition>(spec->temperature, gas);
        break;
      case BoundaryType::dirichlet: {
        auto d = std::make_unique<DirichletCondition>();
        dirichlet_.push_back(d.get());
        bc = std::move(d);
        break;
      }
    }
    conditions_[p] = std::move(bc);
    for (Index f = patches[p].first_face; f < patches[p].first_face + patches[p].n_faces; ++f) {
      patch_of_[slot(f)] = p;
      wall_velocity_[slot(f)] = spec->wall_velocity;
    }
  }
}

BoundaryFace BoundaryTable::face(Index f, double t, double grid_speed) const {
  BoundaryFace b;
  b.face = f;
  b.normal = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
  b.centre = mesh_.face_centre(f);
  b.grid_speed = grid_speed;
  b.wall_velocity = wall_velocity_[slot(f)];
  b.time = t;
  return b;
}

Vector3 BoundaryTable::ghost_point(Index f) const {
  const Vector3& xf = mesh_.face_centre(f);
  if (!condition(f).mirrored()) return xf;
  const Vector3 xc = mesh_.cell_centre(mesh_.owner(f));
  const Vector3 n = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
  return xc + 2.0 * (xf - xc).dot(n) * n;
}

void BoundaryTable::set_wall_velocity(const std::string& name, std::span<const Vector3> velocities) {
  const mesh::Patch& patch = mesh_.patch(name);
  BFSI_REQUIRE(static_cast<Index>(velocities.size()) == patch.n_faces,
               core::LogicError(fmt::format("{} wall velocities for the {} faces of patch '{}'", velocities.size(),
                                            patch.n_faces, name)));
  for (Index k = 0; k < patch.n_faces; ++k)
    wall_velocity_[slot(patch.first_face + k)] = velocities[static_cast<std::size_t>(k)];
}

void BoundaryTable::set_wall_velocity(const std::string& name, const Vector3& velocity) {
  const mesh::Patch& patch = mesh_.patch(name);
  for (Index k = 0; k < patch.n_faces; ++k) wall_velocity_[slot(patch.first_face + k)] = velocity;
}

void BoundaryTable::set_wall_velocities(std::vector<Vector3> velocities) {
  BFSI_REQUIRE(velocities.size() == wall_velocity_.size(),
               core::LogicError(
                   fmt::format("{} wall velocities for {} boundary faces", velocities.size(), wall_velocity_.size())));
  wall_velocity_ = std::move(velocities);
}

void BoundaryTable::set_dirichlet(std::function<Primitive(const Vector3&, double)> exact) {
  for (DirichletCondition* d : dirichlet_) d->set(exact);
}

void BoundaryTable::set_circulation(double gamma) {
  for (FarFieldCondition* f : farfields_) f->set_circulation(gamma);
}

}  // namespace bfsi::fluid::fv
