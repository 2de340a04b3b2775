// Tests of the Goda & Suzuki (1976) and Mansard & Funke (1980) incident/reflected wave separation.
#include "engine/waves/linear_wave_theory.hpp"
#include "engine/analysis/reflection_analysis.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

using namespace flumelab;

namespace {

constexpr double pi = 3.14159265358979323846;

// A synthetic flume: eta = a_I cos(kx - wt) + a_R cos(kx + wt + phi)
//                        + second_fraction a_I cos(2(kx - wt)) + Gaussian noise.
struct SyntheticWaves {
  double period = 1.0;
  double depth = 0.4;
  double incident_height = 0.1;
  double reflection_coefficient = 0.4;
  double reflected_phase = 0.7;   // phi
  double second_harmonic_fraction = 0.0;
  double noise_std = 0.0;
  double sampling_interval = 0.02;
  double record_start_time = 0.0;
  std::size_t samples = 1500;
};

GaugeRecord make_gauge(const SyntheticWaves& waves, double position, std::mt19937& generator) {
  const double k = wavenumber(waves.period, waves.depth);
  const double omega = 2.0 * pi / waves.period;
  const double a_incident = 0.5 * waves.incident_height;
  const double a_reflected = waves.reflection_coefficient * a_incident;
  std::normal_distribution<double> noise(0.0, 1.0);
  GaugeRecord gauge;
  gauge.position = position;
  gauge.elevation.resize(waves.samples);
  for (std::size_t index = 0; index < waves.samples; ++index) {
    const double time = waves.record_start_time + static_cast<double>(index) * waves.sampling_interval;
    double eta = a_incident * std::cos(k * position - omega * time) +
                 a_reflected * std::cos(k * position + omega * time + waves.reflected_phase) +
                 waves.second_harmonic_fraction * a_incident * std::cos(2.0 * (k * position - omega * time));
    if (waves.noise_std > 0.0) eta += waves.noise_std * noise(generator);
    gauge.elevation[index] = eta;
  }
  return gauge;
}

ReflectionSettings settings_for(const SyntheticWaves& waves, double window_start, double window_end) {
  ReflectionSettings settings;
  settings.period = waves.period;
  settings.depth = waves.depth;
  settings.sampling_interval = waves.sampling_interval;
  settings.record_start_time = waves.record_start_time;
  settings.window_start = window_start;
  settings.window_end = window_end;
  settings.reference_position = 0.0;
  return settings;
}

double angle_difference(double first, double second) { return std::remainder(first - second, 2.0 * pi); }

struct Errors { double height, coefficient, phase; };

Errors errors_of(const ReflectionResult& result, const SyntheticWaves& waves) {
  return {std::abs(result.incident_height - waves.incident_height) / waves.incident_height,
          std::abs(result.reflection_coefficient - waves.reflection_coefficient),
          std::abs(angle_difference(result.reflection_phase, waves.reflected_phase))};
}

void add_mean_square(Errors& sum, const Errors& errors, int count) {
  sum.height += errors.height * errors.height / count;
  sum.coefficient += errors.coefficient * errors.coefficient / count;
  sum.phase += errors.phase * errors.phase / count;
}

// Linear error propagation of white noise (std sigma, M samples) through the least-squares
// amplitudes: E|dZ|^2 = 4 sigma^2 / M per gauge; cov(I, R) = E|dZ|^2 (A^H A)^{-1}, whose diagonal
// is n / (n^2 - |sum e^{2ikx}|^2). Returns the standard deviations of (H_I / H_I, K_r, phase).
Errors predicted_std(const SyntheticWaves& waves, const std::vector<double>& positions,
                     std::size_t sample_count) {
  const double k = wavenumber(waves.period, waves.depth);
  std::complex<double> sum(0.0, 0.0);
  for (double position : positions) sum += std::polar(1.0, 2.0 * k * position);
  const double n = static_cast<double>(positions.size());
  const double variance = 4.0 * waves.noise_std * waves.noise_std / static_cast<double>(sample_count) *
                          n / (n * n - std::norm(sum));
  const double magnitude_std = std::sqrt(0.5 * variance);  // one component of the complex error
  const double a_incident = 0.5 * waves.incident_height;
  const double a_reflected = waves.reflection_coefficient * a_incident;
  const double kr = waves.reflection_coefficient;
  return {magnitude_std / a_incident, magnitude_std * std::sqrt(1.0 + kr * kr) / a_incident,
          magnitude_std * std::sqrt(1.0 / (a_reflected * a_reflected) + 1.0 / (a_incident * a_incident))};
}

}  // namespace

