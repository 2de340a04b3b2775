// Incident/reflected wave separation: Goda & Suzuki (1976) two gauges, Mansard & Funke (1980).
#include "engine/analysis/reflection_analysis.hpp"

#include "engine/waves/linear_wave_theory.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>

namespace flumelab {

namespace {

using Complex = std::complex<double>;

constexpr double pi = 3.14159265358979323846;

std::string format_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("reflection analysis: ") + name +
                                " must be positive and finite, got " + format_number(value));
  }
}

// Highest harmonic m with m / T strictly below the Nyquist frequency 1 / (2 dt).
int highest_resolved_harmonic(double sampling_interval, double period) {
  const double ratio = period / (2.0 * sampling_interval);
  return static_cast<int>(std::ceil(ratio - 1e-9)) - 1;
}

// Complex amplitude Z = A + iB of eta = A cos(omega t) + B sin(omega t) at the wave frequency.
Complex fundamental_amplitude(const GaugeRecord& gauge, const ReflectionSettings& settings,
                              const TrimmedWindow& window) {
  const HarmonicComponent component =
      harmonic_component(gauge.elevation, settings.sampling_interval, settings.record_start_time,
                         settings.period, 1, window);
  return Complex(component.cosine_coefficient, component.sine_coefficient);
}

void check_records(const std::vector<const GaugeRecord*>& gauges) {
  const std::size_t length = gauges.front()->elevation.size();
  for (std::size_t index = 0; index < gauges.size(); ++index) {
    const GaugeRecord& gauge = *gauges[index];
    if (!std::isfinite(gauge.position)) {
      throw std::invalid_argument("reflection analysis: gauge " + std::to_string(index + 1) +
                                  " has a non-finite position");
    }
    if (gauge.elevation.empty()) {
      throw std::invalid_argument("reflection analysis: gauge " + std::to_string(index + 1) +
                                  " has an empty record");
    }
    if (gauge.elevation.size() != length) {
      throw std::invalid_argument("reflection analysis: gauge records differ in length (gauge 1: " +
                                  std::to_string(length) + " samples, gauge " +
                                  std::to_string(index + 1) + ": " +
                                  std::to_string(gauge.elevation.size()) + ")");
    }
  }
}

// Fills heights, coefficient and phases from the complex amplitudes at the reference position.
void fill_result(Complex incident, Complex reflected, ReflectionResult& result) {
  result.incident_height = 2.0 * std::abs(incident);
  result.reflected_height = 2.0 * std::abs(reflected);
  result.reflection_coefficient = std::abs(reflected) / std::abs(incident);
  result.incident_phase = std::arg(incident);
  result.reflection_phase = std::arg(incident * std::conj(reflected));
}

}  // namespace

TrimmedWindow trim_to_whole_periods(std::size_t record_length, double sampling_interval,
                                    double record_start_time, double period, double window_start,
                                    double window_end) {
  require_positive(sampling_interval, "sampling interval");
  require_positive(period, "wave period");
  if (record_length == 0) throw std::invalid_argument("reflection analysis: empty record");
  if (!std::isfinite(record_start_time) || !std::isfinite(window_start) ||
      !std::isfinite(window_end)) {
    throw std::invalid_argument("reflection analysis: record start and window times must be finite");
  }
  const double tolerance = 1e-9 * sampling_interval;
  const double record_end = record_start_time + static_cast<double>(record_length) * sampling_interval;
  if (window_start < record_start_time - tolerance || window_end > record_end + tolerance) {
    throw std::invalid_argument("reflection analysis: window [" + format_number(window_start) + ", " +
                                format_number(window_end) + "] s lies outside the record [" +
                                format_number(record_start_time) + ", " + format_number(record_end) +
                                "] s");
  }
  if (window_end - window_start < 2.0 * period - tolerance) {
    throw std::invalid_argument("reflection analysis: window of " +
                                format_number(window_end - window_start) +
                                " s is shorter than two wave periods (2 T = " +
                                format_number(2.0 * period) + " s)");
  }
  TrimmedWindow window;
  const double first = std::ceil((window_start - record_start_time) / sampling_interval - 1e-9);
  window.first_sample = static_cast<std::size_t>(std::max(0.0, first));
  window.start = record_start_time + static_cast<double>(window.first_sample) * sampling_interval;
  int periods = static_cast<int>(std::floor((window_end - window.start) / period + 1e-9));
  std::size_t samples = 0;
  for (; periods >= 2; --periods) {
    samples = static_cast<std::size_t>(std::llround(periods * period / sampling_interval));
    if (window.first_sample + samples <= record_length) break;
  }
  if (periods < 2) {
    throw std::invalid_argument("reflection analysis: fewer than two whole wave periods of samples from t = " +
                                format_number(window.start) + " s to " + format_number(window_end) + " s");
  }
  window.period_count = periods;
  window.sample_count = samples;
  window.end = window.start + periods * period;
  return window;
}

