// The paper's wave validation cases (sections 2.2 and 2.3) against linear theory: standing-wave
// surface ranges at nodes and antinodes, incident height by Goda & Suzuki, wave-height decay
// along the flume, and the maximum wave pressure on the caisson face.
#pragma once
#include "app/validation_cases.hpp"

namespace flumelab {

struct WaveValidationTolerances {
  double antinode_range = 0.03;       // relative to 2H
  double node_range = 0.15;           // node range / 2H must stay below this
  double incident_height = 0.05;      // relative to H
  double pressure = 0.06;             // relative to the linear-theory maxima (the paper's target)
  double nonlinear_pressure = 0.06;   // relative to the fully nonlinear potential-flow maxima
  double decay_per_metre = 0.05;      // relative incident-height loss per metre
  // Progressive wave on a beach: the height loss per metre along the flume. 2 %/m over the 2.5-3.5 m
  // between paddle and structure in the paper's flumes keeps the incident height within the 5 % above.
  double progressive_decay_per_metre = 0.02;
};

// Runs the case into run_directory (overwritten) and measures it; with `reuse`, a finished run already
// there whose preset.toml is exactly this case's is measured instead of being run again.
std::vector<ValidationRow> validate_standing_wave(const SimulationConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tolerances, bool quiet,
                                                  bool reuse = false);
// `reference`, if given, receives the fully nonlinear maxima it judged against (height above the bed
// m, Pa), for the charts.
std::vector<ValidationRow> validate_wall_pressure(const SimulationConfig& config, const std::string& run_directory,
                                                  const WaveValidationTolerances& tolerances, bool quiet,
                                                  bool reuse = false,
                                                  std::vector<std::pair<double, double>>* reference = nullptr);

// The section 2.2 waves on a beach (passive damping zone, no structure, no absorption): the wave
// height at every gauge against H, and its loss per metre along the flume (least-squares line
// through the gauges' heights, relative to the line's value at the first gauge).
std::vector<ValidationRow> validate_progressive_wave(const SimulationConfig& config, const std::string& run_directory,
                                                     const WaveValidationTolerances& tolerances, bool quiet,
                                                     bool reuse = false);

// Relative loss per metre of a height H(x): -slope / H_line(x_first) of the least-squares line.
double height_decay_per_metre(const std::vector<double>& x, const std::vector<double>& height);

// Mean over the whole periods in [start, end] of the per-period range (max - min).
double mean_period_range(const std::vector<double>& time, const std::vector<double>& values, double period,
                         double start, double end);
// The record averaged at equal phase over the whole periods in [start, end]: one value per sampling
// interval of the period (linear interpolation between samples); empty when the window holds no
// whole period or leaves the record. A record periodic in `period` gives one period of itself;
// noise not locked to the period averages out.
std::vector<double> phase_averaged_record(const std::vector<double>& time, const std::vector<double>& values,
                                          double period, double start, double end);
// Its largest value (NaN when it is empty).
double phase_averaged_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                              double start, double end);
// The largest value of the phase-averaged record's Fourier series kept to its mean and harmonics
// 1..harmonics (evaluated on a grid 16 times finer than the record's): the wave's own pressure
// without the acoustic modes of weakly compressible SPH, which stand still in the water column and so
// are not averaged out over a few periods. NaN when the record is empty or harmonics < 1.
double harmonic_series_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                               double start, double end, int harmonics);
// The harmonics of the wave period kept by harmonic_series_maximum: those at most half the water
// column's lowest acoustic frequency c0 / (4 d), at least 3 (12.4 / 2 -> 6 for the 2.3 case at the
// presets' c0 = 10 sqrt(g d)).
int acoustic_free_harmonics(double sound_speed, double depth, double period);

}  // namespace flumelab
