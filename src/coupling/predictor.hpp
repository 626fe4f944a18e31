// Predictors of interface data at t_{n+1}: extrapolation in time of the accepted values.
#pragma once

#include <deque>
#include <string>

#include "coupling/participant.hpp"
#include "io/checkpoint.hpp"
#include "io/enum_registry.hpp"

namespace bfsi::coupling {

enum class PredictorKind { constant, linear, quadratic };
/// The spellings of the predictors (coupling.predictor).
const io::EnumRegistry<PredictorKind>& predictor_kinds();
std::string to_string(PredictorKind kind);
PredictorKind parse_predictor(const std::string& text);

/// Keeps the last accepted values of some data and extrapolates them to a new time by the
/// Lagrange polynomial through the last 1, 2 or 3 (times, values): constant x_n, linear
/// 2 x_n - x_{n-1}, quadratic 3 x_n - 3 x_{n-1} + x_{n-2} for a constant step; lower order while
/// the history is short.
class Predictor {
 public:
  explicit Predictor(PredictorKind kind) : kind_(kind) {}
  /// Records the accepted data at time t.
  void push(double time, const DataMap& values);
  /// The data extrapolated to `time`.
  DataMap predict(double time) const;
  PredictorKind kind() const { return kind_; }
  /// The stored (times, values) as checkpoint records, and back.
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  PredictorKind kind_;
  std::deque<std::pair<double, DataMap>> history_;  // newest first
};

}  // namespace bfsi::coupling