HarmonicComponent harmonic_component(const std::vector<double>& elevation, double sampling_interval,
                                     double record_start_time, double period, int harmonic,
                                     const TrimmedWindow& window) {
  require_positive(sampling_interval, "sampling interval");
  require_positive(period, "wave period");
  if (harmonic < 1) throw std::invalid_argument("reflection analysis: harmonic must be >= 1");
  const int resolved = highest_resolved_harmonic(sampling_interval, period);
  if (harmonic > resolved) {
    throw std::invalid_argument("reflection analysis: harmonic " + std::to_string(harmonic) +
                                " is not below the Nyquist frequency (dt = " +
                                format_number(sampling_interval) + " s, T = " + format_number(period) +
                                " s)");
  }
  if (window.sample_count == 0 || window.first_sample + window.sample_count > elevation.size()) {
    throw std::invalid_argument("reflection analysis: window samples [" +
                                std::to_string(window.first_sample) + ", " +
                                std::to_string(window.first_sample + window.sample_count) +
                                ") do not fit a record of " + std::to_string(elevation.size()) +
                                " samples");
  }
  const double expected_start =
      record_start_time + static_cast<double>(window.first_sample) * sampling_interval;
  if (std::abs(window.start - expected_start) > 1e-6 * sampling_interval) {
    throw std::invalid_argument("reflection analysis: window start " + format_number(window.start) +
                                " s does not match sample " + std::to_string(window.first_sample) +
                                " of this record (t = " + format_number(expected_start) + " s)");
  }
  const int fitted = std::min(std::max(harmonic, 3), resolved);
  const Eigen::Index rows = static_cast<Eigen::Index>(window.sample_count);
  const Eigen::Index columns = 1 + 2 * fitted;
  Eigen::MatrixXd design(rows, columns);
  Eigen::VectorXd values(rows);
  const double angular_frequency = 2.0 * pi / period;
  // Local time tau = t - window.start keeps the phases small; rotated back to absolute time below.
  for (Eigen::Index row = 0; row < rows; ++row) {
    const double value = elevation[window.first_sample + static_cast<std::size_t>(row)];
    if (!std::isfinite(value)) {
      throw std::invalid_argument("reflection analysis: non-finite sample at index " +
                                  std::to_string(window.first_sample + static_cast<std::size_t>(row)));
    }
    values(row) = value;
    const double local_time = static_cast<double>(row) * sampling_interval;
    design(row, 0) = 1.0;
    for (int order = 1; order <= fitted; ++order) {
      const double argument = order * angular_frequency * local_time;
      design(row, 2 * order - 1) = std::cos(argument);
      design(row, 2 * order) = std::sin(argument);
    }
  }
  const Eigen::VectorXd coefficients = design.colPivHouseholderQr().solve(values);
  // eta = Re[c e^{-i n omega tau}], c = A + iB in local time; in absolute time c e^{i n omega t_w}.
  const Complex local(coefficients(2 * harmonic - 1), coefficients(2 * harmonic));
  const double window_phase = std::fmod(harmonic * angular_frequency * window.start, 2.0 * pi);
  const Complex absolute = local * std::polar(1.0, window_phase);
  HarmonicComponent component;
  component.mean = coefficients(0);
  component.cosine_coefficient = absolute.real();
  component.sine_coefficient = absolute.imag();
  component.amplitude = std::abs(absolute);
  component.phase = std::arg(absolute);
  return component;
}

