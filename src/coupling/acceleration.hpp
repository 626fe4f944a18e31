// Accelerations of the fixed-point iteration of strong coupling: constant under-relaxation,
// Aitken's dynamic relaxation, and the interface quasi-Newton method IQN-ILS.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "core/types.hpp"
#include "io/checkpoint.hpp"
#include "io/enum_registry.hpp"

namespace bfsi::coupling {

enum class AccelerationKind { constant, aitken, iqn_ils };
/// The spellings of the accelerations (coupling.acceleration).
const io::EnumRegistry<AccelerationKind>& acceleration_kinds();
std::string to_string(AccelerationKind kind);
AccelerationKind parse_acceleration(const std::string& text);

struct AccelerationSettings {
  AccelerationKind kind = AccelerationKind::iqn_ils;
  double relaxation = 0.5;  ///< constant: the factor; aitken and iqn_ils: the first iteration's factor
  int reuse = 8;            ///< iqn_ils: past time steps whose secant columns are kept
  double filter = 1e-10;    ///< iqn_ils: QR filter, a column is dropped when its part orthogonal to
                            ///< the newer ones is below filter times its norm
  int max_columns = 100;    ///< iqn_ils: most columns (newest kept)
};

/// The update of the interface input of iteration k+1 from the input x_k of iteration k and the
/// output G(x_k) the coupled solvers returned for it. The scheme passes scaled vectors.
class Acceleration {
 public:
  virtual ~Acceleration() = default;
  virtual std::string name() const = 0;
  /// x_{k+1}; `iteration` is k (0: first iteration of a time step).
  virtual Vector next(const Vector& input, const Vector& output, int iteration) = 0;
  /// The time step converged (called once per step after its last iteration).
  virtual void end_step() {}
  /// Columns currently held (iqn_ils), for statistics.
  virtual int n_columns() const { return 0; }
  /// The state carried from step to step (Aitken's last factor, IQN-ILS's reused columns) as checkpoint
  /// records, and back; nothing for a strategy without one.
  virtual void save(io::CheckpointWriter& /*out*/) const {}
  virtual void load(io::CheckpointReader& /*in*/) {}
};

/// x_{k+1} = x_k + omega (G(x_k) - x_k).
class ConstantRelaxation : public Acceleration {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  std::string name() const override { return "constant"; }
  Vector next(const Vector& input, const Vector& output, int iteration) override;

 private:
  double omega_;
};

/// Aitken's delta-squared relaxation (Kuettler & Wall 2008):
///   omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2,  r = G(x) - x,
/// with omega_0 = the initial factor at the first iteration of every step.
class AitkenRelaxation : public Acceleration {
 public:
  explicit AitkenRelaxation(double initial) : initial_(initial) {}
  std::string name() const override { return "aitken"; }
  Vector next(const Vector& input, const Vector& output, int iteration) override;
  double factor() const { return omega_; }
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in) override;

 private:
  double initial_;
  double omega_ = 0.0;
  Vector previous_residual_;
};

/// Interface quasi-Newton with an inverse Jacobian from least squares (IQN-ILS, Degroote, Bathe &
/// Vierendeels 2009): with V the differences of residuals and W those of outputs (newest first),
///   c = argmin |V c + r_k|,  x_{k+1} = G(x_k) + W c,
/// solved by a QR factorisation of V (modified Gram-Schmidt, reorthogonalised) that also filters
/// out nearly dependent columns; columns of the last `reuse` steps are kept, and
/// constant relaxation while there is no column (the first iteration of a start from scratch).
class IqnIls : public Acceleration {
 public:
  explicit IqnIls(const AccelerationSettings& settings) : settings_(settings) {}
  std::string name() const override { return "iqn_ils"; }
  Vector next(const Vector& input, const Vector& output, int iteration) override;
  void end_step() override;
  int n_columns() const override;
  /// Columns dropped by the filter so far.
  long n_filtered() const { return n_filtered_; }
  /// The reused columns V, W of the past steps (and those of the current one), newest first.
  void save(io::CheckpointWriter& out) const override;
  void load(io::CheckpointReader& in) override;

 private:
  struct Columns {
    std::vector<Vector> residual_differences;  // newest first
    std::vector<Vector> output_differences;
  };
  AccelerationSettings settings_;
  Columns current_;
  std::deque<Columns> past_;  // newest first
  Vector previous_residual_;
  Vector previous_output_;
  long n_filtered_ = 0;
};

std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& settings);

}  // namespace bfsi::coupling
