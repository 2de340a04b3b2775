// Tier 2-3: the paper's wave validation cases (sections 2.2 and 2.3), shortened for the suite:
// dp = 0.02 m (H/dp = 4-5 instead of 8), 12 s, looser tolerances stated below. The full cases
// run in `flumelab validate` (dp = 0.01 m) with the paper's targets.
#include "app/preset_file.hpp"
#include "app/wave_validation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace flumelab;

namespace {

// At H/dp = 4 the waves lose height along the flume (numerical dissipation); these bounds catch
// a broken wavemaker, reflection or probe (no reflection halves the antinode range; no waves
// give zero) while allowing the coarse resolution's damping.
WaveValidationTolerances coarse_tolerances() {
  WaveValidationTolerances t;
  t.antinode_range = 0.35;
  t.node_range = 0.30;
  t.incident_height = 0.30;
  t.pressure = 0.30;
  t.decay_per_metre = 0.30;
  return t;
}

void print_and_check(const std::vector<ValidationRow>& rows) {
  std::printf("%s", format_validation_table(rows).c_str());
  for (const auto& r : rows) {
    INFO(r.case_name << ": " << r.quantity << " ours " << r.ours << " theory " << r.theory << " error " << r.error
                     << " tolerance " << r.tolerance);
    CHECK(r.pass);
  }
}

}  // namespace

TEST_CASE("Standing wave in front of a solid caisson (paper 2.2), shortened", "[validation][waves]") {
  SimulationConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml");
  config.sph.dp_m = 0.02;
  config.time.duration_s = 12.0;
  config.analysis.window_start_s = 9.6;  // three periods after the reflection passed the gauges
  config.analysis.window_end_s = 12.0;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_standing_wave";
  print_and_check(validate_standing_wave(config, dir.string(), coarse_tolerances(), true));
}

TEST_CASE("Wave pressure on a solid caisson face (paper 2.3), shortened", "[validation][waves]") {
  SimulationConfig config = load_preset(preset_directory() + "/validation-wall-pressure.toml");
  config.sph.dp_m = 0.02;
  config.time.duration_s = 12.0;
  config.analysis.window_start_s = 9.0;
  config.analysis.window_end_s = 12.0;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_wall_pressure";
  // Linear theory does not hold for this steep standing wave (k a = 0.43 at the wall): the SPH maxima
  // read 24-34 % below it at dp = 0.02 m, as the fully nonlinear potential flow does (34 % at the
  // still-water level); 50 % still catches a missing wave. Against the fully nonlinear reference the
  // same run is measured +2.1 / -2.5 / -4.4 % off at z = 0.4 / 0.2 / 0 m; 10 % tells it from linear
  // theory's answer at the still-water level (52 % above the reference) and from a missing
  // reflection (about half).
  WaveValidationTolerances tolerances = coarse_tolerances();
  tolerances.pressure = 0.50;
  tolerances.nonlinear_pressure = 0.10;
  print_and_check(validate_wall_pressure(config, dir.string(), tolerances, true));
}

TEST_CASE("Phase-averaged maximum: a periodic record's own maximum, and noise not locked to the period averages out",
          "[validation]") {
  // A wave-pressure-like record: 300 Pa at the wave frequency plus 100 Pa at twice it, sampled every
  // 0.02 s (50 samples per 1 s period), with and without 40 Pa of 23.7 Hz "acoustic" noise.
  const double period = 1.0, w = 2.0 * M_PI / period;
  std::vector<double> time, clean, noisy;
  for (int n = 0; n <= 700; ++n) {
    const double t = 0.02 * n;
    time.push_back(t);
    clean.push_back(300.0 * std::cos(w * t) + 100.0 * std::cos(2.0 * w * t + 0.3));
    noisy.push_back(clean.back() + 40.0 * std::sin(2.0 * M_PI * 23.7 * t));
  }
  double exact = -1e9;
  for (int j = 0; j < 50; ++j) exact = std::max(exact, clean[450 + j]);
  REQUIRE(phase_averaged_maximum(time, clean, period, 9.0, 14.0) == Approx(exact).epsilon(1e-12));
  const double averaged = phase_averaged_maximum(time, noisy, period, 9.0, 14.0);
  // The mean of the five periods' own peaks (samples 450-699), which the noise lifts.
  double per_period = 0.0;
  for (int p = 0; p < 5; ++p) per_period += *std::max_element(noisy.begin() + 450 + 50 * p, noisy.begin() + 500 + 50 * p) / 5;
  std::printf("phase-averaged maximum with 40 Pa of noise: %.1f Pa, mean of per-period maxima %.1f Pa (clean %.1f Pa)\n",
              averaged, per_period, exact);
  CHECK(std::abs(averaged - exact) < 15.0);   // five periods: the noise falls by about sqrt(5)
  CHECK(per_period - exact > 15.0);           // each period's peak rides on the noise
  // A window shorter than one period has no average.
  REQUIRE(std::isnan(phase_averaged_maximum(time, clean, period, 9.0, 9.5)));
}