TEST_CASE("both methods recover a known reflection exactly from clean signals", "[reflection]") {
  SyntheticWaves waves;
  std::mt19937 generator(1);
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const double x1 = 2.0;
  const GaugeRecord gauge_1 = make_gauge(waves, x1, generator);
  const GaugeRecord gauge_2 = make_gauge(waves, x1 + 0.25 * wavelength, generator);
  const GaugeRecord gauge_3 = make_gauge(waves, x1 + 0.1 * wavelength, generator);
  const ReflectionSettings settings = settings_for(waves, 2.0, 22.5);

  const ReflectionResult goda = goda_suzuki_two_gauge(gauge_1, gauge_2, settings);
  const ReflectionResult mansard = mansard_funke_three_gauge(gauge_1, gauge_3, gauge_2, settings);
  for (const ReflectionResult* result : {&goda, &mansard}) {
    const Errors errors = errors_of(*result, waves);
    std::printf("[reflection] clean, %s: H_I %.10f m, K_r %.10f, phase %.10f rad; errors %.1e / %.1e / "
                "%.1e; residual %.1e; %zu warnings\n",
                result == &goda ? "Goda-Suzuki" : "Mansard-Funke", result->incident_height,
                result->reflection_coefficient, result->reflection_phase, errors.height,
                errors.coefficient, errors.phase, result->fit_residual, result->warnings.size());
    CHECK(errors.height < 1e-9);
    CHECK(errors.coefficient < 1e-6);
    CHECK(errors.phase < 1e-6);
    CHECK(result->reflected_height == Approx(0.04).epsilon(1e-8));
    CHECK(result->fit_residual < 1e-10);
    CHECK(result->warnings.empty());
    CHECK(result->window.period_count == 20);
    CHECK(result->wavelength == Approx(wavelength).epsilon(1e-14));
  }
  // Incident phase at x_ref = 0 of cos(kx - wt) = cos(wt - kx): 0.
  CHECK(std::abs(goda.incident_phase) < 1e-9);
  const ReflectionResult swapped = goda_suzuki_two_gauge(gauge_2, gauge_1, settings);
  CHECK(swapped.reflection_coefficient == Approx(goda.reflection_coefficient).epsilon(1e-12));
}

