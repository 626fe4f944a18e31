// Responses of a pitch history: peak angle, oscillation amplitude, frequency and mean.
#pragma once

#include <cstddef>
#include <vector>

namespace bfsi::sim {

/// What an oscillating signal did over a run.
struct Oscillation {
  double max_abs = 0.0;  ///< largest |y| over the whole run, the initial value included
  /// Largest |extremum| (maximum or minimum, parabolic fit) in the analysed window: the peak angle
  /// of the free oscillation after the release transient; without an extremum there, the largest |y|
  /// in the window.
  double peak_abs = 0.0;
  double amplitude = 0.0;  ///< half the mean peak-to-valley swing over the analysed window
  double frequency = 0.0;  ///< 1 / (2 x mean interval between successive extrema) (Hz); 0 if fewer than 2
  double mean = 0.0;       ///< mean of y over the analysed window (trapezoidal)
  int n_peaks = 0;         ///< maxima found in the window
};

/// A local maximum or minimum of a sampled signal, refined by the parabola through it and its neighbours.
struct Extremum {
  std::size_t sample = 0;  ///< index of the extreme sample
  double time = 0.0, value = 0.0;
  bool maximum = true;
};

/// The strict local extrema of y(t) over t >= t_start, in time order.
std::vector<Extremum> find_extrema(const std::vector<double>& t, const std::vector<double>& y, double t_start = 0.0);

/// Analyses y(t) over t >= t_start (a transient before it is skipped): local maxima and minima
/// (strict, with a parabolic fit through each extremum and its neighbours for their time and value).
Oscillation analyse_oscillation(const std::vector<double>& t, const std::vector<double>& y, double t_start = 0.0);

}  // namespace bfsi::sim
