// Periodic figures of an unsteady flow run from its step histories.
#include "sim/flow_statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "io/files.hpp"
#include "sim/responses.hpp"

namespace bfsi::sim {

namespace {

/// The largest (sign +1) or smallest (sign -1) value of y over [first, y.size()), refined by a parabola
/// through the extreme sample and its neighbours.
double extreme(const std::vector<double>& y, std::size_t first, double sign) {
  std::size_t best = first;
  for (std::size_t i = first; i < y.size(); ++i) {
    if (sign * y[i] > sign * y[best]) best = i;
  }
  if (best == first || best + 1 >= y.size()) return y[best];
  const double a = y[best - 1], b = y[best], c = y[best + 1];
  const double curvature = a - 2.0 * b + c;
  return curvature != 0.0 ? b - 0.125 * (c - a) * (c - a) / curvature : b;
}

/// Trapezoidal mean of y over samples [first, last].
double mean(const std::vector<double>& t, const std::vector<double>& y, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t i = first + 1; i <= last; ++i) sum += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  const double span = t[last] - t[first];
  return span > 0.0 ? sum / span : y[first];
}

/// The samples of the first and last local maxima of y in [first, end): the whole periods of the
/// window; the whole window when y has fewer than two maxima.
std::pair<std::size_t, std::size_t> whole_periods(const std::vector<double>& y, std::size_t first) {
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = first + 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
    if (lo == 0) lo = i;
    hi = i;
  }
  return hi > lo ? std::pair{lo, hi} : std::pair{first, y.size() - 1};
}

/// Time of the last maximum of y (parabolic fit) at or before `latest`, -1 if none.
double last_maximum_before(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                           double latest) {
  for (std::size_t i = y.size() - 2; i > first; --i) {
    if (t[i] > latest || !(y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
    const double a = y[i - 1], b = y[i], c = y[i + 1];
    const double curvature = a - 2.0 * b + c;
    const double shift = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;  // in steps
    const double ti = t[i] + shift * (shift > 0.0 ? t[i + 1] - t[i] : t[i] - t[i - 1]);
    if (ti <= latest) return ti;
  }
  return -1.0;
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
  f.cl_max = extreme(cl, first, 1.0);
  f.cl_min = extreme(cl, first, -1.0);
  f.cd_max = extreme(cd, first, 1.0);
  f.cd_min = extreme(cd, first, -1.0);
  // Means over the whole lift periods of the window (a part period would bias them).
  const auto [lo, hi] = whole_periods(cl, first);
  f.cl_mean = mean(time, cl, lo, hi);
  f.cd_mean = mean(time, cd, lo, hi);
  const Oscillation lift = analyse_oscillation(time, cl, f.window_start);
  f.cl_amplitude = lift.amplitude;
  f.frequency = lift.frequency;
  f.periods = lift.n_peaks;
  f.strouhal = reference_speed > 0.0 ? f.frequency * reference_length / reference_speed : 0.0;
  if (f.frequency > 0.0 && !probe_times.empty()) {
    const double half = 0.5 / f.frequency;
    const double t0 = last_maximum_before(time, cl, first, std::min(time.back(), probe_times.back()) - half);
    if (t0 >= f.window_start) {
      f.half_period_time = t0 + half;
      for (const auto& p : probe_pressures) f.half_period_pressures.push_back(interpolate(probe_times, p, t0 + half));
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