std::vector<std::string> goda_suzuki_spacing_warnings(double spacing, double wavelength) {
  std::vector<std::string> warnings;
  const double relative = std::abs(spacing) / wavelength;
  const double folded = std::fmod(relative, 0.5);
  if (folded < 0.05 || folded > 0.45) {
    warnings.push_back("Goda-Suzuki: gauge spacing dl/L = " + format_number(relative) +
                       " is within 0.05 of a multiple of 1/2 (|sin k dl| = " +
                       format_number(std::abs(std::sin(2.0 * pi * relative))) +
                       " < 0.309): the separation is near-singular; use 0.05 < dl/L < 0.45");
  }
  return warnings;
}

std::vector<std::string> mansard_funke_spacing_warnings(double position_1, double position_2,
                                                        double position_3, double wavelength) {
  std::vector<std::string> warnings;
  if (!(position_1 < position_2 && position_2 < position_3)) {
    warnings.push_back("Mansard-Funke: gauges are not in increasing x order (x1 < x2 < x3)");
  }
  const double x12 = std::abs(position_2 - position_1) / wavelength;
  const double x13 = std::abs(position_3 - position_1) / wavelength;
  if (x12 < 0.08 || x12 > 0.12) {
    warnings.push_back("Mansard-Funke: x12/L = " + format_number(x12) +
                       " differs from the recommended 1/10 (accepted 0.08-0.12)");
  }
  if (!(x13 > 1.0 / 6.0 && x13 < 1.0 / 3.0)) {
    warnings.push_back("Mansard-Funke: x13/L = " + format_number(x13) +
                       " is outside the recommended range 1/6 < x13/L < 1/3");
  }
  if (std::abs(x13 - 0.2) < 0.01 || std::abs(x13 - 0.3) < 0.01) {
    warnings.push_back("Mansard-Funke: x13/L = " + format_number(x13) +
                       " is within 0.01 of 1/5 or 3/10, which the method excludes");
  }
  const double k = 2.0 * pi / wavelength;
  Complex sum(0.0, 0.0);
  for (double position : {position_1, position_2, position_3}) {
    sum += std::polar(1.0, 2.0 * k * (position - position_1));
  }
  const double determinant = 1.0 - std::norm(sum) / 9.0;
  if (determinant < 0.09) {
    warnings.push_back("Mansard-Funke: near-singular gauge geometry (normalised determinant " +
                       format_number(determinant) + " < 0.09: spacings close to multiples of L/2)");
  }
  return warnings;
}

ReflectionResult goda_suzuki_two_gauge(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                       const ReflectionSettings& settings) {
  check_records({&gauge_1, &gauge_2});
  ReflectionResult result;
  result.window = trim_to_whole_periods(gauge_1.elevation.size(), settings.sampling_interval,
                                        settings.record_start_time, settings.period,
                                        settings.window_start, settings.window_end);
  const double k = wavenumber(settings.period, settings.depth, settings.gravity);
  result.wavelength = 2.0 * pi / k;
  const double spacing = gauge_2.position - gauge_1.position;
  const double sine = std::sin(k * spacing);
  if (std::abs(sine) < 1e-6) {
    throw std::invalid_argument("Goda-Suzuki: gauge spacing " + format_number(spacing) +
                                " m is a multiple of L/2 (L = " + format_number(result.wavelength) +
                                " m): incident and reflected waves cannot be separated");
  }
  result.warnings = goda_suzuki_spacing_warnings(spacing, result.wavelength);
  const Complex amplitude_1 = fundamental_amplitude(gauge_1, settings, result.window);
  const Complex amplitude_2 = fundamental_amplitude(gauge_2, settings, result.window);
  // With the origin at gauge 1: Z1 = I1 + R1, Z2 = I1 e^{ik dl} + R1 e^{-ik dl}.
  const Complex denominator(0.0, 2.0 * sine);
  const Complex incident_at_1 =
      (amplitude_2 - amplitude_1 * std::polar(1.0, -k * spacing)) / denominator;
  const Complex reflected_at_1 =
      (amplitude_1 * std::polar(1.0, k * spacing) - amplitude_2) / denominator;
  const double shift = k * (settings.reference_position - gauge_1.position);
  fill_result(incident_at_1 * std::polar(1.0, shift), reflected_at_1 * std::polar(1.0, -shift),
              result);
  result.fit_residual = 0.0;
  return result;
}