TEST_CASE("reflection phase is zero at the face of a fully reflecting wall", "[reflection]") {
  SyntheticWaves waves;
  waves.reflection_coefficient = 1.0;
  const double wall = 6.3;
  const double k = wavenumber(waves.period, waves.depth);
  waves.reflected_phase = -2.0 * k * wall;  // eta_R = eta_I at x = wall: antinode at the wall
  std::mt19937 generator(2);
  const double wavelength = 2.0 * pi / k;
  const GaugeRecord gauge_1 = make_gauge(waves, 3.0, generator);
  const GaugeRecord gauge_2 = make_gauge(waves, 3.0 + 0.1 * wavelength, generator);
  const GaugeRecord gauge_3 = make_gauge(waves, 3.0 + 0.25 * wavelength, generator);
  ReflectionSettings settings = settings_for(waves, 5.0, 25.0);
  settings.reference_position = wall;
  const ReflectionResult goda = goda_suzuki_two_gauge(gauge_1, gauge_3, settings);
  const ReflectionResult mansard = mansard_funke_three_gauge(gauge_1, gauge_2, gauge_3, settings);
  CHECK(std::abs(goda.reflection_phase) < 1e-6);
  CHECK(std::abs(mansard.reflection_phase) < 1e-6);
  CHECK(goda.reflection_coefficient == Approx(1.0).epsilon(1e-9));
  CHECK(mansard.reflection_coefficient == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("exact recovery with T/dt not an integer, a record start offset and a second harmonic",
          "[reflection]") {
  SyntheticWaves waves;
  waves.sampling_interval = 0.013;     // T / dt = 76.92...
  waves.record_start_time = 0.37;
  waves.samples = 2000;                // record to 26.37 s
  waves.second_harmonic_fraction = 0.1;
  waves.reflected_phase = -2.5;
  std::mt19937 generator(3);
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const GaugeRecord gauge_1 = make_gauge(waves, 1.0, generator);
  const GaugeRecord gauge_2 = make_gauge(waves, 1.0 + 0.1 * wavelength, generator);
  const GaugeRecord gauge_3 = make_gauge(waves, 1.0 + 0.27 * wavelength, generator);
  const ReflectionSettings settings = settings_for(waves, 3.1, 26.0);
  const ReflectionResult goda = goda_suzuki_two_gauge(gauge_1, gauge_3, settings);
  const ReflectionResult mansard = mansard_funke_three_gauge(gauge_1, gauge_2, gauge_3, settings);
  for (const ReflectionResult* result : {&goda, &mansard}) {
    const Errors errors = errors_of(*result, waves);
    std::printf("[reflection] dt=0.013, t0=0.37, 10%% 2nd harmonic, %s: errors H_I %.1e, K_r %.1e, "
                "phase %.1e; window %.3f-%.3f s (%d periods, %zu samples)\n",
                result == &goda ? "Goda-Suzuki" : "Mansard-Funke", errors.height, errors.coefficient,
                errors.phase, result->window.start, result->window.end, result->window.period_count,
                result->window.sample_count);
    CHECK(errors.height < 1e-9);
    CHECK(errors.coefficient < 1e-6);
    CHECK(errors.phase < 1e-6);
  }
  // (3.1 - 0.37) / 0.013 = 210 samples; 22 periods = round(22 / 0.013) = 1692 samples.
  CHECK(goda.window.first_sample == 210);
  CHECK(goda.window.sample_count == 1692);
  CHECK(goda.window.period_count == 22);
}

TEST_CASE("noise and a second harmonic: errors within the predicted scatter", "[reflection]") {
  SyntheticWaves waves;
  waves.noise_std = 0.05 * waves.incident_height;   // 5 % of H
  waves.second_harmonic_fraction = 0.1;             // 10 % of the incident amplitude
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const std::vector<double> two = {2.0, 2.0 + 0.25 * wavelength};
  const std::vector<double> three = {2.0, 2.0 + 0.1 * wavelength, 2.0 + 0.25 * wavelength};
  const ReflectionSettings settings = settings_for(waves, 5.0, 25.0);   // 20 periods, 1000 samples
  const Errors goda_std = predicted_std(waves, two, 1000);
  const Errors mansard_std = predicted_std(waves, three, 1000);

  const int trials = 200;
  Errors goda_rms{0, 0, 0}, mansard_rms{0, 0, 0}, goda_first{0, 0, 0}, mansard_first{0, 0, 0};
  for (int trial = 0; trial < trials; ++trial) {
    std::mt19937 generator(12345u + static_cast<unsigned>(trial));
    const GaugeRecord gauge_1 = make_gauge(waves, three[0], generator);
    const GaugeRecord gauge_2 = make_gauge(waves, three[1], generator);
    const GaugeRecord gauge_3 = make_gauge(waves, three[2], generator);
    const Errors goda = errors_of(goda_suzuki_two_gauge(gauge_1, gauge_3, settings), waves);
    const Errors mansard = errors_of(mansard_funke_three_gauge(gauge_1, gauge_2, gauge_3, settings), waves);
    if (trial == 0) {
      goda_first = goda;
      mansard_first = mansard;
    }
    add_mean_square(goda_rms, goda, trials);
    add_mean_square(mansard_rms, mansard, trials);
  }
  goda_rms = {std::sqrt(goda_rms.height), std::sqrt(goda_rms.coefficient), std::sqrt(goda_rms.phase)};
  mansard_rms = {std::sqrt(mansard_rms.height), std::sqrt(mansard_rms.coefficient),
                 std::sqrt(mansard_rms.phase)};
  std::printf("[reflection] noise 5%% H + 10%% 2nd harmonic, K_r=0.4, 20 periods, dt=T/50:\n");
  std::printf("[reflection]   Goda-Suzuki  seed 12345: dH_I/H_I %.2e  dK_r %.2e  dphase %.2e rad\n",
              goda_first.height, goda_first.coefficient, goda_first.phase);
  std::printf("[reflection]   Goda-Suzuki  rms of %d:  %.2e  %.2e  %.2e (predicted std %.2e %.2e %.2e)\n",
              trials, goda_rms.height, goda_rms.coefficient, goda_rms.phase, goda_std.height,
              goda_std.coefficient, goda_std.phase);
  std::printf("[reflection]   Mansard-Funke seed 12345: dH_I/H_I %.2e  dK_r %.2e  dphase %.2e rad\n",
              mansard_first.height, mansard_first.coefficient, mansard_first.phase);
  std::printf("[reflection]   Mansard-Funke rms of %d: %.2e  %.2e  %.2e (predicted std %.2e %.2e %.2e)\n",
              trials, mansard_rms.height, mansard_rms.coefficient, mansard_rms.phase, mansard_std.height,
              mansard_std.coefficient, mansard_std.phase);
  // Single fixed-seed run: within 4 predicted standard deviations (for these settings about
  // 1.3 % of H_I, 0.014 in K_r and 0.034 rad for Goda-Suzuki; 1.1 %, 0.012, 0.03 rad Mansard-Funke).
  CHECK(goda_first.height < 4.0 * goda_std.height);
  CHECK(goda_first.coefficient < 4.0 * goda_std.coefficient);
  CHECK(goda_first.phase < 4.0 * goda_std.phase);
  CHECK(mansard_first.height < 4.0 * mansard_std.height);
  CHECK(mansard_first.coefficient < 4.0 * mansard_std.coefficient);
  CHECK(mansard_first.phase < 4.0 * mansard_std.phase);
  for (const Errors& first : {goda_first, mansard_first}) {
    CHECK(first.height < 0.02);
    CHECK(first.coefficient < 0.02);
    CHECK(first.phase < 0.05);
  }
  // The scatter over many seeds matches linear error propagation (no bias from the harmonic).
  for (const auto& pair : {std::make_pair(goda_rms, goda_std), std::make_pair(mansard_rms, mansard_std)}) {
    CHECK(pair.first.height < 1.4 * pair.second.height);
    CHECK(pair.first.coefficient < 1.4 * pair.second.coefficient);
    CHECK(pair.first.phase < 1.4 * pair.second.phase);
    CHECK(pair.first.coefficient > 0.5 * pair.second.coefficient);
  }
}

TEST_CASE("window trimming to whole periods", "[reflection]") {
  // Record of 1500 samples at dt = 0.02 s from t = 0 (covers [0, 30) s), T = 1 s.
  const TrimmedWindow plain = trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 1.0, 8.7);
  CHECK(plain.first_sample == 50);
  CHECK(plain.start == Approx(1.0));
  CHECK(plain.period_count == 7);
  CHECK(plain.end == Approx(8.0));
  CHECK(plain.sample_count == 350);
  // Start between samples: moves to the next sample.
  const TrimmedWindow shifted = trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 1.011, 8.7);
  CHECK(shifted.first_sample == 51);
  CHECK(shifted.start == Approx(1.02));
  CHECK(shifted.period_count == 7);
  // Up to the end of the record, and one period less when the snapped start leaves too few samples.
  const TrimmedWindow to_end = trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 10.0, 30.0);
  CHECK(to_end.period_count == 20);
  CHECK(to_end.first_sample + to_end.sample_count == 1500);
  CHECK(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 10.01, 30.0).period_count == 19);
  // Exactly two periods is enough; less is an error.
  CHECK(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 4.0, 6.0).period_count == 2);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 1.0, 2.9), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 4.01, 6.0), std::invalid_argument);
  // Outside the record, invalid timing.
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, -1.0, 8.0), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 10.0, 31.0), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 5.0, 1.0, 1.0, 8.0), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.0, 0.0, 1.0, 1.0, 8.0), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(0, 0.02, 0.0, 1.0, 1.0, 8.0), std::invalid_argument);
  CHECK_THROWS_AS(trim_to_whole_periods(1500, 0.02, 0.0, -1.0, 1.0, 8.0), std::invalid_argument);
  try {
    trim_to_whole_periods(1500, 0.02, 0.0, 1.0, 1.0, 2.5);
  } catch (const std::invalid_argument& error) {
    std::printf("[reflection] short-window message: %s\n", error.what());
  }
}

