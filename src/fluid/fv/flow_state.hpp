// The flow state of the finite-volume solver: n_vars values per cell in structure-of-arrays order, the
// conservative unknowns and their primitive view kept apart by type.
#pragma once

#include <span>
#include <vector>

#include "fluid/fv/gas.hpp"
#include "mesh/mesh.hpp"

namespace bfsi::fluid::fv {

using mesh::Index;

/// Tags that keep conservative and primitive cell values apart in the type system.
struct ConservativeTag {};
struct PrimitiveTag {};
struct ResidualTag {};

/// n_vars values per cell, variable k of cell c at [k * n_cells + c]. The first kNumVars variables are
/// the flow; further ones (turbulence) follow. Cells [0, n_owned) belong to this process; a decomposed
/// mesh appends its halo cells after them (today n_owned == n_cells).
template <class Tag>
class CellValues {
 public:
  CellValues() = default;
  CellValues(Index n_cells, int n_vars)
      : n_cells_(n_cells),
        n_vars_(n_vars),
        data_(static_cast<std::size_t>(n_cells) * static_cast<std::size_t>(n_vars), 0.0) {}

  Index n_cells() const { return n_cells_; }
  int n_vars() const { return n_vars_; }

  double operator()(int k, Index c) const { return data_[index(k, c)]; }
  double& operator()(int k, Index c) { return data_[index(k, c)]; }
  /// All cells' values of variable k.
  std::span<const double> variable(int k) const {
    return {data_.data() + index(k, 0), static_cast<std::size_t>(n_cells_)};
  }
  std::span<double> variable(int k) { return {data_.data() + index(k, 0), static_cast<std::size_t>(n_cells_)}; }

  /// The flow variables (the first kNumVars) of cell c.
  Eigen::Matrix<double, kNumVars, 1> flow(Index c) const {
    Eigen::Matrix<double, kNumVars, 1> v;
    for (int k = 0; k < kNumVars; ++k) v[k] = data_[index(k, c)];
    return v;
  }
  void set_flow(Index c, const Eigen::Matrix<double, kNumVars, 1>& v) {
    for (int k = 0; k < kNumVars; ++k) data_[index(k, c)] = v[k];
  }

  const std::vector<double>& data() const { return data_; }
  std::vector<double>& data() { return data_; }

 private:
  std::size_t index(int k, Index c) const {
    return static_cast<std::size_t>(k) * static_cast<std::size_t>(n_cells_) + static_cast<std::size_t>(c);
  }

  Index n_cells_ = 0;
  int n_vars_ = 0;
  std::vector<double> data_;
};

using ConservativeValues = CellValues<ConservativeTag>;
using PrimitiveValues = CellValues<PrimitiveTag>;
using ResidualValues = CellValues<ResidualTag>;

/// The unknowns U of every cell and the primitive variables W(U) derived from them. Only the
/// conservative values are written; update_primitives() refreshes the view after they change.
/// Variables beyond the flow are stored per unit volume (rho k) and shown per unit mass (k).
class FlowState {
 public:
  FlowState() = default;
  FlowState(Index n_cells, int n_vars) : u_(n_cells, n_vars), w_(n_cells, n_vars) {}

  Index n_cells() const { return u_.n_cells(); }
  Index n_owned() const { return u_.n_cells(); }
  int n_vars() const { return u_.n_vars(); }

  const ConservativeValues& conservative() const { return u_; }
  ConservativeValues& conservative() { return u_; }
  const PrimitiveValues& primitive() const { return w_; }

  State conservative(Index c) const { return u_.flow(c); }
  Primitive primitive(Index c) const { return w_.flow(c); }
  void set_conservative(Index c, const State& u) { u_.set_flow(c, u); }

  /// W = W(U) in every cell.
  void update_primitives(const IdealGas& gas, int threads);

 private:
  ConservativeValues u_;
  PrimitiveValues w_;
};

/// True for a state with positive, finite density and pressure.
inline bool physical(const Primitive& w) {
  return w[0] > 0.0 && w[4] > 0.0 && std::isfinite(w[0]) && std::isfinite(w[4]);
}

}  // namespace bfsi::fluid::fv
