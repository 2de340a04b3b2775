// Reflection analysis of a finished run from its probe series only (Goda & Suzuki 1976 two-gauge
// and Mansard & Funke 1980 three-gauge methods).
#pragma once
#include "engine/analysis/reflection_analysis.hpp"
#include "app/case/case_config.hpp"
#include "app/case/design_model.hpp"
#include "app/case/probe_series.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace flumelab {

// The wave pressure (less the still water's at its height) of a pressure probe on a face, over the
// two-gauge analysis window: the phase-averaged record's extremes, the extremes of its Fourier
// series kept to the harmonics below the water column's acoustic modes (acoustic_free_harmonics:
// a wetting impact at the still-water level, one spike in a few periods, no longer sets them),
// beside the design model's linear amplitude at that face and height (NaN where it does not apply).
struct WallPressureRow {
  std::string probe, face;
  double z = 0.0;                       // m above the bed
  double maximum = 0.0, minimum = 0.0;  // Pa: the phase-averaged record's
  double series_maximum = 0.0, series_minimum = 0.0;  // Pa: its first `harmonics` harmonics'
  int harmonics = 0;
  double model_amplitude = 0.0;         // Pa
};

struct ReflectionReport {
  std::vector<std::string> gauges;        // names used
  std::vector<double> gauge_x;
  double window_start = 0.0, window_end = 0.0;  // requested (before trimming)
  bool has_two_gauge = false, has_three_gauge = false;
  ReflectionResult two_gauge;
  ReflectionResult three_gauge;
  // Time-resolved (analyze --windows N): Goda & Suzuki on the first two gauges in consecutive
  // windows of N periods over the whole record, and the paddle's own estimate of the returning wave
  // (probes/wavemaker.csv, its absorbed first harmonic; NaN without an absorbing paddle) in each.
  int periods_per_window = 0;
  std::vector<ReflectionResult> windows;
  std::vector<double> absorber_reflected_height;
  // The linear design model of the structure at the measured incident height (Goda & Suzuki's H_I,
  // else the preset's H).
  CaseDesignModel design_model;
  std::vector<WallPressureRow> wall_pressures;
  // The absorber's calibrated paddle transfer from summary.json (amplitude and phase in degrees,
  // positive when the paddle's wave arrives late); NaN where the run's absorber was not calibrated.
  double paddle_transfer_amplitude = std::nan("");
  double paddle_transfer_phase_deg = std::nan("");
  // What the separation used: the settings (window as requested) and the gauges' records.
  ReflectionSettings settings;
  std::vector<GaugeRecord> records;
};

// The window used when the preset gives none: after the start ramp and the time the first
// reflection needs to come back past the gauges (group speed), plus one period.
double automatic_window_start(const CaseConfig& config);

// Analyses gauges (names) of RUN_DIR/probes/wave_gauges.csv; throws std::runtime_error on
// missing files or gauges.
ReflectionReport analyze_reflection(const std::string& run_directory, const CaseConfig& config,
                                    const std::vector<std::string>& gauges, double window_start, double window_end,
                                    int periods_per_window = 0);

// Goda & Suzuki (and Mansard & Funke with a third gauge) on wave-gauge series in memory, e.g. the
// GUI's running estimate while a run goes on: `series` holds time_s and <gauge>_eta_m columns as
// probes/wave_gauges.csv does; window bounds <= 0 mean the automatic start and the series' end.
// Throws std::runtime_error naming `source` when a gauge is missing or the window is too short.
ReflectionReport separate_gauge_series(const ProbeSeries& series, const CaseConfig& config,
                                       const std::vector<std::string>& gauges, double window_start, double window_end,
                                       const std::string& source);

// The preset's analysis gauges (analysis.gauge_1 .. gauge_3, those set).
std::vector<std::string> analysis_gauges(const CaseConfig& config);

// With the preset's analysis section; periods_per_window > 0 adds the time-resolved windows.
ReflectionReport analyze_run(const std::string& run_directory, int periods_per_window = 0);

std::string format_reflection_report(const ReflectionReport& report);
std::string format_reflection_json(const ReflectionReport& report);

}  // namespace flumelab
