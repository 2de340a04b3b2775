// Incident/reflected wave separation: Goda & Suzuki (1976) two gauges, Mansard & Funke (1980).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flumelab {

// Conventions. Sample i of a record is at time t_i = record_start_time + i * sampling_interval.
// x increases towards the structure; the incident wave travels in +x:
//     eta(x, t) = a_I cos(k x - omega t + e_I) + a_R cos(k x + omega t + e_R) + (other frequencies),
// written with complex amplitudes as eta = Re[(I e^{ikx} + R e^{-ikx}) e^{-i omega t}].
// k comes from the linear dispersion relation for the given period and depth.

// The analysis window actually used: whole wave periods starting at the first sample at or after
// the requested start.
struct TrimmedWindow {
  double start = 0.0;            // s, time of the first sample used
  double end = 0.0;              // s, start + period_count * period
  int period_count = 0;          // whole periods in the window (>= 2)
  std::size_t first_sample = 0;  // index of the first sample used
  std::size_t sample_count = 0;  // round(period_count * period / sampling_interval)
};

// Trims [window_start, window_end] to a whole number of periods. The record covers
// [t_0, t_0 + record_length * dt); the requested window must lie inside it. Throws
// std::invalid_argument for a non-positive interval or period, an empty record, a window outside
// the record, or fewer than 2 whole periods.
TrimmedWindow trim_to_whole_periods(std::size_t record_length, double sampling_interval,
                                    double record_start_time, double period, double window_start,
                                    double window_end);

// Harmonic n (frequency n / T) of a record over a trimmed window:
//     eta(t) ~ mean + cosine_coefficient cos(n omega t) + sine_coefficient sin(n omega t)
//            = mean + amplitude cos(n omega t - phase),     t the absolute time of the record,
// phase = atan2(sine, cosine) in (-pi, pi]. Obtained by a least-squares fit of a mean and the
// harmonics 1..max(n, 3) below the Nyquist frequency: on a window of whole periods with T / dt an
// integer this equals the discrete Fourier coefficients; otherwise it has no leakage between the
// fitted harmonics. Throws std::invalid_argument if n < 1, n / T is not below the Nyquist
// frequency, the window does not fit the record, or a sample in the window is not finite.
struct HarmonicComponent {
  double amplitude = 0.0;
  double phase = 0.0;               // rad
  double cosine_coefficient = 0.0;  // A in A cos + B sin
  double sine_coefficient = 0.0;    // B
  double mean = 0.0;
};
HarmonicComponent harmonic_component(const std::vector<double>& elevation, double sampling_interval,
                                     double record_start_time, double period, int harmonic,
                                     const TrimmedWindow& window);

struct GaugeRecord {
  double position = 0.0;           // m, x of the gauge
  std::vector<double> elevation;   // m, surface elevation samples
};

struct ReflectionSettings {
  double period = 0.0;              // s
  double depth = 0.0;               // m
  double gravity = 9.81;            // m/s^2
  double sampling_interval = 0.0;   // s
  double record_start_time = 0.0;   // s, time of sample 0 (the same for every gauge)
  double window_start = 0.0;        // s, requested analysis window
  double window_end = 0.0;          // s
  double reference_position = 0.0;  // m, x at which the phases are given (e.g. the wall face)
};

struct ReflectionResult {
  double incident_height = 0.0;         // m, H_I = 2 a_I
  double reflected_height = 0.0;        // m, H_R = 2 a_R
  double reflection_coefficient = 0.0;  // K_r = H_R / H_I
  // At x_ref = reference_position: eta_I = a_I cos(omega t - incident_phase) and
  // eta_R = a_R cos(omega t - incident_phase + reflection_phase): the reflected wave leads the
  // incident wave by reflection_phase (0 at the face of a fully reflecting vertical wall placed at
  // x_ref). Both in (-pi, pi]; reflection_phase is meaningless when H_R = 0.
  double reflection_phase = 0.0;
  double incident_phase = 0.0;
  // rms over the gauges of |measured - fitted| complex amplitude (m): Mansard & Funke's noise
  // estimate. Zero for the two-gauge method (exact fit).
  double fit_residual = 0.0;
  double wavelength = 0.0;  // m, linear-theory L used
  TrimmedWindow window;
  std::vector<std::string> warnings;  // spacing rules violated (the result is still returned)
};

// Goda & Suzuki (1976) with gauges at x1, x2 (spacing dl = x2 - x1, either order):
//     a_I = |Z2 - Z1 e^{-ik dl}| / (2 |sin k dl|),   a_R = |Z1 e^{ik dl} - Z2| / (2 |sin k dl|),
// Z = A + iB from eta = A cos(omega t) + B sin(omega t) at each gauge (Goda & Suzuki's real form:
// a_I = sqrt((A2 - A1 cos k dl - B1 sin k dl)^2 + (B2 + A1 sin k dl - B1 cos k dl)^2) / (2|sin k dl|)).
// Warns when dl/L mod 1/2 lies outside [0.05, 0.45], the recommended range (equivalently
// |sin k dl| < sin(pi/10) = 0.309: noise amplified over 3.2 times more than at dl = L/4). Throws
// std::invalid_argument when |sin k dl| < 1e-6 (no separation possible), for records of different
// or zero length, and for the window errors of trim_to_whole_periods.
ReflectionResult goda_suzuki_two_gauge(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                       const ReflectionSettings& settings);

// Goda & Suzuki in consecutive windows of periods_per_window whole periods from
// settings.window_start to settings.window_end (to the record's end when window_end is not after
// window_start): when the wave field is stationary, H_I and K_r stop changing from one window to
// the next. Windows that would run past the record are left out. Throws std::invalid_argument for
// periods_per_window < 2 and for the errors of goda_suzuki_two_gauge.
std::vector<ReflectionResult> goda_suzuki_in_windows(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                                    const ReflectionSettings& settings, int periods_per_window);

// Mansard & Funke (1980): least-squares fit of I, R to the three gauges' complex amplitudes
// Z_p = I e^{ik x_p} + R e^{-ik x_p} + noise_p. Gauge 1 is the one nearest the wavemaker.
// Warns when their spacing rules are violated (x12 = x2 - x1, x13 = x3 - x1):
//   x12 = L/10, accepted within 0.08 L .. 0.12 L;   L/6 < x13 < L/3;
//   x13 != L/5 and x13 != 3L/10, violated within 0.01 L;   gauges not in increasing x order;
//   and near-singular geometry: 1 - |sum_p e^{2ik x_p}|^2 / 9 < 0.09 (the two-gauge sin^2 k dl
//   rule applied to the normal matrix). Throws std::invalid_argument when that determinant is below
//   1e-12 and for the record and window errors of goda_suzuki_two_gauge.
ReflectionResult mansard_funke_three_gauge(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                           const GaugeRecord& gauge_3,
                                           const ReflectionSettings& settings);

// The spacing checks alone (used by the two methods above).
std::vector<std::string> goda_suzuki_spacing_warnings(double spacing, double wavelength);
std::vector<std::string> mansard_funke_spacing_warnings(double position_1, double position_2,
                                                        double position_3, double wavelength);

}  // namespace flumelab
