// Pseudo-time solvers: LU-SGS, GMRES + ILU(0), Newton-Krylov.
#include "fluid/fv/pseudo_time_solver.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

namespace {

/// Recursive coordinate bisection: splits `cells` at the median of the cell centres along the
/// longest side of their bounding box into parts first .. first + count - 1 of nearly equal size.
void bisect(const mesh::Mesh& mesh, std::span<Index> cells, int first, int count, std::vector<int>& part) {
  if (count == 1) {
    for (const Index c : cells) part[static_cast<std::size_t>(c)] = first;
    return;
  }
  Eigen::AlignedBox3d box;
  for (const Index c : cells) box.extend(mesh.cell_centre(c));
  Eigen::Index axis = 0;
  box.sizes().maxCoeff(&axis);
  const int left = count / 2;
  const auto middle = cells.begin() + static_cast<std::ptrdiff_t>(cells.size() * static_cast<std::size_t>(left) /
                                                                  static_cast<std::size_t>(count));
  std::nth_element(cells.begin(), middle, cells.end(), [&](Index a, Index b) {
    const double xa = mesh.cell_centre(a)[axis], xb = mesh.cell_centre(b)[axis];
    return xa < xb || (xa == xb && a < b);
  });
  bisect(mesh, {cells.begin(), middle}, first, left, part);
  bisect(mesh, {middle, cells.end()}, first + left, count - left, part);
}

}  // namespace

CellParts::CellParts(const mesh::Mesh& mesh, int parts) {
  const Index n = mesh.n_cells();
  const int count = std::clamp(parts, 1, std::max<int>(1, static_cast<int>(n)));
  part.assign(static_cast<std::size_t>(n), 0);
  std::vector<Index> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), Index{0});
  if (count > 1) bisect(mesh, all, 0, count, part);
  cells.assign(static_cast<std::size_t>(count), {});
  for (Index c = 0; c < n; ++c) cells[static_cast<std::size_t>(part[static_cast<std::size_t>(c)])].push_back(c);
}

std::unique_ptr<PseudoTimeSolver> make_pseudo_time_solver(const mesh::Mesh& mesh, const Settings& settings,
                                                          const Primitive& freestream, int threads) {
  switch (settings.linear_solver) {
    case LinearSolver::lusgs:
      BFSI_REQUIRE(!settings.preconditioning.enabled,
                   core::InputError("fluid.fv.time.linear_solver: lusgs has no low-Mach preconditioning; use gmres "
                                    "or newton_krylov with fluid.fv.preconditioning.enabled = true"));
      return std::make_unique<LuSgsSolver>(mesh, settings.gas, threads);
    case LinearSolver::gmres:
      return std::make_unique<GmresSolver>(mesh, settings, freestream, threads);
    case LinearSolver::newton_krylov:
      return std::make_unique<NewtonKrylovSolver>(mesh, settings, freestream, threads);
  }
  return std::make_unique<GmresSolver>(mesh, settings, freestream, threads);
}

int LuSgsSolver::solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) {
  const PseudoTimeOperator& op = step.pseudo_time;
  const FaceSpeeds speeds = step.residual.grid_speeds();
  const Index nc = mesh_.n_cells();
  std::vector<double> diag(static_cast<std::size_t>(nc));
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    double sum = 0.0;
    for (Index f : mesh_.cell_faces(c)) sum += op.convective_radius(f) + 2.0 * op.viscous_radius(f);
    diag[static_cast<std::size_t>(c)] = op.scalar_diagonal(c) + 0.5 * sum;
  }
  auto off_diagonal = [&](Index f, int sign, Index j, const State& duj) {
    const Vector3 unit = sign * mesh_.face_area(f) / mesh_.face_area_magnitude(f);
    const double vg = sign * speeds(f);
    const Primitive wj = step.state.primitive(j);
    const Primitive wnew = to_primitive(step.state.conservative(j) + duj, gas_);
    State df = State::Zero();
    if (physical(wnew))
      df = (euler_flux(wnew, unit, vg, gas_) - euler_flux(wj, unit, vg, gas_)) * mesh_.face_area_magnitude(f);
    const double lambda = op.convective_radius(f) + 2.0 * op.viscous_radius(f);
    return State(0.5 * (df - lambda * duj));
  };
  du.assign(static_cast<std::size_t>(nc), State::Zero());
  // Symmetric Gauss-Seidel on each thread's part of the cells alone (block Jacobi over the parts):
  // neighbours in other parts are left out of the sweeps.
