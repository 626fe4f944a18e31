// A participant of a partitioned coupling (preCICE's vocabulary): a solver that exchanges named
// vectors of interface data and can repeat a time step from its accepted state.
#pragma once

#include <map>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/checkpoint.hpp"

namespace bfsi::coupling {

/// Interface data by name ("strip0.load", "body.motion", "force"): each a flat vector.
using DataMap = std::map<std::string, Vector>;

/// One solver of the coupled problem. The coupling scheme calls start() once, then per step
/// solve() one or more times, always from the accepted state at t_n, and accept() once.
class Participant {
 public:
  virtual ~Participant() = default;

  virtual std::string name() const = 0;
  /// The data this participant writes, at the initial time (their sizes never change afterwards).
  virtual DataMap start() = 0;
  /// The other participant's start data (the exchange of initial data), called once after both
  /// start(), the first participant before the second: e.g. a fluid computes its loads at t0 on the
  /// solid's initial shape, and the solid takes them as the loads of its first step. Returns this
  /// participant's data recomputed with the inputs, or an empty map if start()'s are still right.
  virtual DataMap receive_initial(const DataMap& /*inputs*/) { return {}; }
  /// Advances from the accepted state at t_n to t_n + dt, reading `inputs` (the other participant's
  /// data at t_{n+1}); returns its own data at t_{n+1}. Must not change the accepted state.
  virtual DataMap solve(double dt, const DataMap& inputs) = 0;
  /// Makes the last solve() the accepted state.
  virtual void accept() = 0;
  /// The accepted state (after accept()) as checkpoint records, and back in place of start() and
  /// receive_initial(): a restart. A participant without this support says so.
  virtual void save(io::CheckpointWriter& /*out*/) const {
    throw core::LogicError("coupling participant '" + name() + "' cannot write a checkpoint (restart)");
  }
  virtual void load(io::CheckpointReader& /*in*/) {
    throw core::LogicError("coupling participant '" + name() + "' cannot read a checkpoint (restart)");
  }
};

/// Interface data as checkpoint records (names and vectors), and back.
void save(io::CheckpointWriter& out, const DataMap& data);
DataMap load_data(io::CheckpointReader& in);

/// Euclidean norm of one datum.
inline double norm(const Vector& value) {
  return value.norm();
}

}  // namespace bfsi::coupling