TEST_CASE("harmonic component: amplitude, phase and mean of any harmonic", "[reflection]") {
  const double period = 1.25, dt = 0.01, start = 5.0;
  const double omega = 2.0 * pi / period;
  std::vector<double> series(3000);
  for (std::size_t index = 0; index < series.size(); ++index) {
    const double time = start + static_cast<double>(index) * dt;
    series[index] = 0.3 + 0.05 * std::cos(omega * time - 0.4) + 0.01 * std::cos(2.0 * omega * time - 1.1) +
                    0.004 * std::cos(3.0 * omega * time + 2.0);
  }
  const TrimmedWindow window = trim_to_whole_periods(series.size(), dt, start, period, 7.0, 30.0);
  const HarmonicComponent first = harmonic_component(series, dt, start, period, 1, window);
  const HarmonicComponent second = harmonic_component(series, dt, start, period, 2, window);
  const HarmonicComponent third = harmonic_component(series, dt, start, period, 3, window);
  std::printf("[reflection] harmonics: a1 err %.1e, phase1 err %.1e, a2 err %.1e, phase2 err %.1e, "
              "a3 err %.1e, mean err %.1e\n",
              std::abs(first.amplitude - 0.05), std::abs(angle_difference(first.phase, 0.4)),
              std::abs(second.amplitude - 0.01), std::abs(angle_difference(second.phase, 1.1)),
              std::abs(third.amplitude - 0.004), std::abs(first.mean - 0.3));
  CHECK(first.amplitude == Approx(0.05).epsilon(1e-10));
  CHECK(std::abs(angle_difference(first.phase, 0.4)) < 1e-10);
  CHECK(first.cosine_coefficient == Approx(0.05 * std::cos(0.4)).epsilon(1e-10));
  CHECK(first.sine_coefficient == Approx(0.05 * std::sin(0.4)).epsilon(1e-10));
  CHECK(second.amplitude == Approx(0.01).epsilon(1e-10));
  CHECK(std::abs(angle_difference(second.phase, 1.1)) < 1e-9);
  CHECK(third.amplitude == Approx(0.004).epsilon(1e-9));
  CHECK(std::abs(angle_difference(third.phase, -2.0)) < 1e-9);
  CHECK(first.mean == Approx(0.3).epsilon(1e-12));
  // T / (2 dt) = 62.5: harmonic 62 resolved, 63 not.
  CHECK_NOTHROW(harmonic_component(series, dt, start, period, 62, window));
  CHECK_THROWS_AS(harmonic_component(series, dt, start, period, 63, window), std::invalid_argument);
  CHECK_THROWS_AS(harmonic_component(series, dt, start, period, 0, window), std::invalid_argument);
  // A window trimmed for another record timing, or one that does not fit the record.
  CHECK_THROWS_AS(harmonic_component(series, dt, 0.0, period, 1, window), std::invalid_argument);
  const std::vector<double> short_series(100, 0.0);
  CHECK_THROWS_AS(harmonic_component(short_series, dt, start, period, 1, window), std::invalid_argument);
  std::vector<double> broken = series;
  broken[window.first_sample + 10] = std::nan("");
  CHECK_THROWS_AS(harmonic_component(broken, dt, start, period, 1, window), std::invalid_argument);
}