#pragma omp parallel for num_threads(parts_.n_parts()) schedule(static, 1)
  for (int p = 0; p < parts_.n_parts(); ++p) {
    const std::vector<Index>& cells = parts_.cells[static_cast<std::size_t>(p)];
    auto in_part = [&](Index j) { return j >= 0 && parts_.part[static_cast<std::size_t>(j)] == p; };
    for (const Index c : cells) {
      State r = rhs[static_cast<std::size_t>(c)];
      const auto faces = mesh_.cell_faces(c);
      const auto signs = mesh_.cell_face_signs(c);
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const Index f = faces[k];
        const Index j = signs[k] > 0 ? mesh_.neighbour(f) : mesh_.owner(f);
        if (j < c && in_part(j)) r -= off_diagonal(f, signs[k], j, du[static_cast<std::size_t>(j)]);
      }
      du[static_cast<std::size_t>(c)] = r / diag[static_cast<std::size_t>(c)];
    }
    for (auto it = cells.rbegin(); it != cells.rend(); ++it) {
      const Index c = *it;
      State r = State::Zero();
      const auto faces = mesh_.cell_faces(c);
      const auto signs = mesh_.cell_face_signs(c);
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const Index f = faces[k];
        const Index j = signs[k] > 0 ? mesh_.neighbour(f) : mesh_.owner(f);
        if (j > c && in_part(j)) r += off_diagonal(f, signs[k], j, du[static_cast<std::size_t>(j)]);
      }
      du[static_cast<std::size_t>(c)] -= r / diag[static_cast<std::size_t>(c)];
    }
  }
  return 1;
}

GmresSolver::GmresSolver(const mesh::Mesh& mesh, const Settings& settings, const Primitive& freestream, int threads)
    : mesh_(mesh), settings_(settings), threads_(threads) {
  const double c_inf = sound_speed(freestream, settings.gas);
  scale_ << freestream[0], freestream[0] * c_inf, freestream[0] * c_inf, freestream[0] * c_inf,
      freestream[4] / (settings.gas.gamma - 1.0);
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(mesh.n_cells()));
  for (Index f = 0; f < mesh.n_interior_faces(); ++f) {
    neighbours[static_cast<std::size_t>(mesh.owner(f))].push_back(mesh.neighbour(f));
    neighbours[static_cast<std::size_t>(mesh.neighbour(f))].push_back(mesh.owner(f));
  }
  for (auto& row : neighbours) {  // assemble() writes each off-diagonal block from one face
    std::sort(row.begin(), row.end());
    BFSI_REQUIRE(std::adjacent_find(row.begin(), row.end()) == row.end(),
                 core::InputError("fluid.fv.time.linear_solver: two cells share more than one face; use lusgs"));
  }
  jacobian_ = BlockSystem(neighbours);
  jacobian_.set_parts(CellParts(mesh, threads).part);
  boundary_.assign(static_cast<std::size_t>(mesh.n_boundary_faces()), Block::Zero());
}

Eigen::VectorXd GmresSolver::pack(const std::vector<State>& v) {
  Eigen::VectorXd b(static_cast<Eigen::Index>(kNumVars * v.size()));
  for (std::size_t c = 0; c < v.size(); ++c) b.segment<kNumVars>(static_cast<Eigen::Index>(kNumVars * c)) = v[c];
  return b;
}

void GmresSolver::unpack(const Eigen::VectorXd& x, std::vector<State>& v) {
  v.resize(static_cast<std::size_t>(x.size() / kNumVars));
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = x.segment<kNumVars>(static_cast<Eigen::Index>(kNumVars * c));
}

