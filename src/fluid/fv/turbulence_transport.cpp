// The SST and k-epsilon transport equations on the mesh: gradients, eddy viscosity, sources, the
// k-epsilon wall functions, the M-matrix operator and its positivity-preserving Gauss-Seidel update.
#include "fluid/fv/turbulence_transport.hpp"

#include <Eigen/LU>

#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace bfsi::fluid::fv {

namespace {

std::vector<std::string> no_slip_patches(const Settings& settings) {
  std::vector<std::string> names;
  for (const BoundarySpec& b : settings.boundaries) {
    if (is_no_slip(b.type)) names.push_back(b.patch);
  }
  return names;
}

/// Conditions whose outside state is the free stream (an inflow sees k_inf and omega_inf).
bool takes_freestream(BoundaryType t) {
  return t == BoundaryType::farfield || t == BoundaryType::inflow_total || t == BoundaryType::inflow_velocity ||
         t == BoundaryType::dirichlet;
}

}  // namespace

TurbulenceTransport::TurbulenceTransport(const mesh::Mesh& mesh, const Settings& settings,
                                         const BoundaryTable& boundaries, const Primitive& freestream, int threads)
    : mesh_(mesh),
      settings_(settings.turbulence),
      gas_(settings.gas),
      boundaries_(boundaries),
      threads_(threads),
      inf_(freestream_turbulence(freestream[0], velocity(freestream).norm(),
                                 viscosity(temperature(freestream, settings.gas), settings.gas),
                                 settings.turbulence.intensity, settings.turbulence.viscosity_ratio)),
      wall_(mesh, no_slip_patches(settings), threads) {
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  const auto nf = static_cast<std::size_t>(mesh.n_faces());
  inf_second_ = k_epsilon() ? freestream_epsilon(inf_) : inf_.omega;
  if (k_epsilon()) {
    wall_mu_.assign(static_cast<std::size_t>(mesh.n_boundary_faces()), -1.0);
    wall_y_star_.assign(wall_mu_.size(), 0.0);
    wall_epsilon_factor_.assign(nc, 0.0);
  }
  outflow_.assign(static_cast<std::size_t>(mesh.n_boundary_faces()), 0);
  mu_t_.assign(nc, 0.0);
  f1_.assign(nc, 1.0);
  for (int v = 0; v < 2; ++v) {
    grad_[v].assign(nc, Vector3::Zero());
    psi_[v].assign(nc, 1.0);
    correction_[v].assign(nc, 0.0);
    source_[v].assign(nc, 0.0);
    rate_[v].assign(nc, 0.0);
    old_[v].assign(nc, 0.0);
    diag_[v].assign(nc, 0.0);
    rhs_[v].assign(nc, 0.0);
    owner_row_[v].assign(nf, 0.0);
    neighbour_row_[v].assign(nf, 0.0);
    diffusion_area_[v].assign(nf, 0.0);
  }
}

void TurbulenceTransport::mesh_moved() {
  wall_.update();
}

Index TurbulenceTransport::begin_physical_step(const PhysicalStep& step) {
  const auto n = static_cast<std::size_t>(mesh_.n_cells());
  BFSI_REQUIRE(step.dt > 0.0 && step.u_n.size() >= (kOmega + 1) * n &&
                   (step.c == 0.0 || step.u_previous.size() == step.u_n.size()),
               core::LogicError("TurbulenceTransport: a physical step whose levels do not fit the mesh"));
  time_diag_.assign(n, 0.0);
  time_rhs_[0].assign(n, 0.0);
  time_rhs_[1].assign(n, 0.0);
  Index first_order = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const double phi_n[2] = {step.u_n[kK * n + c] / step.u_n[c], step.u_n[kOmega * n + c] / step.u_n[c]};
    double diag = step.a, rhs[2] = {step.b * phi_n[0], step.b * phi_n[1]};
    if (step.c != 0.0) {
      const double rho = step.u_previous[c];
      rhs[0] -= step.c * step.u_previous[kK * n + c] / rho;
      rhs[1] -= step.c * step.u_previous[kOmega * n + c] / rho;
      if (!(rhs[0] >= 0.0 && rhs[1] >= 0.0)) {
        diag = 1.0;
        rhs[0] = phi_n[0];
        rhs[1] = phi_n[1];
        ++first_order;
      }
    }
    time_diag_[c] = diag / step.dt;
    time_rhs_[0][c] = rhs[0] / step.dt;
    time_rhs_[1][c] = rhs[1] / step.dt;
  }
  return first_order;
}

