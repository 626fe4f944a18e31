// Responses of a pitch history: peak angle, oscillation amplitude, frequency and mean.
#include "sim/responses.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bfsi::sim {
namespace {

/// Vertex of the parabola through three equally spaced samples: offset in steps and value.
std::pair<double, double> parabola_vertex(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (std::abs(curvature) < 1e-300) return {0.0, b};
  const double offset = 0.5 * (a - c) / curvature;
  return {offset, b - 0.25 * (a - c) * offset};
}

}  // namespace

std::vector<Extremum> find_extrema(const std::vector<double>& t, const std::vector<double>& y, double t_start) {
  if (t.size() != y.size()) throw core::LogicError("find_extrema: t and y differ in length");
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_start) - t.begin());
  std::vector<Extremum> out;
  for (std::size_t i = std::max<std::size_t>(first, 1); i + 1 < y.size(); ++i) {
    const bool is_max = y[i] > y[i - 1] && y[i] >= y[i + 1];
    const bool is_min = y[i] < y[i - 1] && y[i] <= y[i + 1];
    if (!is_max && !is_min) continue;
    const auto [offset, value] = parabola_vertex(y[i - 1], y[i], y[i + 1]);
    out.push_back({i, t[i] + offset * 0.5 * (t[i + 1] - t[i - 1]), value, is_max});
  }
  return out;
}

Oscillation analyse_oscillation(const std::vector<double>& t, const std::vector<double>& y, double t_start) {
  if (t.size() != y.size()) throw core::LogicError("analyse_oscillation: t and y differ in length");
  Oscillation result;
  for (double v : y) result.max_abs = std::max(result.max_abs, std::abs(v));
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_start) - t.begin());
  for (std::size_t i = first; i < y.size(); ++i) result.peak_abs = std::max(result.peak_abs, std::abs(y[i]));
  if (t.size() < first + 3) return result;

  std::vector<double> peaks, valleys, extremum_times;
  double peak_abs = 0.0;
  for (const Extremum& e : find_extrema(t, y, t_start)) {
    extremum_times.push_back(e.time);
    peak_abs = std::max(peak_abs, std::abs(e.value));
    (e.maximum ? peaks : valleys).push_back(e.value);
  }
  if (!extremum_times.empty()) result.peak_abs = peak_abs;
  double area = 0.0;
  for (std::size_t i = first; i + 1 < t.size(); ++i) area += 0.5 * (y[i] + y[i + 1]) * (t[i + 1] - t[i]);
  const double span = t.back() - t[first];
  result.mean = span > 0 ? area / span : y[first];
  result.n_peaks = static_cast<int>(peaks.size());
  if (!peaks.empty() && !valleys.empty()) {
    double peak_mean = 0.0, valley_mean = 0.0;
    for (double p : peaks) peak_mean += p;
    for (double v : valleys) valley_mean += v;
    peak_mean /= static_cast<double>(peaks.size());
    valley_mean /= static_cast<double>(valleys.size());
    result.amplitude = 0.5 * (peak_mean - valley_mean);
  }
  // Successive extrema are half a period apart: a maximum and a minimum already give a frequency.
  if (extremum_times.size() >= 2) {
    result.frequency =
        static_cast<double>(extremum_times.size() - 1) / (2.0 * (extremum_times.back() - extremum_times.front()));
  }
  return result;
}

}  // namespace bfsi::sim