TEST_CASE("Goda-Suzuki spacing warnings and singular spacing", "[reflection]") {
  SyntheticWaves waves;
  std::mt19937 generator(4);
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const ReflectionSettings settings = settings_for(waves, 2.0, 22.0);
  const GaugeRecord gauge_1 = make_gauge(waves, 2.0, generator);
  struct Case { double relative_spacing; bool warns; };
  for (const Case& spacing_case : {Case{0.25, false}, Case{0.06, false}, Case{0.44, false},
                                   Case{0.7, false}, Case{0.03, true}, Case{0.48, true},
                                   Case{0.53, true}, Case{1.02, true}}) {
    const GaugeRecord gauge_2 = make_gauge(waves, 2.0 + spacing_case.relative_spacing * wavelength, generator);
    const ReflectionResult result = goda_suzuki_two_gauge(gauge_1, gauge_2, settings);
    INFO("dl/L = " << spacing_case.relative_spacing);
    CHECK(result.warnings.empty() == !spacing_case.warns);
    // Clean data is still separated (the warning is about noise amplification).
    CHECK(result.reflection_coefficient == Approx(waves.reflection_coefficient).epsilon(1e-6));
    if (!result.warnings.empty() && spacing_case.relative_spacing == 0.03) {
      std::printf("[reflection] warning: %s\n", result.warnings.front().c_str());
    }
  }
  const GaugeRecord half_wave = make_gauge(waves, 2.0 + 0.5 * wavelength, generator);
  CHECK_THROWS_AS(goda_suzuki_two_gauge(gauge_1, half_wave, settings), std::invalid_argument);
  CHECK_THROWS_AS(goda_suzuki_two_gauge(gauge_1, gauge_1, settings), std::invalid_argument);
}