void TurbulenceTransport::end_physical_step() {
  time_diag_.clear();
  time_rhs_[0].clear();
  time_rhs_[1].clear();
}

void TurbulenceTransport::initialise(FlowState& state) const {
  ConservativeValues& u = state.conservative();
  for (Index c = 0; c < state.n_cells(); ++c) {
    u(kK, c) = u(0, c) * inf_.k;
    u(kOmega, c) = u(0, c) * inf_second_;
  }
}

double TurbulenceTransport::normal_distance(Index f, Index c) const {
  const Vector3 n = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
  return std::abs((mesh_.cell_centre(c) - mesh_.face_centre(f)).dot(n));
}

double TurbulenceTransport::wall_y_star(Index f) const {
  if (wall_y_star_.empty() || f < mesh_.n_interior_faces()) return 0.0;
  return wall_y_star_[static_cast<std::size_t>(f - mesh_.n_interior_faces())];
}

double TurbulenceTransport::wall_omega(Index f, const FlowState& state) const {
  const Index o = mesh_.owner(f);
  const Primitive w = state.primitive(o);
  const Vector3 n = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
  const double d1 = std::abs((mesh_.cell_centre(o) - mesh_.face_centre(f)).dot(n));
  return sst_wall_omega(viscosity(temperature(w, gas_), gas_), w[0], d1);
}

namespace {

/// The deviatoric shear 2 S^d_ij S^d_ij and the strain-rate magnitude sqrt(2 S_ij S_ij) of cell c.
std::pair<double, double> shear_of(const GradientField& grad, Index c) {
  Matrix3 g;  // g(a, b) = du_a / dx_b
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) g(a, b) = grad(a + 1, b, c);
  }
  const Matrix3 s = 0.5 * (g + g.transpose());
  const double divergence = g.trace();
  const double strain2 = 2.0 * s.squaredNorm();  // 2 S_ij S_ij
  return {std::max(strain2 - 2.0 / 3.0 * divergence * divergence, 0.0), std::sqrt(strain2)};
}

}  // namespace

std::pair<Index, Index> TurbulenceTransport::wall_faces_in_sublayer() const {
  Index walls = 0, sublayer = 0;
  const double y_switch = log_law_switch();
  for (std::size_t b = 0; b < wall_mu_.size(); ++b) {
    if (wall_mu_[b] < 0.0) continue;
    ++walls;
    if (wall_y_star_[b] <= y_switch) ++sublayer;
  }
  return {walls, sublayer};
}

void TurbulenceTransport::prepare(const FlowState& state, const GradientField& grad) {
  if (k_epsilon()) {
    prepare_k_epsilon(state, grad);
  } else {
    prepare_sst(state, grad);
  }
}

