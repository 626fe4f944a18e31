// Carrying a finite-volume run over onto a new mesh of the same region (re-meshing): the conservative
// state and the BDF2 history of the solver, remapped conservatively through the exact cell overlaps.
#pragma once

#include <memory>

#include "fluid/fv/solver.hpp"

namespace bfsi::fluid::fv {

/// What a transfer did. The conservation errors are |sum V U after - before| / sum V |U| before, for
/// the mass, the momentum (both components together) and the energy of the current level.
struct TransferReport {
  Index cells_before = 0, cells_after = 0;
  double mass_error = 0.0, momentum_error = 0.0, energy_error = 0.0;
  bool kept_history = false;  ///< U^(n-1) carried over (false: the next step is a BDF1 step)
};

/// A solver on `mesh`, a new 2D mesh of exactly the region `from`'s mesh covers now (mesh::remesh),
/// that carries on `from`'s run: time, step count and every conservative variable (flow and
/// turbulence), remapped by mesh::remap_conservative (order 2: with mesh::limited_gradients; order 1:
/// cell averages alone), and the BDF2 history of a moving mesh. For the history the new mesh is given
/// the old mesh's motion over the last step: its nodes are mapped back to the previous level by the
/// old mesh's piecewise-linear motion (mesh::map_points), U^(n-1) is remapped onto that configuration
/// from the old mesh's, and the previous volumes and swept volumes follow from it, so that the
/// geometric conservation law holds on the new mesh in the next step. Where that configuration is
/// not a valid mesh, U^(n-1) is dropped and the next step is BDF1 (the report says which).
std::unique_ptr<Solver> transfer_solution(const Solver& from, mesh::Mesh mesh, int order,
                                          TransferReport* report = nullptr);

}  // namespace bfsi::fluid::fv
