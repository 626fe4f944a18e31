// Figures of a periodic unsteady flow run (vortex shedding): extremes and means of the load
// coefficients, the shedding frequency and Strouhal number, and the probe pressures half a period
// after a maximum of the lift (the Schaefer-Turek convention for the pressure difference).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace bfsi::sim {

struct PeriodicFlowFigures {
  double window_start = 0.0, window_end = 0.0;  ///< s: the analysed part of the run
  double cl_max = 0.0, cl_min = 0.0, cl_amplitude = 0.0;
  double cl_mean = 0.0, cd_mean = 0.0;  ///< over the whole lift periods of the window
  double cd_max = 0.0, cd_min = 0.0;
  double frequency = 0.0;  ///< Hz, of the lift (0: fewer than two periods in the window)
  double strouhal = 0.0;   ///< f L_ref / |u_inf|
  int periods = 0;         ///< lift maxima in the window
  /// Time of the last lift maximum t0 with t0 + 1 / (2 f) inside the window, and the probe pressures
  /// at t0 + 1 / (2 f) (linear in time between the steps); empty without probes or a frequency.
  double half_period_time = 0.0;
  std::vector<double> half_period_pressures;
};

/// Analyses the histories of an unsteady run: `time`, `cl`, `cd` per step and, per probe, its pressure
/// per step (`probe_times` may be empty without probes), over t >= window_start.
PeriodicFlowFigures analyse_periodic_flow(const std::vector<double>& time, const std::vector<double>& cl,
                                          const std::vector<double>& cd, const std::vector<double>& probe_times,
                                          const std::vector<std::vector<double>>& probe_pressures, double window_start,
                                          double reference_length, double reference_speed);

/// The same from a run folder's history.csv and probes.csv (absent: no probe figures).
PeriodicFlowFigures analyse_periodic_flow(const std::filesystem::path& history_csv,
                                          const std::filesystem::path& probes_csv, double window_start,
                                          double reference_length, double reference_speed);

}  // namespace bfsi::sim