void TurbulenceTransport::prepare_k_epsilon(const FlowState& state, const GradientField& grad) {
  const PrimitiveValues& w = state.primitive();
  const Index nc = mesh_.n_cells(), ni = mesh_.n_interior_faces();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const Primitive wc = w.flow(c);
    const double rho = wc[0], k = w(kK, c), epsilon = w(kEpsilon, c);
    const double mu_t = ke_eddy_viscosity(rho, k, epsilon);
    const KEpsilonSources src = ke_sources(rho, k, epsilon, mu_t, shear_of(grad, c).first);
    mu_t_[i] = mu_t;
    source_[0][i] = src.production_k;
    rate_[0][i] = src.destruction_k;
    source_[1][i] = src.production_epsilon;
    rate_[1][i] = src.destruction_epsilon;
    // The wall cells: P_k and epsilon of the k equation from the wall function of each no-slip face,
    // averaged with the face areas when a cell has several.
    double area = 0.0, production = 0.0, rate = 0.0, factor = 0.0;
    for (const Index f : mesh_.cell_faces(c)) {
      if (mesh_.neighbour(f) >= 0 || !is_no_slip(boundaries_.type(f))) continue;
      const Vector3 n = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
      const double y = normal_distance(f, c);
      const Vector3 u = velocity(wc) - boundaries_.wall_velocity(f);  // relative to a moving wall
      const double tangential = (u - u.dot(n) * n).norm();
      const double mu = viscosity(temperature(wc, gas_), gas_);
      const WallFunction wf = wall_function(rho, mu, k, tangential, y);
      const auto b = static_cast<std::size_t>(f - ni);
      wall_mu_[b] = wf.wall_viscosity;
      wall_y_star_[b] = wf.y_star;
      const double a = mesh_.face_area_magnitude(f);
      area += a;
      production += a * wf.production_k;
      // rho epsilon = rho a k^(3/2) = (a k^(1/2)) rho k: the implicit rate a sqrt(k).
      const double eps_factor = std::pow(kKEpsilon.c_mu, 0.75) / (kWallFunction.kappa * y);
      rate += a * eps_factor * std::sqrt(std::max(k, 0.0));
      factor += a * eps_factor;
    }
    wall_epsilon_factor_[i] = area > 0.0 ? factor / area : 0.0;
    if (area > 0.0) {
      source_[0][i] = production / area;
      rate_[0][i] = rate / area;
    }
  }
}

TurbulenceTransport::BoundaryValue TurbulenceTransport::boundary_value(Index f, const FlowState& state) const {
  const BoundaryType t = boundaries_.type(f);
  if (is_no_slip(t)) {
    // SST: k = 0 and Menter's omega_w; k-epsilon's wall function: no k flux (zero gradient), epsilon fixed in the
    // cell.
    if (k_epsilon()) return {BoundaryValue::zero_gradient, {}};
    return {BoundaryValue::prescribed, Eigen::Vector2d(0.0, wall_omega(f, state))};
  }
  // A far-field or inflow face carries the free stream in; where the flow leaves (at the last assemble()), the
  // fluxes take the cell's own values, and the face is no data for the gradient.
  const bool leaves = outflow_[static_cast<std::size_t>(f - mesh_.n_interior_faces())] != 0;
  if (takes_freestream(t) && !leaves) return {BoundaryValue::prescribed, Eigen::Vector2d(inf_.k, inf_second_)};
  if (takes_freestream(t) || t == BoundaryType::outflow_pressure) return {BoundaryValue::outflow, {}};
  return {BoundaryValue::zero_gradient, {}};  // symmetry, slip walls
}

namespace {

/// The limiter's threshold epsilon relative to the cell's value: variations of k, omega or epsilon up to a few
/// per cent of the local value are reconstructed unlimited (positivity does not rest on the limiter).
constexpr double kLimiterThreshold = 0.05;

/// Venkatakrishnan's smooth limiter of the reconstructed increment d (non-zero) against the room to the bound,
/// room = bound - phi_c (of the sign of d or zero): with y = room / d, (y^2 + 2y) / (y^2 + y + 2) for
/// epsilon = 0, about y for small y (the face value stays inside the bound), 1 at y = 2 (a linear profile on a
/// uniform stencil), below 1 and tending to it for large y. With epsilon > 0 increments well below epsilon
/// are not limited (Venkatakrishnan's threshold), so that the limiter leaves smooth fields alone as the mesh
/// is refined and a small variation in flat data (room = 0: a cell with nothing downstream, at an outflow)
/// does not switch the reconstruction off and lock itself in.
double smooth_limiter(double room, double d, double epsilon2) {
  return (room * room + 2.0 * d * room + epsilon2) / (room * room + 2.0 * d * d + d * room + epsilon2);
}

}  // namespace

