// A small turbulent flat plate (TMR layout, 16 x 16 cells, Mach 0.2, first order, SST) for the unit and
// URANS tests of the turbulence equations: fast, not converged in the mesh.
#pragma once

#include <cmath>
#include <utility>

#include "fluid/fv/settings.hpp"
#include "mesh/flat_plate.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::fluid::fv::testing {

inline mesh::Mesh plate_mesh() {
  mesh::FlatPlateSpec spec;
  spec.cells_runup = 4;
  spec.cells_plate = 12;
  spec.cells_normal = 16;
  return mesh::Mesh(mesh::generate_flat_plate(spec));
}

inline Settings plate_settings() {
  Settings s;
  s.viscous = true;
  s.order = 1;
  s.freestream.mach = 0.2;
  s.freestream.temperature = 300.0;
  s.freestream.pressure = 114454.65;
  s.turbulence.model = TurbulenceModel::sst;
  s.turbulence.intensity = 3.873e-4;
  s.turbulence.viscosity_ratio = 0.009;
  s.cfl = 50.0;
  s.threads = 1;
  const std::pair<const char*, BoundaryType> patches[] = {{"inflow", BoundaryType::inflow_total},
                                                          {"outflow", BoundaryType::outflow_pressure},
                                                          {"top", BoundaryType::farfield},
                                                          {"symmetry", BoundaryType::symmetry},
                                                          {"plate", BoundaryType::wall_adiabatic}};
  for (const auto& [name, type] : patches) {
    BoundarySpec b;
    b.patch = name;
    b.type = type;
    if (type == BoundaryType::outflow_pressure) b.pressure = s.freestream.pressure;
    if (type == BoundaryType::inflow_total) {
      const double ratio = 1.0 + 0.2 * 0.04;
      b.pressure = s.freestream.pressure * std::pow(ratio, 3.5);
      b.temperature = 300.0 * ratio;
    }
    s.boundaries.push_back(b);
  }
  return s;
}

}  // namespace bfsi::fluid::fv::testing
