// Coupling schemes: the weak and strong coupling loops of two participants.
#include "coupling/coupling_scheme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"

namespace bfsi::coupling {

const io::EnumRegistry<SchemeKind>& scheme_kinds() {
  static const io::EnumRegistry<SchemeKind> registry(
      "coupling scheme",
      {{SchemeKind::explicit_serial, "explicit_serial", "one exchange per step (weak), the fluid then the body"},
       {SchemeKind::explicit_parallel, "explicit_parallel", "one exchange per step (weak), both at once"},
       {SchemeKind::implicit_serial, "implicit_serial", "iterate to convergence (strong), Gauss-Seidel"},
       {SchemeKind::implicit_parallel, "implicit_parallel", "iterate to convergence (strong), Jacobi"}},
      {{"explicit-serial", SchemeKind::explicit_serial},
       {"explicit-parallel", SchemeKind::explicit_parallel},
       {"implicit-serial", SchemeKind::implicit_serial},
       {"implicit-parallel", SchemeKind::implicit_parallel}});
  return registry;
}

std::string to_string(SchemeKind kind) {
  return scheme_kinds().name(kind);
}

SchemeKind parse_scheme(const std::string& text) {
  return scheme_kinds().parse(text);
}

bool is_implicit(SchemeKind kind) {
  return kind == SchemeKind::implicit_serial || kind == SchemeKind::implicit_parallel;
}

const io::EnumRegistry<MeasureKind>& measure_kinds() {
  static const io::EnumRegistry<MeasureKind> registry(
      "convergence measure",
      {{MeasureKind::absolute, "absolute", "|r|"},
       {MeasureKind::relative, "relative", "|r| / |x|"},
       {MeasureKind::residual_relative, "residual_relative", "|r| / |r| of the step's first iteration"}},
      {{"residual-relative", MeasureKind::residual_relative}});
  return registry;
}

std::string to_string(MeasureKind kind) {
  return measure_kinds().name(kind);
}

MeasureKind parse_measure(const std::string& text) {
  return measure_kinds().parse(text);
}

const io::EnumRegistry<OnNonConvergence>& on_nonconvergence_kinds() {
  static const io::EnumRegistry<OnNonConvergence> registry(
      "coupling on_nonconvergence",
      {{OnNonConvergence::stop, "stop", "stop the run"}, {OnNonConvergence::warn, "warn", "warn and go on"}});
  return registry;
}

std::string to_string(OnNonConvergence action) {
  return on_nonconvergence_kinds().name(action);
}

OnNonConvergence parse_on_nonconvergence(const std::string& text) {
  return on_nonconvergence_kinds().parse(text);
}

CouplingScheme::CouplingScheme(CouplingSettings settings, Participant& first, Participant& second)
    : settings_(std::move(settings)),
      first_(first),
      second_(second),
      acceleration_(make_acceleration(settings_.acceleration)),
      predictor_(settings_.predictor),
      configured_convergence_(settings_.convergence) {
  BFSI_REQUIRE(settings_.min_iterations >= 1 && settings_.max_iterations >= settings_.min_iterations,
               core::InputError(fmt::format("coupling: need 1 <= min_iterations ({}) <= max_iterations ({})",
                                            settings_.min_iterations, settings_.max_iterations)));
}

CouplingScheme::~CouplingScheme() = default;

DataMap CouplingScheme::merge(const DataMap& a, const DataMap& b) const {
  DataMap all = a;
  for (const auto& [name, value] : b) all[name] = value;
  return all;
}

void CouplingScheme::check_data(const DataMap& values, const DataMap& reference, const std::string& who) const {
  BFSI_REQUIRE(values.size() == reference.size(),
               core::LogicError(fmt::format("coupling: participant '{}' returned {} data, started with {}", who,
                                            values.size(), reference.size())));
  for (const auto& [name, value] : reference) {
    const auto it = values.find(name);
    BFSI_REQUIRE(it != values.end() && it->second.size() == value.size(),
                 core::LogicError(fmt::format("coupling: participant '{}' changed datum '{}'", who, name)));
  }
}

void CouplingScheme::initialize(double t0) {
  BFSI_REQUIRE(!initialized_, core::LogicError("CouplingScheme::initialize may only be called once"));
  first_data_ = first_.start();
  second_data_ = second_.start();
  for (const auto& [name, value] : first_data_) {
    BFSI_REQUIRE(second_data_.count(name) == 0,
                 core::InputError(fmt::format("coupling: both '{}' and '{}' write datum '{}'; names must be unique",
                                              first_.name(), second_.name(), name)));
  }
  if (DataMap updated = first_.receive_initial(second_data_); !updated.empty()) {
    check_data(updated, first_data_, first_.name());
    first_data_ = std::move(updated);
  }
  if (DataMap updated = second_.receive_initial(first_data_); !updated.empty()) {
    check_data(updated, second_data_, second_.name());
    second_data_ = std::move(updated);
  }
  accepted_ = merge(first_data_, second_data_);
  configure();
  time_ = t0;
  predictor_.push(t0, accepted_);
  initialized_ = true;
  open_statistics();
}

void CouplingScheme::configure() {
  settings_.convergence = configured_convergence_;
  const bool parallel =
      settings_.scheme == SchemeKind::implicit_parallel || settings_.scheme == SchemeKind::explicit_parallel;
  accelerated_ = settings_.accelerated;
  if (accelerated_.empty()) {
    for (const auto& [name, value] : second_data_) accelerated_.push_back(name);
    if (parallel) {
      for (const auto& [name, value] : first_data_) accelerated_.push_back(name);
    }
  }
  for (const auto& name : accelerated_) {
    const bool of_second = second_data_.count(name) > 0;
    const bool of_first = first_data_.count(name) > 0;
    BFSI_REQUIRE(of_second || (parallel && of_first),
                 core::InputError(
                     fmt::format("coupling.accelerated: '{}' is not a datum of {}", name,
                                 parallel ? "either participant" : "the second participant (" + second_.name() + ")")));
  }
  if (settings_.convergence.empty()) {
    for (const auto& name : accelerated_)
      settings_.convergence.push_back(ConvergenceMeasure{name, settings_.default_measure, settings_.default_limit});
  }
  for (const auto& measure : settings_.convergence) {
    const auto names = [&] {
      std::vector<std::string> all;
      for (const auto& [name, value] : accepted_) all.push_back(name);
      return all;
    }();
    if (accepted_.count(measure.data) == 0) {
      const auto guess = core::closest_match(measure.data, names);
      throw core::InputError(fmt::format("coupling convergence measure on '{}': no such datum{}", measure.data,
                                         core::did_you_mean(guess)));
    }
  }
}

void CouplingScheme::save(io::CheckpointWriter& out) const {
  BFSI_REQUIRE(initialized_, core::LogicError("CouplingScheme::save before initialize()"));
  out.tag("coupling scheme");
  out.text(to_string(settings_.scheme));
  out.text(to_string(settings_.acceleration.kind));
  coupling::save(out, first_data_);
  coupling::save(out, second_data_);
  out.real(time_);
  out.integer(n_steps_);
  out.integer(total_iterations_);
  out.integer(most_iterations_);
  out.integer(not_converged_);
  predictor_.save(out);
  acceleration_->save(out);
  out.tag("participant 1");
  first_.save(out);
  out.tag("participant 2");
  second_.save(out);
}

void CouplingScheme::load(io::CheckpointReader& in) {
  BFSI_REQUIRE(!initialized_, core::LogicError("CouplingScheme::load after initialize()"));
  in.read_tag("coupling scheme");
  const std::string scheme = in.text(), acceleration = in.text();
  if (scheme != to_string(settings_.scheme) || acceleration != to_string(settings_.acceleration.kind)) {
    in.fail(fmt::format("the checkpoint's coupling is {} with {}, this case's {} with {}", scheme, acceleration,
                        to_string(settings_.scheme), to_string(settings_.acceleration.kind)));
  }
  DataMap first = load_data(in), second = load_data(in);
  for (const auto& [name, value] : first) {
    if (second.count(name) > 0) in.fail(fmt::format("the checkpoint is corrupt (datum '{}' written twice)", name));
  }
  first_data_ = std::move(first);
  second_data_ = std::move(second);
  accepted_ = merge(first_data_, second_data_);
  configure();
  time_ = in.real();
  n_steps_ = in.integer();
  total_iterations_ = in.integer();
  most_iterations_ = static_cast<int>(in.integer());
  not_converged_ = in.integer();
  predictor_.load(in);
  acceleration_->load(in);
  in.read_tag("participant 1");
  first_.load(in);
  in.read_tag("participant 2");
  second_.load(in);
  initialized_ = true;
  open_statistics();
}

std::vector<std::string> CouplingScheme::statistics_columns() const {
  std::vector<std::string> columns{"step", "time", "iterations", "converged", "columns"};
  for (const auto& measure : settings_.convergence) columns.push_back("residual_" + measure.data);
  return columns;
}

void CouplingScheme::write_statistics(const std::filesystem::path& path, bool append) {
  statistics_path_ = path;
  statistics_append_ = append;
  if (initialized_) open_statistics();
}

void CouplingScheme::open_statistics() {
  if (statistics_path_.empty()) return;
  statistics_ = std::make_unique<io::CsvWriter>(statistics_path_, statistics_columns(), statistics_append_);
}

StepReport CouplingScheme::advance(double dt) {
  BFSI_REQUIRE(initialized_, core::LogicError("CouplingScheme::advance before initialize()"));
  BFSI_REQUIRE(dt > 0.0, core::LogicError("CouplingScheme::advance: dt must be > 0"));
  auto log = core::logger("coupling");
  const double t1 = time_ + dt;
  const bool serial =
      settings_.scheme == SchemeKind::implicit_serial || settings_.scheme == SchemeKind::explicit_serial;
  const DataMap predicted = predictor_.predict(t1);
  // The values each participant reads in this iteration.
  DataMap used = predicted;
  DataMap first_out, second_out;
  StepReport report;
  report.step = n_steps_ + 1;
  report.time = t1;
  std::vector<double> first_residual(settings_.convergence.size(), 0.0);
  std::vector<double> scale(accelerated_.size(), 1.0);
  DataMap previous_first = first_data_;
  const int max_iterations = is_implicit(settings_.scheme) ? settings_.max_iterations : 1;
  int iteration = 0;
  for (;; ++iteration) {
    if (serial) {
      first_out = first_.solve(dt, used);
      check_data(first_out, first_data_, first_.name());
      // the second participant reads the first's new data
      for (const auto& [name, value] : first_out) used[name] = value;
      second_out = second_.solve(dt, used);
      check_data(second_out, second_data_, second_.name());
    } else {
      first_out = first_.solve(dt, used);
      second_out = second_.solve(dt, used);
      check_data(first_out, first_data_, first_.name());
      check_data(second_out, second_data_, second_.name());
    }
    const DataMap output = merge(first_out, second_out);
    for (const auto& [name, value] : output) {
      if (!value.allFinite()) {
        throw core::RuntimeError(
            fmt::format("coupling diverged at step {}, t = {} s, iteration {}: datum '{}' is not finite", report.step,
                        core::format_number(t1), iteration + 1, name));
      }
    }
    if (!is_implicit(settings_.scheme)) break;

    // Convergence: each measure on the change of its datum over this iteration. The data of the
    // first participant in a serial scheme are compared with their previous iteration.
    bool converged = true;
    report.residuals.assign(settings_.convergence.size(), 0.0);
    for (std::size_t m = 0; m < settings_.convergence.size(); ++m) {
      const ConvergenceMeasure& measure = settings_.convergence[m];
      const Vector& value = output.at(measure.data);
      const bool reference_is_previous = serial && first_out.count(measure.data) > 0;
      const Vector& reference = reference_is_previous ? previous_first.at(measure.data) : used.at(measure.data);
      const double residual = (value - reference).norm();
      if (iteration == 0) first_residual[m] = residual;
      double measured = residual;
      if (measure.kind == MeasureKind::relative) {
        const double size = value.norm();
        measured = size > 0.0 ? residual / size : (residual > 0.0 ? INFINITY : 0.0);
      } else if (measure.kind == MeasureKind::residual_relative) {
        measured = first_residual[m] > 0.0 ? residual / first_residual[m] : 0.0;
        // the first iteration defines r_0: it cannot converge by this measure alone
        if (iteration == 0 && residual > 0.0) measured = 1.0;
      }
      report.residuals[m] = measured;
      if (!(measured <= measure.limit)) converged = false;
      // a change over iterations needs two iterations to be measured
      if (reference_is_previous && iteration == 0) converged = false;
    }
    previous_first = first_out;
    report.converged = converged;
    if (converged && iteration + 1 >= settings_.min_iterations) break;
    if (iteration + 1 >= max_iterations) break;

    // Acceleration on the scaled, concatenated accelerated data: x_{k+1} from x_k and G(x_k).
    if (iteration == 0) {
      for (std::size_t d = 0; d < accelerated_.size(); ++d) {
        const double size =
            output.at(accelerated_[d]).norm() /
            std::sqrt(static_cast<double>(std::max<Eigen::Index>(output.at(accelerated_[d]).size(), 1)));
        scale[d] = size > 0.0 ? size : 1.0;  // a zero state keeps unit scaling (safe start)
      }
    }
    Eigen::Index total = 0;
    for (const auto& name : accelerated_) total += output.at(name).size();
    Vector input_vector(total), output_vector(total);
    Eigen::Index offset = 0;
    for (std::size_t d = 0; d < accelerated_.size(); ++d) {
      const Eigen::Index n = output.at(accelerated_[d]).size();
      input_vector.segment(offset, n) = used.at(accelerated_[d]) / scale[d];
      output_vector.segment(offset, n) = output.at(accelerated_[d]) / scale[d];
      offset += n;
    }
    const Vector next = acceleration_->next(input_vector, output_vector, iteration);
    // Data not accelerated are passed on as computed.
    for (const auto& [name, value] : output) used[name] = value;
    offset = 0;
    for (std::size_t d = 0; d < accelerated_.size(); ++d) {
      const Eigen::Index n = output.at(accelerated_[d]).size();
      used[accelerated_[d]] = next.segment(offset, n) * scale[d];
      offset += n;
    }
    log->debug("step {} iteration {}: residual {}", report.step, iteration + 1,
               report.residuals.empty() ? 0.0 : report.residuals.front());
  }
  report.iterations = iteration + 1;
  if (is_implicit(settings_.scheme) && !report.converged) {
    ++not_converged_;
    // Name the measure farthest above its limit (the first one may be a datum that never moves).
    std::size_t worst = 0;
    for (std::size_t m = 1; m < report.residuals.size(); ++m) {
      if (report.residuals[m] / settings_.convergence[m].limit >
          report.residuals[worst] / settings_.convergence[worst].limit)
        worst = m;
    }
    const std::string message =
        report.residuals.empty()
            ? fmt::format("coupling did not converge at step {}, t = {} s in {} iterations", report.step,
                          core::format_number(t1), report.iterations)
            : fmt::format(
                  "coupling did not converge at step {}, t = {} s in {} iterations ({} = {:.3e} against the "
                  "limit {})",
                  report.step, core::format_number(t1), report.iterations, settings_.convergence[worst].data,
                  report.residuals[worst], core::format_number(settings_.convergence[worst].limit));
    if (settings_.on_nonconvergence == OnNonConvergence::stop) {
      throw core::RuntimeError(message +
                               "; raise coupling.max_iterations, use acceleration = \"iqn_ils\" or reduce "
                               "the time step (coupling.on_nonconvergence = \"warn\" goes on)");
    }
    log->warn("{}", message);
  }
  first_.accept();
  second_.accept();
  acceleration_->end_step();
  first_data_ = first_out;
  second_data_ = second_out;
  accepted_ = merge(first_data_, second_data_);
  time_ = t1;
  predictor_.push(t1, accepted_);
  ++n_steps_;
  total_iterations_ += report.iterations;
  most_iterations_ = std::max(most_iterations_, report.iterations);
  if (statistics_) {
    std::vector<double> row{static_cast<double>(report.step), report.time, static_cast<double>(report.iterations),
                            report.converged ? 1.0 : 0.0, static_cast<double>(acceleration_->n_columns())};
    for (std::size_t m = 0; m < settings_.convergence.size(); ++m) {
      row.push_back(m < report.residuals.size() ? report.residuals[m] : 0.0);
    }
    statistics_->row(row);
  }
  return report;
}

nlohmann::json CouplingScheme::totals() const {
  nlohmann::json totals;
  totals["scheme"] = to_string(settings_.scheme);
  totals["acceleration"] = is_implicit(settings_.scheme) ? to_string(settings_.acceleration.kind) : "none";
  totals["steps"] = n_steps_;
  totals["iterations_total"] = total_iterations_;
  totals["iterations_mean"] =
      n_steps_ > 0 ? static_cast<double>(total_iterations_) / static_cast<double>(n_steps_) : 0.0;
  totals["iterations_max"] = most_iterations_;
  totals["steps_not_converged"] = not_converged_;
  return totals;
}

}  // namespace bfsi::coupling