void TurbulenceTransport::compute_gradients(const FlowState& state, bool limit) {
  const PrimitiveValues& w = state.primitive();
  const Index nc = mesh_.n_cells();
  const bool two_d = mesh_.dim() == 2;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double phi[2] = {w(kK, c), w(kOmega, c)};
    const Vector3& xc = mesh_.cell_centre(c);
    Vector3 b[2] = {Vector3::Zero(), Vector3::Zero()};
    // The weighted (1/|d|^2) least-squares matrix of the face neighbours and the boundary data, and the same with
    // the outflow faces as zero-gradient faces (for a cell that has too few faces without them).
    Matrix3 normal = Matrix3::Zero(), outflow_normal = Matrix3::Zero();
    std::uint32_t outflow_faces = 0;  // bit k: the cell's face k is an outflow face
    // The bounds of the reconstruction: the neighbours, and the mirror value 2 phi_b - phi_c (at the distance of a
    // neighbour) of a prescribed boundary value; never below zero.
    double lo[2] = {phi[0], phi[1]}, hi[2] = {phi[0], phi[1]};
    const auto faces = mesh_.cell_faces(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      const Index o = mesh_.owner(f), nb = mesh_.neighbour(f);
      Eigen::Vector2d q(phi[0], phi[1]), bound(phi[0], phi[1]);
      Vector3 d;
      if (nb >= 0) {
        const Index j = o == c ? nb : o;
        q = bound = Eigen::Vector2d(w(kK, j), w(kOmega, j));
        d = mesh_.cell_centre(j) - xc;
      } else {
        const BoundaryValue bv = boundary_value(f, state);
        const Vector3 n = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
        if (bv.kind == BoundaryValue::prescribed) {
          // The value at the face centre.
          q = bv.value;
          bound = 2.0 * bv.value - Eigen::Vector2d(phi[0], phi[1]);
          d = mesh_.face_centre(f) - xc;
        } else {
          // Zero gradient: the cell's own value at its mirror image in the face (a zero normal derivative,
          // nothing along the face), whose weighted matrix term is n n^T.
          d = 2.0 * (mesh_.face_centre(f) - xc).dot(n) * n;
          if (bv.kind == BoundaryValue::outflow) {
            if (k < 32) outflow_faces |= 1u << k;
            outflow_normal += n * n.transpose();
            continue;
          }
        }
      }
      const Vector3 wd = d / d.squaredNorm();
      normal += wd * d.transpose();
      for (int v = 0; v < 2; ++v) {
        b[v] += wd * (q[v] - phi[v]);
        lo[v] = std::min(lo[v], std::max(bound[v], 0.0));
        hi[v] = std::max(hi[v], bound[v]);
      }
    }
    auto invert = [two_d](Matrix3 m, Matrix3& inverse) {
      if (two_d) {
        m.row(2).setZero();
        m.col(2).setZero();
        m(2, 2) = 1.0;
      }
      bool invertible = false;
      double determinant = 0.0;
      m.computeInverseAndDetWithCheck(inverse, determinant, invertible, 1e-6);
      return invertible;
    };
    Matrix3 inverse = Matrix3::Identity();
    if (!invert(normal, inverse)) invert(normal + outflow_normal, inverse);
    for (int v = 0; v < 2; ++v) {
      grad_[v][i] = inverse * b[v];
      if (!limit) continue;
      // The outflow faces do not bound the reconstruction (the cell has nothing downstream there);
      // convection_correction() keeps their face values non-negative.
      double psi = 1.0;
      for (std::size_t k = 0; k < faces.size(); ++k) {
        if (k < 32 && (outflow_faces >> k & 1u) != 0) continue;
        const double increment = grad_[v][i].dot(mesh_.face_centre(faces[k]) - xc);
        const double epsilon2 = kLimiterThreshold * kLimiterThreshold * phi[v] * phi[v];
        if (increment > 0.0) {
          psi = std::min(psi, smooth_limiter(hi[v] - phi[v], increment, epsilon2));
        } else if (increment < 0.0) {
          psi = std::min(psi, smooth_limiter(lo[v] - phi[v], increment, epsilon2));
        }
      }
      psi_[v][i] = psi;
    }
  }
}