std::vector<ReflectionResult> goda_suzuki_in_windows(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                                    const ReflectionSettings& settings, int periods_per_window) {
  if (periods_per_window < 2)
    throw std::invalid_argument("Goda-Suzuki in windows: a window must hold at least 2 periods, not " +
                                std::to_string(periods_per_window));
  check_records({&gauge_1, &gauge_2});
  require_positive(settings.sampling_interval, "sampling interval");
  require_positive(settings.period, "wave period");
  const double length = periods_per_window * settings.period, dt = settings.sampling_interval;
  // The record covers [t_0, t_0 + N dt), as in trim_to_whole_periods.
  const double record_end = settings.record_start_time + static_cast<double>(gauge_1.elevation.size()) * dt;
  const double last_end = settings.window_end > settings.window_start ? std::min(settings.window_end, record_end)
                                                                      : record_end;
  const auto samples = static_cast<std::size_t>(std::llround(length / dt));
  std::vector<ReflectionResult> windows;
  for (double start = settings.window_start; start + length <= last_end + 1e-9 * dt; start += length) {
    // A window starts at the first sample at or after its nominal start, up to one sample late, so
    // its end is given that sample of slack; it must still find its samples in the record.
    const double first = std::ceil((start - settings.record_start_time) / dt - 1e-9);
    if (first < 0.0 || static_cast<std::size_t>(first) + samples > gauge_1.elevation.size()) break;
    ReflectionSettings window = settings;
    window.window_start = start;
    window.window_end = std::min(start + length + dt, record_end);
    ReflectionResult result = goda_suzuki_two_gauge(gauge_1, gauge_2, window);
    if (result.window.period_count != periods_per_window) break;
    windows.push_back(std::move(result));
  }
  return windows;
}

ReflectionResult mansard_funke_three_gauge(const GaugeRecord& gauge_1, const GaugeRecord& gauge_2,
                                           const GaugeRecord& gauge_3,
                                           const ReflectionSettings& settings) {
  check_records({&gauge_1, &gauge_2, &gauge_3});
  ReflectionResult result;
  result.window = trim_to_whole_periods(gauge_1.elevation.size(), settings.sampling_interval,
                                        settings.record_start_time, settings.period,
                                        settings.window_start, settings.window_end);
  const double k = wavenumber(settings.period, settings.depth, settings.gravity);
  result.wavelength = 2.0 * pi / k;
  const GaugeRecord* gauges[3] = {&gauge_1, &gauge_2, &gauge_3};
  Complex sum(0.0, 0.0);
  for (const GaugeRecord* gauge : gauges) {
    sum += std::polar(1.0, 2.0 * k * (gauge->position - gauge_1.position));
  }
  if (1.0 - std::norm(sum) / 9.0 < 1e-12) {
    throw std::invalid_argument("Mansard-Funke: all gauge spacings are multiples of L/2 (L = " +
                                format_number(result.wavelength) +
                                " m): incident and reflected waves cannot be separated");
  }
  result.warnings = mansard_funke_spacing_warnings(gauge_1.position, gauge_2.position,
                                                   gauge_3.position, result.wavelength);
  // Least squares for (I, R) at the reference position: Z_p = I e^{ik s_p} + R e^{-ik s_p},
  // s_p = x_p - x_ref.
  Eigen::Matrix<Complex, 3, 2> design;
  Eigen::Matrix<Complex, 3, 1> measured;
  for (int row = 0; row < 3; ++row) {
    const double offset = gauges[row]->position - settings.reference_position;
    design(row, 0) = std::polar(1.0, k * offset);
    design(row, 1) = std::polar(1.0, -k * offset);
    measured(row) = fundamental_amplitude(*gauges[row], settings, result.window);
  }
  const Eigen::Matrix<Complex, 2, 1> solution = design.colPivHouseholderQr().solve(measured);
  fill_result(solution(0), solution(1), result);
  result.fit_residual = std::sqrt((design * solution - measured).squaredNorm() / 3.0);
  return result;
}

}  // namespace flumelab