void GmresSolver::assemble(const ImplicitStep& step) {
  const IdealGas& gas = settings_.gas;
  const FaceSpeeds speeds = step.residual.grid_speeds();
  const Index nf = mesh_.n_faces(), ni = mesh_.n_interior_faces();
  // Per face the blocks J_l = d(flux)/d(U owner), J_r = d(flux)/d(U neighbour) and the viscous
  // radius lv: an interior face writes A(o, nb) = J_r - lv I and A(nb, o) = -J_l - lv I (no two faces
  // join the same two cells), a boundary face keeps J_l + lv I for its cell's diagonal.
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index f = 0; f < nf; ++f) {
    const Index o = mesh_.owner(f), nb = mesh_.neighbour(f);
    const double mag = mesh_.face_area_magnitude(f), vg = speeds(f);
    const Vector3 unit = mesh_.face_area(f) / mag;
    const State uo = step.state.conservative(o);
    const State un = nb >= 0 ? step.state.conservative(nb) : State::Zero();
    auto flux_of = [&](const State& ul, const State& ur) {
      const Primitive wl = to_primitive(ul, gas);
      const Primitive wr = nb >= 0 ? to_primitive(ur, gas) : step.boundaries.ghost(f, wl, step.time, vg);
      return State(convective_flux(settings_.flux, wl, wr, unit, vg, gas, settings_.flux_options) * mag);
    };
    const State base = flux_of(uo, un);
    const Block lv = step.pseudo_time.viscous_radius(f) * Block::Identity();
    Block left = Block::Zero(), right = Block::Zero();
    for (int k = 0; k < kNumVars; ++k) {
      const double eps = 1e-7 * (std::abs(uo[k]) + scale_[k]);
      State up = uo;
      up[k] += eps;
      left.col(k) = (flux_of(up, un) - base) / eps;
      if (nb >= 0) {
        const double epsr = 1e-7 * (std::abs(un[k]) + scale_[k]);
        State ur = un;
        ur[k] += epsr;
        right.col(k) = (flux_of(uo, ur) - base) / epsr;
      }
    }
    if (nb >= 0) {
      jacobian_.block(o, nb) = (right - lv).cast<float>();
      jacobian_.block(nb, o) = (-left - lv).cast<float>();
    } else {
      boundary_[static_cast<std::size_t>(f - ni)] = left + lv;
    }
  }
  // A(c, c) = D_c + its boundary faces' blocks - sum_j A(j, c): a face's flux leaves one cell and
  // enters the other, so its owner and neighbour blocks cancel in each column.
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < mesh_.n_cells(); ++c) {
    Block d = step.pseudo_time.diagonal(c);
    for (const Index f : mesh_.cell_faces(c)) {
      const Index o = mesh_.owner(f), nb = mesh_.neighbour(f);
      if (nb < 0)
        d += boundary_[static_cast<std::size_t>(f - ni)];
      else
        d -= jacobian_.block(o == c ? nb : o, c).cast<double>();
    }
    jacobian_.diagonal(c) = d.cast<float>();
  }
  jacobian_.factorize();
}

int GmresSolver::solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) {
  assemble(step);
  Eigen::VectorXd x;
  const int iterations = jacobian_.gmres(pack(rhs), x, settings_.krylov_tolerance, settings_.krylov_iterations,
                                         settings_.krylov_iterations);
  unpack(x, du);
  return iterations;
}

int NewtonKrylovSolver::solve(const ImplicitStep& step, const std::vector<State>& rhs, std::vector<State>& du) {
  assemble(step);
  const auto n = static_cast<std::size_t>(mesh_.n_cells());
  const IdealGas& gas = settings_.gas;
  if (perturbed_.n_cells() != step.state.n_cells() || perturbed_.n_vars() != step.state.n_vars()) {
    perturbed_ = FlowState(step.state.n_cells(), step.state.n_vars());
    r_perturbed_ = step.residual.make_residual(step.state.n_vars());
  }
  // y = D v + [R(U + eps v) - R(U)] / eps, with eps such that no conservative variable moves by more
  // than 1e-7 of its free-stream magnitude (the variables differ by 1e5 in size).
  auto product = [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) {
    double largest = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      for (int k = 0; k < kNumVars; ++k) {
        largest = std::max(largest, std::abs(v[static_cast<Eigen::Index>(kNumVars * c) + k]) / scale_[k]);
      }
    }
    y = Eigen::VectorXd::Zero(v.size());
    if (largest == 0.0) return;
    const double eps = 1e-7 / largest;
    perturbed_.conservative().data() = step.state.conservative().data();
    for (std::size_t c = 0; c < n; ++c) {
      for (int k = 0; k < kNumVars; ++k) {
        perturbed_.conservative()(k, static_cast<Index>(c)) += eps * v[static_cast<Eigen::Index>(kNumVars * c) + k];
      }
    }
    perturbed_.update_primitives(gas, threads_);
    step.residual.evaluate(perturbed_, step.time, step.order, r_perturbed_);
    for (std::size_t c = 0; c < n; ++c) {
      const auto ci = static_cast<Index>(c);
      const auto seg = static_cast<Eigen::Index>(kNumVars * c);
      y.segment<kNumVars>(seg) = step.pseudo_time.apply_diagonal(ci, v.segment<kNumVars>(seg)) +
                                 (r_perturbed_.cell(ci) - step.r0.cell(ci)) / eps;
    }
  };
  Eigen::VectorXd x;
  const int iterations = jacobian_.gmres(product, pack(rhs), x, settings_.krylov_tolerance, settings_.krylov_iterations,
                                         settings_.krylov_iterations);
  unpack(x, du);
  return iterations;
}

}  // namespace bfsi::fluid::fv