void TurbulenceTransport::second_order_correction(const FlowState& state, std::span<const double> mass_flux) {
  const Index nc = mesh_.n_cells();
  // The reconstructed increment of face f from its upwind cell u.
  const PrimitiveValues& w = state.primitive();
  auto increment = [&](int v, Index u, Index f) {
    const auto i = static_cast<std::size_t>(u);
    const double d = psi_[v][i] * grad_[v][i].dot(mesh_.face_centre(f) - mesh_.cell_centre(u));
    return std::max(d, -w(v == 0 ? kK : kOmega, u));  // a non-negative face value
  };
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    double sum[2] = {0.0, 0.0};
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      const double m = mass_flux[static_cast<std::size_t>(f)];  // owner -> neighbour
      const double outflow = signs[k] > 0 ? m : -m;             // out of c
      const Index nb = mesh_.neighbour(f);
      Index upwind = -1;
      if (nb >= 0) {
        upwind = m > 0.0 ? mesh_.owner(f) : nb;
      } else if (m > 0.0) {
        upwind = c;  // an outflow boundary face; an inflow one takes its boundary value
      }
      if (upwind >= 0 && m != 0.0) {
        for (int v = 0; v < 2; ++v) sum[v] += outflow * increment(v, upwind, f);
      }
      if (nb < 0) continue;
      // Diffusion: the two-point difference (phi_j - phi_c) / (d . n) is the normal derivative only where d is
      // along n. The rest of grad(phi)_f . n, with the mean of the two cells' gradients, is
      // grad(phi)_f . (n - d / (d . n)) (n out of c, d from c to its neighbour).
      const Index o = mesh_.owner(f);
      const Vector3 unit = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
      const Vector3 d = mesh_.cell_centre(nb) - mesh_.cell_centre(o);
      const Vector3 tangential = (unit - d / d.dot(unit)) * (signs[k] > 0 ? 1.0 : -1.0);
      const auto fi = static_cast<std::size_t>(f);
      for (int v = 0; v < 2; ++v) {
        const Vector3 mean = 0.5 * (grad_[v][static_cast<std::size_t>(o)] + grad_[v][static_cast<std::size_t>(nb)]);
        sum[v] -= diffusion_area_[v][fi] * mean.dot(tangential);
      }
    }
    correction_[0][static_cast<std::size_t>(c)] = sum[0];
    correction_[1][static_cast<std::size_t>(c)] = sum[1];
  }
}

void TurbulenceTransport::prepare_sst(const FlowState& state, const GradientField& grad) {
  const PrimitiveValues& w = state.primitive();
  const Index nc = mesh_.n_cells();
  compute_gradients(state, settings_.order == 2);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const Primitive wc = w.flow(c);
    const double rho = wc[0], k = w(kK, c), omega = w(kOmega, c);
    const auto [shear, strain] = shear_of(grad, c);
    const double mu = viscosity(temperature(wc, gas_), gas_);
    const double cross = grad_[0][i].dot(grad_[1][i]);
    const SstBlending blending = sst_blending(rho, k, omega, mu, wall_.distance(c), cross);
    const double mu_t = sst_eddy_viscosity(rho, k, omega, strain, blending.f2);
    const SstSources src = sst_sources(rho, k, omega, mu_t, shear, blending.f1, cross);
    mu_t_[i] = mu_t;
    f1_[i] = blending.f1;
    source_[0][i] = src.production_k;
    rate_[0][i] = src.destruction_k;
    source_[1][i] = src.production_omega;
    rate_[1][i] = src.destruction_omega;
  }
}

