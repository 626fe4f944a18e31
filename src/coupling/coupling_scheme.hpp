// Coupling schemes between two participants: explicit serial / parallel (weak coupling), implicit
// serial (Gauss-Seidel) and implicit parallel (Jacobi) with acceleration (strong coupling).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "coupling/acceleration.hpp"
#include "coupling/participant.hpp"
#include "coupling/predictor.hpp"
#include "io/enum_registry.hpp"
#include "io/files.hpp"

namespace bfsi::coupling {

enum class SchemeKind { explicit_serial, explicit_parallel, implicit_serial, implicit_parallel };
/// The spellings of the coupling schemes (coupling.scheme).
const io::EnumRegistry<SchemeKind>& scheme_kinds();
std::string to_string(SchemeKind kind);
SchemeKind parse_scheme(const std::string& text);
bool is_implicit(SchemeKind kind);

/// How the residual r = (new value - value used) of one datum is measured against its limit:
/// absolute |r| <= limit, relative |r| <= limit |new value|, residual_relative |r_k| <= limit |r_0|
/// (r_0: the first iteration of the step). |.| is the Euclidean norm.
enum class MeasureKind { absolute, relative, residual_relative };
/// The spellings of the convergence measures (coupling.measure, [[coupling.convergence]] measure).
const io::EnumRegistry<MeasureKind>& measure_kinds();
std::string to_string(MeasureKind kind);
MeasureKind parse_measure(const std::string& text);

struct ConvergenceMeasure {
  std::string data;  ///< name of a datum either participant writes
  MeasureKind kind = MeasureKind::relative;
  double limit = 1e-6;
};

enum class OnNonConvergence { stop, warn };
const io::EnumRegistry<OnNonConvergence>& on_nonconvergence_kinds();
std::string to_string(OnNonConvergence action);
OnNonConvergence parse_on_nonconvergence(const std::string& text);

struct CouplingSettings {
  SchemeKind scheme = SchemeKind::implicit_serial;
  AccelerationSettings acceleration;
  PredictorKind predictor = PredictorKind::constant;
  /// Empty: default_measure with default_limit on every accelerated datum.
  std::vector<ConvergenceMeasure> convergence;
  MeasureKind default_measure = MeasureKind::relative;
  double default_limit = 1e-6;
  int min_iterations = 1;
  int max_iterations = 50;
  OnNonConvergence on_nonconvergence = OnNonConvergence::warn;
  /// Data the acceleration works on. Empty: every datum of the second participant (serial) or of
  /// both (parallel).
  std::vector<std::string> accelerated;
};

/// What one time step of the coupling did.
struct StepReport {
  long step = 0;       ///< 1 for the first step
  double time = 0.0;   ///< t_{n+1}
  int iterations = 1;  ///< coupling iterations (1 for explicit schemes)
  bool converged = true;
  std::vector<double> residuals;  ///< the final value of each convergence measure, in settings order
};

/// The coupling of two participants. `first` solves first in a serial scheme (the fluid in the
/// paper's Fig. 5), `second` after it with the first's new data; in a parallel scheme both solve
/// with the data of the previous iteration. Serial schemes iterate on (and accelerate) the data of
/// the second participant, parallel schemes on the data of both.
class CouplingScheme {
 public:
  CouplingScheme(CouplingSettings settings, Participant& first, Participant& second);
  ~CouplingScheme();
  CouplingScheme(const CouplingScheme&) = delete;
  CouplingScheme& operator=(const CouplingScheme&) = delete;

  /// Starts both participants at t0 (once).
  void initialize(double t0 = 0.0);
  /// The scheme's state after a step (the accepted data, the predictor's history, the acceleration's
  /// reused columns, time, step count, totals) and both participants' as checkpoint records.
  void save(io::CheckpointWriter& out) const;
  /// Instead of initialize(): continues from a checkpoint of save(); the next advance() is bitwise the
  /// one the saved scheme would have made. Statistics go on in write_statistics' file.
  void load(io::CheckpointReader& in);
  /// One coupled time step: iterates (implicit) or not (explicit), then accepts both participants.
  /// Throws core::RuntimeError on divergence (non-finite data), or on non-convergence with
  /// on_nonconvergence = stop.
  StepReport advance(double dt);

  /// Streams one row per step to a CSV (step, time, iterations, converged, columns, residual_<data>...),
  /// with `append` after the rows of an earlier run (a restart). Before initialize() or load() the file
  /// is opened by them (its columns name the convergence measures, which they settle).
  void write_statistics(const std::filesystem::path& path, bool append = false);
  /// Totals for summary.json: steps, iterations (total, mean, max), steps that did not converge.
  nlohmann::json totals() const;

  /// The accepted data of both participants (after the last advance, or the start values).
  const DataMap& data() const { return accepted_; }
  double time() const { return time_; }
  long n_steps() const { return n_steps_; }
  const CouplingSettings& settings() const { return settings_; }

 private:
  void check_data(const DataMap& values, const DataMap& reference, const std::string& who) const;
  /// The accelerated data and convergence measures of the start data (initialize and load).
  void configure();
  std::vector<std::string> statistics_columns() const;
  DataMap merge(const DataMap& a, const DataMap& b) const;

  CouplingSettings settings_;
  Participant& first_;
  Participant& second_;
  std::unique_ptr<Acceleration> acceleration_;
  Predictor predictor_;
  DataMap first_data_;   // accepted
  DataMap second_data_;  // accepted
  DataMap accepted_;
  std::vector<std::string> accelerated_;
  bool initialized_ = false;
  std::vector<ConvergenceMeasure> configured_convergence_;  // as given; configure() fills settings_'s
  double time_ = 0.0;
  long n_steps_ = 0;
  long total_iterations_ = 0;
  int most_iterations_ = 0;
  long not_converged_ = 0;
  std::unique_ptr<io::CsvWriter> statistics_;
  std::filesystem::path statistics_path_;
  bool statistics_append_ = false;
  void open_statistics();
};

}  // namespace bfsi::coupling
