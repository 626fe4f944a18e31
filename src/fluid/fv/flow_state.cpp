// The flow state: the primitive view of the conservative unknowns.
#include "fluid/fv/flow_state.hpp"

namespace bfsi::fluid::fv {

void FlowState::update_primitives(const IdealGas& gas, int threads) {
  const Index n = n_cells();
  const int n_vars = this->n_vars();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Index c = 0; c < n; ++c) {
    const Primitive w = to_primitive(u_.flow(c), gas);
    w_.set_flow(c, w);
    for (int k = kNumVars; k < n_vars; ++k) w_(k, c) = u_(k, c) / w[0];
  }
}

}  // namespace bfsi::fluid::fv