void TurbulenceTransport::assemble(const FlowState& state, std::span<const double> mass_flux, ResidualValues& residual,
                                   int order) {
  const PrimitiveValues& w = state.primitive();
  const Index ni = mesh_.n_interior_faces(), nc = mesh_.n_cells();
  const SstConstants& sst = kSst;
  const bool ke = k_epsilon();
  const bool second_order = settings_.order == 2 && order == 2;
  for (Index f = ni; f < mesh_.n_faces(); ++f) {
    outflow_[static_cast<std::size_t>(f - ni)] = mass_flux[static_cast<std::size_t>(f)] > 0.0 ? 1 : 0;
  }
  auto mu_of = [&](Index c) { return viscosity(temperature(w.flow(c), gas_), gas_); };
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index f = 0; f < ni; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const Index o = mesh_.owner(f), nb = mesh_.neighbour(f);
    const double m = mass_flux[i];
    const Vector3 unit = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
    const double geometric =
        mesh_.face_area_magnitude(f) / std::abs((mesh_.cell_centre(nb) - mesh_.cell_centre(o)).dot(unit));
    const double mu = 0.5 * (mu_of(o) + mu_of(nb));
    const double mu_t = 0.5 * (mu_t_[static_cast<std::size_t>(o)] + mu_t_[static_cast<std::size_t>(nb)]);
    const double f1 = 0.5 * (f1_[static_cast<std::size_t>(o)] + f1_[static_cast<std::size_t>(nb)]);
    const double diffusion[2] = {
        (mu + (ke ? mu_t / kKEpsilon.sigma_k : blend(f1, sst.sigma_k1, sst.sigma_k2) * mu_t)) * geometric,
        (mu + (ke ? mu_t / kKEpsilon.sigma_e : blend(f1, sst.sigma_omega1, sst.sigma_omega2) * mu_t)) * geometric};
    for (int v = 0; v < 2; ++v) {
      owner_row_[v][i] = std::max(-m, 0.0) + diffusion[v];
      neighbour_row_[v][i] = std::max(m, 0.0) + diffusion[v];
      diffusion_area_[v][i] = diffusion[v] / geometric * mesh_.face_area_magnitude(f);
    }
  }
  if (second_order) {
    if (ke) compute_gradients(state, true);  // sst: prepare() computed them
    second_order_correction(state, mass_flux);
  }
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double rho = w(0, c), volume = mesh_.cell_volume(c);
    const double phi[2] = {w(kK, c), w(kOmega, c)};
    double diag[2] = {volume * rho * rate_[0][i], volume * rho * rate_[1][i]};
    double rhs[2] = {volume * source_[0][i], volume * source_[1][i]};
    if (!time_diag_.empty()) {
      for (int v = 0; v < 2; ++v) {
        diag[v] += volume * rho * time_diag_[i];
        rhs[v] += volume * rho * time_rhs_[v][i];
      }
    }
    double off[2] = {0.0, 0.0};  // sum of the off-diagonal coefficients times the neighbours' values
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      const auto fi = static_cast<std::size_t>(f);
      const Index nb = mesh_.neighbour(f);
      if (nb >= 0) {
        const Index j = signs[k] > 0 ? nb : mesh_.owner(f);
        for (int v = 0; v < 2; ++v) {
          const double a = signs[k] > 0 ? owner_row_[v][fi] : neighbour_row_[v][fi];
          diag[v] += a;
          off[v] += a * w(v == 0 ? kK : kOmega, j);
        }
        continue;
      }
      const BoundaryType t = boundaries_.type(f);
      const double inflow = std::max(-mass_flux[fi], 0.0);
      double value[2] = {phi[0], phi[1]};
      if (is_no_slip(t) && ke) {
        // Wall function: no k flux through the wall; the epsilon row is replaced below.
      } else if (is_no_slip(t)) {
        value[0] = 0.0;
        value[1] = wall_omega(f, state);
        // Diffusion to the wall value over the normal distance of the cell centre (mu_t = 0 on the wall).
        const Vector3 unit = mesh_.face_area(f) / mesh_.face_area_magnitude(f);
        const double a =
            mu_of(c) * mesh_.face_area_magnitude(f) / std::abs((mesh_.face_centre(f) - mesh_.cell_centre(c)).dot(unit));
        for (int v = 0; v < 2; ++v) {
          diag[v] += a;
          rhs[v] += a * value[v];
        }
      } else if (takes_freestream(t)) {
        value[0] = inf_.k;
        value[1] = inf_second_;
      }
      for (int v = 0; v < 2; ++v) {
        diag[v] += inflow;
        rhs[v] += inflow * value[v];
      }
    }
    if (second_order) {
      // The deferred correction by its sign: a net outflow D > 0 on the diagonal, D < 0 on the right side.
      for (int v = 0; v < 2; ++v) {
        const double d = correction_[v][i];
        if (d > 0.0 && phi[v] > 0.0) {
          diag[v] += d / phi[v];
        } else if (d < 0.0) {
          rhs[v] -= d;
        }
      }
    }
    for (int v = 0; v < 2; ++v) {
      diag_[v][i] = diag[v];
      rhs_[v][i] = rhs[v];
      old_[v][i] = phi[v];
      residual(v == 0 ? kK : kOmega, c) = diag[v] * phi[v] - off[v] - rhs[v];
    }
    if (ke && wall_epsilon_factor_[i] > 0.0) {
      // epsilon_c = a k_c^(3/2): the residual of that equation, scaled like the row it replaces.
      const double fixed = wall_epsilon_factor_[i] * std::pow(std::max(phi[0], 0.0), 1.5);
      residual(kEpsilon, c) = diag[1] * (phi[1] - fixed);
    }
  }
}