TEST_CASE("Mansard-Funke spacing rules", "[reflection]") {
  const double length = 1.5;
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.1 * length, 1.0 + 0.25 * length, length).empty());
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.09 * length, 1.0 + 0.32 * length, length).empty());
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.2 * length, 1.0 + 0.25 * length, length).size() == 1);
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.1 * length, 1.0 + 0.4 * length, length).size() == 1);
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.1 * length, 1.0 + 0.15 * length, length).size() == 1);
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.1 * length, 1.0 + 0.205 * length, length).size() == 1);
  CHECK(mansard_funke_spacing_warnings(1.0, 1.0 + 0.1 * length, 1.0 + 0.295 * length, length).size() == 1);
  CHECK(mansard_funke_spacing_warnings(1.0 + 0.1 * length, 1.0, 1.0 + 0.25 * length, length).size() >= 1);
  // Near-singular: every spacing close to a multiple of L/2 (and the other rules broken too).
  const auto near_singular =
      mansard_funke_spacing_warnings(1.0, 1.0 + 0.52 * length, 1.0 + 1.03 * length, length);
  bool singular_warning = false;
  for (const std::string& warning : near_singular) {
    singular_warning = singular_warning || warning.find("near-singular") != std::string::npos;
  }
  CHECK(singular_warning);
  const auto wide = mansard_funke_spacing_warnings(1.0, 1.0 + 0.2 * length, 1.0 + 0.4 * length, length);
  for (const std::string& warning : wide) {
    std::printf("[reflection] warning: %s\n", warning.c_str());
  }

  SyntheticWaves waves;
  std::mt19937 generator(5);
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const ReflectionSettings settings = settings_for(waves, 2.0, 22.0);
  const GaugeRecord gauge_1 = make_gauge(waves, 2.0, generator);
  const GaugeRecord gauge_2 = make_gauge(waves, 2.0 + 0.5 * wavelength, generator);
  const GaugeRecord gauge_3 = make_gauge(waves, 2.0 + 1.0 * wavelength, generator);
  CHECK_THROWS_AS(mansard_funke_three_gauge(gauge_1, gauge_2, gauge_3, settings), std::invalid_argument);
  const GaugeRecord gauge_4 = make_gauge(waves, 2.0 + 0.2 * wavelength, generator);
  const ReflectionResult flagged = mansard_funke_three_gauge(gauge_1, gauge_4, gauge_2, settings);
  CHECK(!flagged.warnings.empty());
  CHECK(flagged.reflection_coefficient == Approx(waves.reflection_coefficient).epsilon(1e-6));
}