TEST_CASE("Harmonic-series maximum: a wave record's own peak, without an acoustic ring locked to the wave period",
          "[validation]") {
  // Wave pressure with three harmonics, sampled every 0.02 s, plus what weakly compressible SPH adds
  // at the bed: the water column's quarter-wave mode (c0 / 4d = 12.4 Hz for c0 = 10 sqrt(g d), d =
  // 0.4 m), rung anew each period by the wave and so locked to it; phase averaging keeps all of it.
  const double period = 1.0, w = 2.0 * M_PI / period;
  auto wave = [&](double t) {
    return 300.0 * std::cos(w * t) - 180.0 * std::cos(2.0 * w * t) + 25.0 * std::cos(3.0 * w * t + 0.2);
  };
  std::vector<double> time, clean, ringing;
  for (int n = 0; n <= 700; ++n) {
    const double t = 0.02 * n, tau = std::fmod(t, period);
    time.push_back(t);
    clean.push_back(wave(t));
    ringing.push_back(clean.back() + 30.0 * std::exp(-tau / 0.3) * std::sin(2.0 * M_PI * 12.4 * tau));
  }
  double exact = -1e9;  // the continuous record's peak (between samples)
  for (int j = 0; j < 100000; ++j) exact = std::max(exact, wave(period * j / 100000.0));
  const int harmonics = acoustic_free_harmonics(10.0 * std::sqrt(9.81 * 0.4), 0.4, period);
  REQUIRE(harmonics == 6);
  REQUIRE(acoustic_free_harmonics(5.0 * std::sqrt(9.81 * 2.0), 2.0, period) == 3);  // never fewer than 3
  const double series_clean = harmonic_series_maximum(time, clean, period, 9.0, 14.0, harmonics);
  const double series_ringing = harmonic_series_maximum(time, ringing, period, 9.0, 14.0, harmonics);
  const double averaged_ringing = phase_averaged_maximum(time, ringing, period, 9.0, 14.0);
  std::printf("peak %.2f Pa: harmonic series %.2f (clean), %.2f (with the locked 12.4 Hz ring); phase-averaged %.2f\n",
              exact, series_clean, series_ringing, averaged_ringing);
  REQUIRE(series_clean == Approx(exact).epsilon(1e-9));  // a record inside the kept band is its own series
  CHECK(std::abs(series_ringing - exact) < 3.0);
  CHECK(averaged_ringing - exact > 10.0);  // the ring survives phase averaging
  REQUIRE(std::isnan(harmonic_series_maximum(time, clean, period, 9.0, 9.5, harmonics)));
  REQUIRE(std::isnan(harmonic_series_maximum(time, clean, period, 9.0, 14.0, 0)));
}

TEST_CASE("Wave-height decay per metre: exact for a straight line, scale-free, zero for a flat one", "[validation]") {
  // H(x) = H0 (1 - r (x - x0)) has the loss r per metre relative to H(x0), whatever H0.
  const std::vector<double> x = {0.5, 1.0, 1.5, 2.0, 3.0};
  for (double h0 : {0.08, 1.0})
    for (double r : {0.0, 0.013, 0.2}) {
      std::vector<double> h;
      for (double xi : x) h.push_back(h0 * (1.0 - r * (xi - 0.5)));
      REQUIRE(height_decay_per_metre(x, h) == Approx(r).margin(1e-12));
    }
  // Gauges in any order; scatter about the line leaves the least-squares slope.
  REQUIRE(height_decay_per_metre({2.0, 0.5, 1.0}, {0.9, 1.0, 1.0}) == Approx(5.0 / 71.0).epsilon(1e-12));
  REQUIRE(std::isnan(height_decay_per_metre({1.0}, {1.0})));
}

TEST_CASE("Progressive wave on a beach: the paddle's height and its loss along the flume, shortened",
          "[validation][waves]") {
  SimulationConfig config = load_preset(preset_directory() + "/validation-progressive-wave.toml");
  config.sph.dp_m = 0.02;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_progressive_wave";
  // At H/dp = 4 the height at 0.5 m was 1.00 H and the loss 5.4 %/m (full case: dp = 0.01 m,
  // 5 % and 2 %/m). 30 % and 10 %/m still catch a paddle that makes no or half a wave, or a beach
  // that reflects (the heights would then swing between gauges).
  WaveValidationTolerances tolerances = coarse_tolerances();
  tolerances.progressive_decay_per_metre = 0.10;
  print_and_check(validate_progressive_wave(config, dir.string(), tolerances, true));
}
