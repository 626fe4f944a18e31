// Periodic figures of an unsteady flow run from its step histories.
#include "sim/flow_statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/files.hpp"
#include "sim/responses.hpp"

namespace bfsi::sim {

namespace {

/// The largest (sign +1) or smallest (sign -1) of the extrema of that kind; without one, the extreme
/// sample of [first, end).
double extreme(const std::vector<double>& y, const std::vector<Extremum>& extrema, std::size_t first, double sign) {
  const bool maximum = sign > 0.0;
  double best = sign * y[first];
  bool found = false;
  for (const Extremum& e : extrema) {
    if (e.maximum != maximum) continue;
    best = found ? std::max(best, sign * e.value) : sign * e.value;
    found = true;
  }
  if (!found) {
    for (std::size_t i = first; i < y.size(); ++i) best = std::max(best, sign * y[i]);
  }
  return sign * best;
}

/// Trapezoidal mean of y over samples [first, last].
double mean(const std::vector<double>& t, const std::vector<double>& y, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t i = first + 1; i <= last; ++i) sum += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  const double span = t[last] - t[first];
  return span > 0.0 ? sum / span : y[first];
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const auto i = static_cast<std::size_t>(it - t.begin());
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1.0 - w) * y[i - 1] + w * y[i];
}

}  // namespace

PeriodicFlowFigures analyse_periodic_flow(const std::vector<double>& time, const std::vector<double>& cl,
                                          const std::vector<double>& cd, const std::vector<double>& probe_times,
                                          const std::vector<std::vector<double>>& probe_pressures, double window_start,
                                          double reference_length, double reference_speed) {
  BFSI_REQUIRE(time.size() == cl.size() && time.size() == cd.size(),
               core::LogicError("analyse_periodic_flow: histories of different lengths"));
  PeriodicFlowFigures f;
  if (time.size() < 3) return f;
  const auto first = static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), window_start) - time.begin());
  if (first + 3 > time.size()) return f;
  f.window_start = time[first];
  f.window_end = time.back();
  const std::vector<Extremum> lift_extrema = find_extrema(time, cl, f.window_start);
  const std::vector<Extremum> drag_extrema = find_extrema(time, cd, f.window_start);
  f.cl_max = extreme(cl, lift_extrema, first, 1.0);
  f.cl_min = extreme(cl, lift_extrema, first, -1.0);
  f.cd_max = extreme(cd, drag_extrema, first, 1.0);
  f.cd_min = extreme(cd, drag_extrema, first, -1.0);
  // Means over the whole lift periods of the window, first to last maximum (a part period would bias
  // them); over the whole window with fewer than two maxima.
  std::vector<const Extremum*> maxima;
  for (const Extremum& e : lift_extrema) {
    if (e.maximum) maxima.push_back(&e);
  }
  const std::size_t lo = maxima.size() >= 2 ? maxima.front()->sample : first;
  const std::size_t hi = maxima.size() >= 2 ? maxima.back()->sample : time.size() - 1;
  f.cl_mean = mean(time, cl, lo, hi);
  f.cd_mean = mean(time, cd, lo, hi);
  const Oscillation lift = analyse_oscillation(time, cl, f.window_start);
  f.cl_amplitude = lift.amplitude;
  f.frequency = lift.frequency;
  f.periods = lift.n_peaks;
  f.strouhal = reference_speed > 0.0 ? f.frequency * reference_length / reference_speed : 0.0;
  if (f.frequency > 0.0 && !probe_times.empty()) {
    // The last lift maximum t0 with t0 + 1 / (2 f) inside the histories.
    const double half = 0.5 / f.frequency, latest = std::min(time.back(), probe_times.back()) - half;
    for (auto it = maxima.rbegin(); it != maxima.rend(); ++it) {
      if ((*it)->time > latest) continue;
      f.half_period_time = (*it)->time + half;
      for (const auto& p : probe_pressures)
        f.half_period_pressures.push_back(interpolate(probe_times, p, f.half_period_time));
      break;
    }
  }
  return f;
}

PeriodicFlowFigures analyse_periodic_flow(const std::filesystem::path& history_csv,
                                          const std::filesystem::path& probes_csv, double window_start,
                                          double reference_length, double reference_speed) {
  const io::CsvTable history = io::CsvTable::read(history_csv);
  std::vector<double> probe_times;
  std::vector<std::vector<double>> pressures;
  if (std::filesystem::exists(probes_csv)) {
    const io::CsvTable probes = io::CsvTable::read(probes_csv);
    probe_times = probes.numbers("time");
    for (std::size_t k = 0; probes.has_column(fmt::format("p_{}", k)); ++k) {
      pressures.push_back(probes.numbers(fmt::format("p_{}", k)));
    }
  }
  return analyse_periodic_flow(history.numbers("time"), history.numbers("cl"), history.numbers("cd"), probe_times,
                               pressures, window_start, reference_length, reference_speed);
}

}  // namespace bfsi::sim