TEST_CASE("reflection analysis rejects inconsistent records", "[reflection]") {
  SyntheticWaves waves;
  std::mt19937 generator(6);
  const ReflectionSettings settings = settings_for(waves, 2.0, 22.0);
  const GaugeRecord gauge_1 = make_gauge(waves, 2.0, generator);
  const GaugeRecord gauge_2 = make_gauge(waves, 2.3, generator);
  const GaugeRecord gauge_3 = make_gauge(waves, 2.5, generator);
  GaugeRecord shorter = gauge_2;
  shorter.elevation.pop_back();
  CHECK_THROWS_AS(goda_suzuki_two_gauge(gauge_1, shorter, settings), std::invalid_argument);
  CHECK_THROWS_AS(mansard_funke_three_gauge(gauge_1, gauge_2, shorter, settings), std::invalid_argument);
  GaugeRecord empty;
  empty.position = 2.3;
  CHECK_THROWS_AS(goda_suzuki_two_gauge(empty, empty, settings), std::invalid_argument);
  try {
    goda_suzuki_two_gauge(gauge_1, shorter, settings);
  } catch (const std::invalid_argument& error) {
    std::printf("[reflection] mismatch message: %s\n", error.what());
  }
  CHECK_THROWS_AS(goda_suzuki_two_gauge(gauge_1, gauge_2, settings_for(waves, 2.0, 3.5)),
                  std::invalid_argument);
  ReflectionSettings bad_depth = settings;
  bad_depth.depth = 0.0;
  CHECK_THROWS_AS(mansard_funke_three_gauge(gauge_1, gauge_2, gauge_3, bad_depth), std::invalid_argument);
}

TEST_CASE("Goda-Suzuki in windows: a reflection that arrives mid-record is dated to its window",
          "[reflection]") {
  // Incident wave throughout; the reflected wave (K_r 0.4) switched on at t = 14 s, where a 4-period
  // window begins: the windows before it must read no reflection, those after it K_r 0.4, each
  // exactly (whole periods, T / dt an integer).
  SyntheticWaves waves;
  std::mt19937 generator(1);
  const double wavelength = make_linear_wave(waves.period, waves.incident_height, waves.depth).length;
  const double x1 = 2.0, x2 = x1 + 0.25 * wavelength, arrival = 14.0;
  GaugeRecord gauge_1 = make_gauge(waves, x1, generator), gauge_2 = make_gauge(waves, x2, generator);
  SyntheticWaves incident_only = waves;
  incident_only.reflection_coefficient = 0.0;
  const GaugeRecord quiet_1 = make_gauge(incident_only, x1, generator), quiet_2 = make_gauge(incident_only, x2, generator);
  for (std::size_t i = 0; i < waves.samples; ++i)
    if (static_cast<double>(i) * waves.sampling_interval < arrival - 1e-9) {
      gauge_1.elevation[i] = quiet_1.elevation[i];
      gauge_2.elevation[i] = quiet_2.elevation[i];
    }
  ReflectionSettings settings = settings_for(waves, 2.0, 0.0);  // to the record's end
  const std::vector<ReflectionResult> windows = goda_suzuki_in_windows(gauge_1, gauge_2, settings, 4);
  // 30 s of record (1500 samples): windows from 2, 6, ..., 26 s, the last ending on the last sample.
  REQUIRE(windows.size() == 7);
  double worst = 0.0;
  for (const ReflectionResult& w : windows) {
    const bool reflected = w.window.start >= arrival - 1e-9;
    const double expected = reflected ? waves.reflection_coefficient : 0.0;
    std::printf("[reflection] window %.2f-%.2f s: H_I %.10f m, K_r %.10f (expected %.1f)\n", w.window.start,
                w.window.end, w.incident_height, w.reflection_coefficient, expected);
    CHECK(w.window.period_count == 4);
    CHECK(w.incident_height == Approx(waves.incident_height).epsilon(1e-9));
    worst = std::max(worst, std::abs(w.reflection_coefficient - expected));
  }
  std::printf("[reflection] windows: largest K_r error %.1e\n", worst);
  CHECK(worst < 1e-9);
  CHECK(windows.front().window.start == Approx(2.0));
  CHECK(windows.back().window.end == Approx(30.0));
  CHECK_THROWS_AS(goda_suzuki_in_windows(gauge_1, gauge_2, settings, 1), std::invalid_argument);
  // A window end before the record's: the windows inside it, the last ending there.
  settings.window_end = 14.0;
  CHECK(goda_suzuki_in_windows(gauge_1, gauge_2, settings, 4).size() == 3);
}
