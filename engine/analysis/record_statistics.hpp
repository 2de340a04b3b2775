// Statistics of probe time series of regular waves (what validate and the sweeps measure): the mean
// per-period range, the phase-averaged record, the peak of its Fourier series kept below the water
// column's acoustic modes, the moving average over the acoustic period, and the loss of wave height
// along the flume.
#pragma once
#include <cstddef>
#include <vector>

namespace flumelab {

// An up-crossing of a record through a level: the first sample at or above it after one below it,
// and the time of the crossing interpolated linearly between the two samples.
struct UpCrossing {
  std::size_t index = 0;
  double time = 0.0;
};
// Every up-crossing of `values` through `level`, in order.
std::vector<UpCrossing> up_crossings(const std::vector<double>& time, const std::vector<double>& values, double level);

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
// Its crest-to-trough range (NaN when it is empty): a wave's height without the noise that is not
// locked to the period (each period's own range adds that noise: at dp = 0.005 m it read the 2.2
// antinodes 4 % above their phase-averaged range).
double phase_averaged_range(const std::vector<double>& time, const std::vector<double>& values, double period,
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

// The water column's lowest acoustic period 4 d / c0 (quarter-wave mode: rigid bed, free surface).
double acoustic_period(double sound_speed, double depth);
// The record's mean over a window of `window` seconds centred on each sample (the exact mean of its
// linear interpolant); NaN where the window leaves the record. Its kernel is positive, so unlike a
// truncated Fourier series it never overshoots the record where the record has a kink (a pressure
// probe at the still-water level reads zero while the face is dry), and it removes every component
// whose period divides the window: with window = acoustic_period(c0, d) the water column's
// quarter-wave mode and all its overtones, while a wave harmonic of period T is damped by
// sin(pi window / T) / (pi window / T), alike in two records filtered alike.
std::vector<double> moving_average(const std::vector<double>& time, const std::vector<double>& values, double window);

}  // namespace flumelab
