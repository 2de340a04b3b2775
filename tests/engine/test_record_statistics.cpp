// Tier 1-2: statistics of wave records against records with exact answers (phase averaging, the
// harmonic-series maximum below the acoustic modes, the height loss along the flume).
#include "engine/analysis/record_statistics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace flumelab;

TEST_CASE("Phase-averaged maximum: a periodic record's own maximum, and noise not locked to the period averages out",
          "[statistics]") {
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

TEST_CASE("Phase-averaged range: a periodic record's crest to trough, below the mean per-period range under noise",
          "[statistics]") {
  // A steep standing-wave surface at an antinode: 0.08 m at the wave frequency, 0.01 m at twice it,
  // 0.002 m at three times it (range 0.164 m), sampled every 0.02 s over T = 0.8 s, plus 3 mm of
  // 13.1 Hz noise that is not locked to the period (10.48 cycles a period).
  const double period = 0.8, w = 2.0 * M_PI / period;
  std::vector<double> time, clean, noisy;
  for (int n = 0; n <= 800; ++n) {
    const double t = 0.02 * n;
    time.push_back(t);
    clean.push_back(0.08 * std::cos(w * t) + 0.01 * std::cos(2.0 * w * t) + 0.002 * std::cos(3.0 * w * t));
    noisy.push_back(clean.back() + 0.003 * std::sin(2.0 * M_PI * 13.1 * t));
  }
  const double exact = 0.164;  // crest 0.092 at w t = 0, trough -0.072 at w t = pi
  REQUIRE(phase_averaged_range(time, clean, period, 10.0, 13.2) == Approx(exact).epsilon(1e-9));
  const double averaged = phase_averaged_range(time, noisy, period, 10.0, 13.2);
  const double per_period = mean_period_range(time, noisy, period, 10.0, 13.2);
  std::printf("phase-averaged range with 3 mm of noise: %.5f m, mean per-period range %.5f m (exact %.3f m)\n", averaged,
              per_period, exact);
  CHECK(std::abs(averaged / exact - 1.0) < 0.005);  // four periods: the noise averages down
  CHECK(per_period / exact - 1.0 > 0.01);           // each period's range rides on the noise
  REQUIRE(std::isnan(phase_averaged_range(time, clean, period, 10.0, 10.5)));
}

TEST_CASE("Harmonic-series maximum: a wave record's own peak, without an acoustic ring locked to the wave period",
          "[statistics]") {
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

TEST_CASE("Harmonic-series maximum at the still-water level: two wetting impacts move it by under a sixth of what they do to the phase average",
          "[statistics]") {
  // The record of a probe at the still-water level: zero while the face is dry, the crest's
  // hydrostatic head while wet (0.03 m first harmonic, 0.006 m second, 0.004 m below: dry 40 % of
  // each period). In two of the four periods the water arrives with an impact, 900 and 850 Pa over
  // two samples at the wetting instant, as the caisson flume's front face shows at dp = 0.01 m
  // (fig9-B, B = 0.2 m: 913 Pa where the crest's pressure is 340 Pa).
  const double period = 1.0, w = 2.0 * M_PI / period;
  auto wet = [&](double t) {
    return std::max(0.0, 9810.0 * (0.03 * std::cos(w * t) + 0.006 * std::cos(2.0 * w * t) - 0.004));
  };
  std::vector<double> time, clean, spiky;
  for (int n = 0; n <= 1000; ++n) {
    time.push_back(0.02 * n);
    clean.push_back(wet(time.back()));
  }
  spiky = clean;
  int impacts = 0;
  for (std::size_t k = 1; k + 1 < time.size(); ++k)
    if ((time[k] > 15.5 && time[k] < 17.5) && clean[k] > 0.0 && clean[k - 1] == 0.0) {
      spiky[k] = 900.0;
      spiky[k + 1] = 850.0;
      ++impacts;
    }
  REQUIRE(impacts == 2);
  const int harmonics = acoustic_free_harmonics(10.0 * std::sqrt(9.81 * 0.6), 0.6, period);  // the caisson flume
  REQUIRE(harmonics == 5);
  const double raw_clean = phase_averaged_maximum(time, clean, period, 15.5, 19.5);
  const double raw_spiky = phase_averaged_maximum(time, spiky, period, 15.5, 19.5);
  const double series_clean = harmonic_series_maximum(time, clean, period, 15.5, 19.5, harmonics);
  const double series_spiky = harmonic_series_maximum(time, spiky, period, 15.5, 19.5, harmonics);
  std::printf("still-water level, 4 periods, 2 impacts: phase-averaged maximum %.1f -> %.1f Pa, harmonic series (%d) "
              "%.1f -> %.1f Pa\n", raw_clean, raw_spiky, harmonics, series_clean, series_spiky);
  // The dry half's kink: the truncated series of the clean record stays within 2 % of its peak.
  CHECK(std::abs(series_clean / raw_clean - 1.0) < 0.02);
  CHECK(raw_spiky - raw_clean > 100.0);  // the impacts set the phase average's maximum
  CHECK(std::abs(series_spiky - series_clean) < 0.15 * (raw_spiky - raw_clean));
  CHECK(std::abs(series_spiky / series_clean - 1.0) < 0.10);
}

TEST_CASE("Wave-height decay per metre: exact for a straight line, scale-free, zero for a flat one", "[statistics]") {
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


TEST_CASE("Up-crossings of a sampled sine fall at its zeros", "[statistics]") {
  // sin(2 pi t / T) - 0.5 crosses upwards at t = T/12 + n T; linear interpolation between samples
  // T/50 apart errs by about (dt^2 / 8) |f''| / |f'| = 1.8e-4 T there (allowed: 1.5e-3 T).
  const double period = 1.3;
  std::vector<double> time, values;
  for (int n = 0; n <= 250; ++n) {
    time.push_back(n * period / 50.0);
    values.push_back(std::sin(2.0 * 3.14159265358979323846 * time.back() / period) - 0.5);
  }
  const std::vector<UpCrossing> crossings = up_crossings(time, values, 0.0);
  REQUIRE(crossings.size() == 5);
  double worst = 0.0;
  for (std::size_t m = 0; m < crossings.size(); ++m) {
    const double exact = period / 12.0 + m * period;
    worst = std::max(worst, std::abs(crossings[m].time - exact));
    CHECK(time[crossings[m].index - 1] < exact);
    CHECK(time[crossings[m].index] >= exact);
  }
  std::printf("up-crossings of a sine at 50 samples per period: worst time error %.2e s (%.1e T)\n", worst, worst / period);
  CHECK(worst < 0.0015 * period);
  CHECK(up_crossings(time, values, 2.0).empty());  // a level the record never reaches
}

TEST_CASE("Moving average over the acoustic period: it removes the water column's ring and never overshoots a dry-wall kink",
          "[statistics]") {
  // A probe at the still-water level: zero while the face is dry, a crest with a strong second
  // harmonic while it is wet (the shape of the closed tank's record), sampled every 0.01 s like the
  // sloshing preset's probes; beside it the same record with the water column's quarter-wave mode
  // (c0 / 4d = 12.4 Hz for c0 = 10 sqrt(g d), d = 0.4 m), here ten of its periods to the wave's, so
  // that it is locked to the wave and phase averaging keeps it.
  const double depth = 0.4, c0 = 10.0 * std::sqrt(9.81 * depth);
  const double period = 10.0 * 4.0 * depth / c0, w = 2.0 * M_PI / period;
  auto wave = [&](double t) { return std::max(0.0, 300.0 * std::cos(w * t) + 200.0 * std::cos(2.0 * w * t) - 40.0); };
  std::vector<double> time, clean, ringing, line;
  for (int n = 0; n <= 600; ++n) {
    const double t = 0.01 * n;
    time.push_back(t);
    clean.push_back(wave(t));
    ringing.push_back(clean.back() + 30.0 * std::sin(2.0 * M_PI * c0 / (4.0 * depth) * t + 0.3));
    line.push_back(3.0 - 2.0 * t);
  }
  const double window = acoustic_period(c0, depth);
  REQUIRE(window == Approx(4.0 * depth / c0).epsilon(1e-15));
  // A linear record is its own moving average; where the window leaves the record, NaN.
  const std::vector<double> line_average = moving_average(time, line, window);
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] < 0.5 * window || time[k] > 6.0 - 0.5 * window)
      REQUIRE(std::isnan(line_average[k]));
    else
      REQUIRE(line_average[k] == Approx(line[k]).margin(1e-12));
  }
  const std::vector<double> clean_average = moving_average(time, clean, window);
  const std::vector<double> ringing_average = moving_average(time, ringing, window);
  double exact = 0.0;  // the continuous record's peak
  for (int j = 0; j < 100000; ++j) exact = std::max(exact, wave(period * j / 100000.0));
  const double raw = phase_averaged_maximum(time, ringing, period, 1.0, 5.8);
  const double filtered_clean = phase_averaged_maximum(time, clean_average, period, 1.0, 5.8);
  const double filtered_ringing = phase_averaged_maximum(time, ringing_average, period, 1.0, 5.8);
  const double series = harmonic_series_maximum(time, clean, period, 1.0, 5.8, 4);
  std::printf("dry-wall record, peak %.2f Pa: moving average %.2f (clean), %.2f (with the 12.4 Hz ring); "
              "phase-averaged raw %.2f; four-harmonic series %.2f\n",
              exact, filtered_clean, filtered_ringing, raw, series);
  REQUIRE(filtered_clean <= exact);                                            // a positive kernel: no overshoot
  REQUIRE(std::abs(filtered_ringing - filtered_clean) < 1e-3 * filtered_clean);  // the ring is gone
  REQUIRE(raw - exact > 10.0);     // the ring survives phase averaging
  REQUIRE(series - exact > 10.0);  // the truncated series overshoots the kink
  // The crest itself is damped about as a box of 0.081 s damps a peak this sharp: under 5 %.
  REQUIRE(filtered_clean > 0.95 * exact);
}
