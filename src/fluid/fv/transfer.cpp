// Solution transfer onto a new mesh.
#include "fluid/fv/transfer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "fluid/fv/ale.hpp"
#include "mesh/motion_quality.hpp"
#include "mesh/remap.hpp"

namespace bfsi::fluid::fv {
namespace {

/// Variables stored per cell in `values` (n_vars blocks of n cells).
int variables_of(std::size_t n_values, Index n_cells) {
  return int(n_values / std::size_t(n_cells));
}

/// U remapped from `source` to `target` (order 2: with limited gradients).
std::vector<double> remap(const mesh::Mesh& source, const mesh::Mesh& target, const std::vector<double>& values,
                          int order) {
  const int n_vars = variables_of(values.size(), source.n_cells());
  const mesh::CellOverlap overlap = mesh::intersect_meshes(source, target);
  std::vector<Vector3> gradients;
  if (order >= 2) gradients = mesh::limited_gradients(source, values, n_vars);
  return mesh::remap_conservative(source, target, overlap, values, n_vars, gradients);
}

/// Integrals of variables 0..4 over the mesh (structure of arrays), and of their magnitudes.
std::array<double, 10> totals(const mesh::Mesh& m, const std::vector<double>& values) {
  std::array<double, 10> t{};
  const auto n = std::size_t(m.n_cells());
  for (std::size_t k = 0; k < 5; ++k) {
    for (std::size_t c = 0; c < n; ++c) {
      const double v = m.cell_volume(Index(c)) * values[k * n + c];
      t[k] += v;
      t[5 + k] += std::abs(v);
    }
  }
  return t;
}

}  // namespace

std::unique_ptr<Solver> transfer_solution(const Solver& from, mesh::Mesh mesh, int order, TransferReport* report) {
  BFSI_REQUIRE(order == 1 || order == 2,
               core::InputError(fmt::format("re-meshing: transfer order {} is not 1 or 2", order)));
  const mesh::Mesh& old = from.mesh();
  const StepSnapshot before = from.save_step();
  auto next = std::make_unique<Solver>(std::move(mesh), from.settings());
  const mesh::Mesh& fresh = next->mesh();

  StepSnapshot s = next->save_step();
  s.time = before.time;
  s.steps = before.steps;
  s.discrete.conservative = remap(old, fresh, before.discrete.conservative, order);
  s.discrete.has_residual = false;
  s.discrete.circulation = before.discrete.circulation;
  s.moving = before.moving;
  s.grid_speeds.assign(std::size_t(fresh.n_faces()), 0.0);
  s.wall_velocities.clear();

  const TimeLevels& was = before.levels;
  TimeLevels& levels = s.levels;
  levels = TimeLevels{};
  levels.dt_previous = was.dt_previous;
  levels.volume_current.resize(std::size_t(fresh.n_cells()));
  for (Index c = 0; c < fresh.n_cells(); ++c) levels.volume_current[std::size_t(c)] = fresh.cell_volume(c);
  bool kept = false;
  if (was.has_previous()) {
    if (was.nodes_previous.empty()) {
      // The old mesh was at rest over the last step: so is the new one.
      levels.previous = remap(old, fresh, was.previous, order);
      levels.volume_previous = levels.volume_current;
      kept = true;
    } else {
      // The new mesh moved as the old one did: its nodes at the previous level.
      std::vector<Vector3> back = mesh::map_points(old, was.nodes_previous, fresh.nodes());
      if (mesh::assess_motion(fresh, back).valid()) {
        mesh::Mesh old_then = old, fresh_then = fresh;
        old_then.set_nodes(was.nodes_previous);
        fresh_then.set_nodes(back);
        levels.previous = remap(old_then, fresh_then, was.previous, order);
        levels.volume_previous.resize(std::size_t(fresh.n_cells()));
        for (Index c = 0; c < fresh.n_cells(); ++c) levels.volume_previous[std::size_t(c)] = fresh_then.cell_volume(c);
        levels.swept_previous = swept_volumes(fresh, back, fresh.nodes());
        levels.nodes_previous = std::move(back);
        kept = true;
      }
    }
  }
  if (!kept) levels.dt_previous = 0.0;
  next->restore_step(s);

  if (report != nullptr) {
    const std::array<double, 10> a = totals(old, before.discrete.conservative);
    const std::array<double, 10> b = totals(fresh, s.discrete.conservative);
    report->cells_before = old.n_cells();
    report->cells_after = fresh.n_cells();
    report->mass_error = std::abs(b[0] - a[0]) / a[5];
    report->momentum_error = std::hypot(b[1] - a[1], b[2] - a[2]) / std::max(1e-300, std::hypot(a[6], a[7]));
    report->energy_error = std::abs(b[4] - a[4]) / a[9];
    report->kept_history = kept;
  }
  return next;
}

}  // namespace bfsi::fluid::fv