void TurbulenceTransport::update(FlowState& state, const PseudoTimeOperator& pseudo_time) {
  ConservativeValues& u = state.conservative();
  const Index nc = mesh_.n_cells();
  std::vector<double> x[2] = {old_[0], old_[1]};
  std::vector<double> a(static_cast<std::size_t>(nc)), b[2];
  b[0].resize(a.size());
  b[1].resize(a.size());
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double time_term = u(0, c) * mesh_.cell_volume(c) / pseudo_time.time_step(c);
    a[i] = time_term;
    for (int v = 0; v < 2; ++v) b[v][i] = rhs_[v][i] + time_term * old_[v][i];
  }
  // Gauss-Seidel: x_c = (b_c + sum_j a_cj x_j) / (a_cc + time term), every a >= 0 and b >= 0.
  const bool ke = k_epsilon();
  auto relax = [&](Index c) {
    const auto i = static_cast<std::size_t>(c);
    const auto faces = mesh_.cell_faces(c);
    const auto signs = mesh_.cell_face_signs(c);
    for (int v = 0; v < 2; ++v) {
      if (v == 1 && ke && wall_epsilon_factor_[i] > 0.0) {
        // The wall cell's epsilon from its new k (positive whenever k is).
        const double fixed = wall_epsilon_factor_[i] * std::pow(x[0][i], 1.5);
        x[1][i] = fixed > 0.0 ? fixed : old_[1][i];
        continue;
      }
      double sum = b[v][i];
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const Index f = faces[k];
        const Index nb = mesh_.neighbour(f);
        if (nb < 0) continue;
        const auto fi = static_cast<std::size_t>(f);
        const Index j = signs[k] > 0 ? nb : mesh_.owner(f);
        sum += (signs[k] > 0 ? owner_row_[v][fi] : neighbour_row_[v][fi]) * x[v][static_cast<std::size_t>(j)];
      }
      x[v][i] = sum / (diag_[v][i] + a[i]);
    }
  };
  for (int sweep = 0; sweep < settings_.sweeps; ++sweep) {
    for (Index c = 0; c < nc; ++c) relax(c);
    for (Index c = nc - 1; c >= 0; --c) relax(c);
  }
  for (Index c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double rho = u(0, c);
    // The M-matrix keeps k >= 0 and omega > 0; a non-finite value (a broken flow state) keeps the old one.
    const double k = std::isfinite(x[0][i]) && x[0][i] >= 0.0 ? x[0][i] : old_[0][i];
    const double omega = std::isfinite(x[1][i]) && x[1][i] > 0.0 ? x[1][i] : old_[1][i];
    u(kK, c) = rho * k;
    u(kOmega, c) = rho * omega;
  }
}

}  // namespace bfsi::fluid::fv
