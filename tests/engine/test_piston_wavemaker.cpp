// Tier 1-2: the piston wavemaker (Biesel stroke, ramp, second order, absorption) on flume models
// with exact answers.
#include "engine/waves/piston_wavemaker.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <complex>
#include <cstdio>
#include <utility>
#include <vector>

#include <cstdio>

using namespace flumelab;

TEST_CASE("Piston motion: Biesel stroke, smooth ramp, consistent velocity", "[wavemaker]") {
  PistonSettings s;
  s.wave = make_linear_wave(1.0, 0.1, 0.4);
  s.ramp_periods = 2.0;
  s.absorption = false;
  PistonWavemaker paddle(s, nullptr);
  REQUIRE(paddle.stroke() == Approx(0.06516).epsilon(2e-3));  // paper-cases.md: S ~ 65 mm
  REQUIRE(paddle.displacement(0.0).norm() == 0.0);
  REQUIRE(paddle.velocity(0.0).norm() == Approx(0.0).margin(1e-12));
  double worst = 0.0;
  for (double t = 0.05; t < 4.0; t += 0.173) {
    const double e = 1e-6;
    const double fd = (paddle.displacement(t + e).x() - paddle.displacement(t - e).x()) / (2 * e);
    worst = std::max(worst, std::abs(fd - paddle.velocity(t).x()));
    const double fa = (paddle.velocity(t + e).x() - paddle.velocity(t - e).x()) / (2 * e);
    REQUIRE(paddle.acceleration(t).x() == Approx(fa).margin(1e-4));
  }
  REQUIRE(worst < 1e-7);
  // After the ramp the excursion is S/2.
  double largest = 0.0;
  for (double t = 3.0; t < 4.0; t += 0.001) largest = std::max(largest, std::abs(paddle.displacement(t).x()));
  REQUIRE(largest == Approx(0.5 * paddle.stroke()).epsilon(1e-4));
}

TEST_CASE("A wave train: the paddle ramps down after generation_periods and stays still", "[wavemaker]") {
  PistonSettings s;
  s.wave = make_linear_wave(1.0, 0.1, 0.4);
  s.second_order = true;
  s.ramp_periods = 2.0;
  s.generation_periods = 5.0;
  s.absorption = false;
  PistonWavemaker paddle(s, nullptr);
  double worst = 0.0, largest_before = 0.0, largest_after = 0.0;
  for (double t = 0.01; t < 9.0; t += 0.0137) {
    const double e = 1e-6;
    const double fd = (paddle.displacement(t + e).x() - paddle.displacement(t - e).x()) / (2 * e);
    worst = std::max(worst, std::abs(fd - paddle.velocity(t).x()));
    if (t > 3.0 && t < 4.0) largest_before = std::max(largest_before, std::abs(paddle.displacement(t).x()));
    if (t >= 7.0) largest_after = std::max(largest_after, std::abs(paddle.displacement(t).x()) +
                                                             std::abs(paddle.velocity(t).x()));
  }
  REQUIRE(worst < 1e-7);  // the ramp down is smooth: velocity is the displacement's derivative
  REQUIRE(largest_before > 0.45 * paddle.stroke());
  REQUIRE(largest_after == 0.0);  // still from 5 + 2 periods on
  REQUIRE(paddle.target_elevation(7.5) == 0.0);  // the absorber then takes all it reads as returning
  // Without a start ramp the train starts and stops at once.
  s.ramp_periods = 0.0;
  PistonWavemaker abrupt(s, nullptr);
  REQUIRE(abrupt.velocity(4.9).x() != 0.0);
  REQUIRE(abrupt.velocity(5.1).x() == 0.0);
}

TEST_CASE("Second-order paddle adds Madsen's second harmonic", "[wavemaker]") {
  PistonSettings s;
  s.wave = make_linear_wave(1.0, 0.1, 0.4);
  s.ramp_periods = 0.0;
  s.absorption = false;
  s.second_order = true;
  PistonWavemaker paddle(s, nullptr);
  REQUIRE(paddle.second_harmonic_amplitude() == Approx(madsen_second_harmonic_amplitude(s.wave)));
  const double t = 0.13;
  const double w = s.wave.angular_frequency;
  REQUIRE(paddle.displacement(t).x() ==
          Approx(0.5 * paddle.stroke() * std::sin(w * t) + paddle.second_harmonic_amplitude() * std::sin(2 * w * t)));
}

TEST_CASE("Active absorption pushes against the reflected wave and holds the mean position", "[wavemaker]") {
  PistonSettings s;
  s.wave = make_linear_wave(1.0, 0.1, 0.4);
  s.ramp_periods = 0.0;
  s.drift_correction_periods = 4.0;
  double reflected = 0.01;
  double now = 0.5;
  PistonWavemaker* self = nullptr;
  s.near_field_correction = false;  // the model gauge reads no near field
  s.filter = PistonSettings::Filter::Broadband;  // all of the estimate, at once
  auto measure = [&](double) { return self->target_elevation(now) + reflected; };
  PistonWavemaker paddle(s, nullptr);
  self = &paddle;
  paddle.advance(0.5, measure);
  const double gain = s.wave.angular_frequency / piston_height_to_stroke(s.wave.kd());
  PistonSettings plain = s;
  plain.absorption = false;
  const PistonWavemaker target(plain, nullptr);
  // A positive reflected elevation is absorbed by moving the paddle away from the water.
  REQUIRE(paddle.velocity(0.5).x() - target.velocity(0.5).x() == Approx(-gain * reflected));
  REQUIRE(std::sqrt(9.81 / 0.4) < gain * 1.5);  // close to the shallow-water AWAS gain sqrt(g/d)
  // A constant elevation at the gauge (a wave set-up, a level change) is no reflected wave. With
  // the drift spring alone the paddle would settle at X = -gain eta tau (tau = drift periods x T:
  // 16 cm here). The two-period mean takes the level out after two periods (so the paddle moves at
  // most gain eta 1.5 T), and the spring then brings the paddle back to its mean position.
  const double tau = s.drift_correction_periods * s.wave.period;
  double largest = 0.0;
  for (int k = 0; k < 8000; ++k) {
    now += 0.005;
    paddle.advance(now, measure);
    largest = std::max(largest, std::abs(paddle.correction_displacement()));
  }
  std::printf("constant gauge offset of %.0f mm: paddle moved at most %.1f mm (spring alone: %.0f mm), %.1e mm "
              "after 40 s\n",
              1000 * reflected, 1000 * largest, 1000 * gain * reflected * tau,
              1000 * std::abs(paddle.correction_displacement()));
  REQUIRE(largest <= 1.5 * gain * reflected * s.wave.period);
  REQUIRE(std::abs(paddle.correction_displacement()) < 1e-3 * gain * reflected * tau);
}

TEST_CASE("First-harmonic absorption: only the reflected wave's design-frequency part moves the paddle",
          "[wavemaker]") {
  // The model gauge reads the target wave plus a "reflected" signal with a design-frequency wave,
  // a second harmonic and a constant level, whatever the paddle does (no feedback), so the
  // correction velocity less its drift-spring term is the filter's output times the gain.
  PistonSettings s;
  s.wave = make_linear_wave(0.8, 0.08, 0.4);
  s.ramp_periods = 0.0;
  s.near_field_correction = false;
  s.drift_correction_periods = 100.0;  // the spring term, added back below, stays small
  const double w = s.wave.angular_frequency, gain = w / piston_height_to_stroke(s.wave.kd());
  const double first = 0.01, second = 0.006, level = 0.004;
  double now = 0.0;
  PistonWavemaker* self = nullptr;
  auto reflected_first = [&](double t) { return first * std::cos(w * t + 0.7); };
  auto measure = [&](double) {
    return self->target_elevation(now) + reflected_first(now) + second * std::cos(2.0 * w * now - 0.3) + level;
  };
  PistonWavemaker paddle(s, nullptr);
  self = &paddle;
  double before_window = 0.0, worst = 0.0;
  const double dt = 1e-3;
  for (int k = 1; now < 4.0; ++k) {
    now = k * dt;
    paddle.advance(now, measure);
    const double velocity = paddle.correction_velocity() + paddle.correction_drift() / (100.0 * s.wave.period);
    if (now < s.wave.period - 2 * dt) before_window = std::max(before_window, std::abs(velocity));
    if (now > 2.0) worst = std::max(worst, std::abs(velocity + gain * reflected_first(now)));
  }
  std::printf("first-harmonic absorption filter: design-frequency part passed to %.1e of its velocity, with a "
              "second harmonic of 60 %% and a level of 40 %% beside it\n",
              worst / (gain * first));
  CHECK(before_window == 0.0);             // nothing until a whole period is in
  CHECK(worst < 1e-3 * gain * first);      // exactly the design-frequency part (trapezoid sums)
}

namespace {

// Re-reflection of a paddle with absorption in a linear flume model: the paddle's outgoing wave at
// its face is U/G + R (a paddle at rest reflects the returning wave R fully), and the gauge
// `offset` in front reads the outgoing wave of one travel time ago plus R of one travel time
// ahead. Returns the largest |outgoing - target| over the last five periods, over |R|.
// `paddle_offset` is the offset the paddle is told (0: it reads the gauge as if at the face). The
// model has no near field (the next test has one), so the paddle is told not to correct for it.
double rereflection(double offset, bool absorption, double paddle_offset) {
  PistonSettings s;
  s.wave = make_linear_wave(0.8, 0.08, 0.4);  // paper section 2.2: kd = 2.55
  s.ramp_periods = 2.0;
  s.absorption = absorption;
  s.gauge_offset = paddle_offset;
  s.near_field_correction = false;
  const double gain = s.wave.angular_frequency / piston_height_to_stroke(s.wave.kd());
  const double tau = offset / s.wave.phase_speed, w = s.wave.angular_frequency;
  const double returning = 0.3 * 0.5 * s.wave.height;  // a structure reflecting 30 %
  // The returning wave builds up over two periods from t = 4 s, as a reflection does.
  auto reflected = [&](double t) {
    const double build = std::clamp((t - 4.0) / (2.0 * s.wave.period), 0.0, 1.0);
    return returning * 0.5 * (1.0 - std::cos(M_PI * build)) * std::cos(w * t + 1.1);
  };
  std::vector<std::pair<double, double>> outgoing;  // (time, outgoing elevation at the face)
  auto outgoing_at = [&](double t) {
    if (outgoing.empty() || t <= outgoing.front().first) return 0.0;
    auto it = std::lower_bound(outgoing.begin(), outgoing.end(), std::make_pair(t, -1e300));
    if (it == outgoing.end()) return outgoing.back().second;
    const auto& [t1, e1] = *it;
    const auto& [t0, e0] = *(it - 1);
    return e0 + (e1 - e0) * (t - t0) / (t1 - t0);
  };
  double now = 0.0;
  auto measure = [&](double) { return outgoing_at(now - tau) + reflected(now + tau); };
  PistonWavemaker paddle(s, nullptr);
  const double dt = 2e-4;
  double worst = 0.0;
  for (int k = 1; now < 20.0; ++k) {
    now = k * dt;
    paddle.advance(now, measure);
    const double out = paddle.velocity(now).x() / gain + reflected(now);
    outgoing.emplace_back(now, out);
    if (now > 20.0 - 5 * s.wave.period) worst = std::max(worst, std::abs(out - paddle.target_elevation(now)));
  }
  return worst / returning;
}

}  // namespace

TEST_CASE("Absorption with the gauge in front of the paddle re-reflects almost nothing", "[wavemaker]") {
  // Without absorption the paddle sends the returning wave back whole; with the gauge at the face
  // the design-frequency absorption is exact; with the 0.05 m offset of the presets (and up to the
  // 0.06 m limit) the travel-time correction keeps it so. Reading the offset gauge as if it sat at the face re-reflects 16 % of
  // the returning wave and shifts the generated wave's phase: together 54 % of it here.
  const double none = rereflection(0.05, false, 0.05);
  const double at_face = rereflection(0.0, true, 0.0);
  const double naive = rereflection(0.05, true, 0.0);
  const double offset = rereflection(0.05, true, 0.05);
  const double limit = rereflection(0.06, true, 0.06);
  const double far = rereflection(0.15, true, 0.15);
  std::printf("re-reflection of a returning wave: no absorption %.3f, gauge at face %.4f, 0.05 m read as at the "
              "face %.4f, 0.05 m %.4f, 0.06 m %.4f, 0.15 m %.4f\n",
              none, at_face, naive, offset, limit, far);
  CHECK(none == Approx(1.0).margin(0.02));
  // The drift spring acts on the correction's one-period mean only; on the displacement itself it
  // re-reflected 2-3 % here (1/(w tau) of the absorbing motion in quadrature).
  CHECK(at_face < 0.005);
  CHECK(naive > 0.3);     // the error this test guards against
  CHECK(offset < 0.005);
  CHECK(limit < 0.005);   // the largest offset the parameter allows
  // Farther gauges do worse: the loop has a 2-tau delay, neutral in this model, and the mean
  // level taken out of the correction feeds a little of its fast oscillations back. At 0.15 m
  // that grows to 0.75 of the returning wave, hence the parameter's 0.06 m limit.
  CHECK(far > limit);
}

namespace {

// A paddle making waves with nothing coming back; its gauge `offset` in front reads the design
// wave there plus the paddle's evanescent near field nu X (linear piston theory). Returns the
// absorption correction's largest displacement over the last five periods, over the stroke
// amplitude S/2: how far the paddle strays from the motion that makes the target wave.
double stray_motion(double offset, bool correct_near_field) {
  PistonSettings s;
  s.wave = make_linear_wave(0.8, 0.08, 0.4);
  s.ramp_periods = 2.0;
  s.gauge_offset = offset;
  s.near_field_correction = correct_near_field;
  const double nu = piston_near_field_gain(s.wave, offset), k = s.wave.wavenumber, w = s.wave.angular_frequency;
  const double ramp_length = s.ramp_periods * s.wave.period;
  double now = 0.0;
  // The design wave at the gauge, with the paddle's start ramp (the same cosine ramp), plus the near field.
  auto measure = [&](double x) {
    const double ramp = now >= ramp_length ? 1.0 : 0.5 * (1.0 - std::cos(M_PI * now / ramp_length));
    return ramp * 0.5 * s.wave.height * std::cos(w * now - k * offset) + nu * x;
  };
  PistonWavemaker paddle(s, nullptr);
  double worst = 0.0;
  for (int k2 = 1; now < 20.0; ++k2) {
    now = k2 * 2e-4;
    paddle.advance(now, measure);
    if (now > 20.0 - 5 * s.wave.period) worst = std::max(worst, std::abs(paddle.correction_displacement()));
  }
  return worst / (0.5 * paddle.stroke());
}

}  // namespace

TEST_CASE("Absorption takes the paddle's own near field out of its gauge's reading", "[wavemaker]") {
  // 5 cm in front of the paddle the near field is 26 % of the wave amplitude, in quadrature. Read
  // as a reflected wave it moves the paddle off its target motion by about as much; corrected,
  // the paddle keeps to the target.
  const double left_in = stray_motion(0.05, false);
  const double corrected = stray_motion(0.05, true);
  const double at_face = stray_motion(0.0, true);
  std::printf("absorbing paddle with no returning wave, correction / (S/2): near field left in %.3f, corrected "
              "%.4f (gauge at the face, corrected: %.4f)\n",
              left_in, corrected, at_face);
  CHECK(left_in > 0.15);
  CHECK(corrected < 0.02);
  CHECK(at_face < 0.02);
}

TEST_CASE("Piston near field: mass conservation and decay away from the paddle", "[wavemaker]") {
  // Linear piston theory: the paddle's displaced volume X d is held by the progressive wave
  // (H/S X / k, the wave's volume in front of the paddle) and the evanescent modes together.
  for (double period : {0.8, 1.0, 1.4, 3.0}) {
    const LinearWave w = make_linear_wave(period, 0.05, 0.4);
    const double progressive = piston_height_to_stroke(w.kd()) / w.wavenumber;
    INFO("T = " << period);
    REQUIRE(progressive + piston_near_field_volume(w) == Approx(w.depth).epsilon(1e-6));
  }
  const LinearWave w = make_linear_wave(0.8, 0.08, 0.4);
  const double m1 = piston_height_to_stroke(w.kd());
  const double at_gauge = piston_near_field_gain(w, 0.05);
  std::printf("piston near field (T = 0.8 s, d = 0.4 m): %.4f at the face, %.4f at 5 cm, %.4f at 10 cm of the wave "
              "amplitude\n",
              piston_near_field_gain(w, 0.0) / m1, at_gauge / m1, piston_near_field_gain(w, 0.1) / m1);
  // The independent mode sum of the issue-3 notes (bisection roots, midpoint quadrature): 0.2584.
  REQUIRE(at_gauge / m1 == Approx(0.2584).margin(2e-4));
  REQUIRE(piston_near_field_gain(w, 0.0) > at_gauge);
  REQUIRE(piston_near_field_gain(w, 0.1) < at_gauge);
  REQUIRE(std::abs(piston_near_field_gain(w, 2.0)) < 1e-3 * at_gauge);  // like e^{-q1 x}, q1 > pi / (2 d)
  REQUIRE_THROWS_AS(piston_near_field_gain(w, -0.01), std::invalid_argument);
}


namespace {

// The linear flume model of `rereflection` with a paddle whose transfer is not Biesel's: its wave
// at the face is `efficiency` times the nominal one (U/G), `lag` seconds late. The returning wave
// (40 % of the incident) builds up from t = 8 s; the calibration window, when asked for, is
// 2.4-6.4 s. Returns the largest |outgoing - the paddle's own incident wave| over the last five of
// 26 s, over the returning wave's amplitude; `transfer` receives the calibrated transfer.
double rereflection_with_transfer(double efficiency, double lag, bool calibrate, std::complex<double>* transfer) {
  PistonSettings s;
  s.wave = make_linear_wave(0.8, 0.08, 0.4);
  s.ramp_periods = 2.0;
  s.gauge_offset = 0.05;
  s.near_field_correction = false;
  if (calibrate) {
    s.calibration_start = 2.4;
    s.calibration_end = 6.4;
  }
  const double gain = s.wave.angular_frequency / piston_height_to_stroke(s.wave.kd());
  const double tau = s.gauge_offset / s.wave.phase_speed, w = s.wave.angular_frequency;
  const double returning = 0.4 * 0.5 * s.wave.height;
  auto reflected = [&](double t) {
    const double build = std::clamp((t - 8.0) / (2.0 * s.wave.period), 0.0, 1.0);
    return returning * 0.5 * (1.0 - std::cos(M_PI * build)) * std::cos(w * t + 0.7);
  };
  // (time, paddle velocity, target-only velocity) and the interpolated value of a column at a time.
  std::vector<std::array<double, 3>> history;
  auto at = [&](double t, int column) {
    if (history.empty() || t <= history.front()[0]) return 0.0;
    auto it = std::lower_bound(history.begin(), history.end(), t,
                               [](const std::array<double, 3>& h, double x) { return h[0] < x; });
    if (it == history.end()) return history.back()[column];
    const auto& b = *it;
    const auto& a = *(it - 1);
    return a[column] + (b[column] - a[column]) * (t - a[0]) / (b[0] - a[0]);
  };
  auto outgoing = [&](double t) { return efficiency * at(t - lag, 1) / gain + reflected(t); };
  double now = 0.0;
  auto measure = [&](double) { return outgoing(now - tau) + reflected(now + tau); };
  PistonWavemaker paddle(s, nullptr);
  PistonSettings still = s;
  still.absorption = false;
  const PistonWavemaker target_only(still, nullptr);
  const double dt = 2e-4;
  double worst = 0.0;
  for (int k = 1; now < 26.0; ++k) {
    now = k * dt;
    paddle.advance(now, measure);
    history.push_back({now, paddle.velocity(now).x(), target_only.velocity(now).x()});
    if (now > 26.0 - 5 * s.wave.period) {
      const double own = efficiency * at(now - lag, 2) / gain;
      worst = std::max(worst, std::abs(outgoing(now) - own));
    }
  }
  if (transfer) *transfer = paddle.transfer();
  return worst / returning;
}

}  // namespace

TEST_CASE("Absorption calibrated on the paddle's own wave re-reflects almost nothing", "[wavemaker]") {
  // A paddle making 5 % less than Biesel's wave, 15 ms late (6.75 degrees at T = 0.8 s), as the
  // SPH paddle of the 2.2 flume does in amplitude: uncalibrated, the absorber reads the shortfall
  // as a reflected wave and sends back part of the returning one; calibrated in the window before
  // the reflection arrives, it measures the transfer and absorbs as the exact paddle does.
  const double efficiency = 0.95, lag = 0.015;
  std::complex<double> measured;
  const double exact = rereflection_with_transfer(1.0, 0.0, false, nullptr);
  const double plain = rereflection_with_transfer(efficiency, lag, false, nullptr);
  const double calibrated = rereflection_with_transfer(efficiency, lag, true, &measured);
  const double phase = 2.0 * M_PI * lag / 0.8;
  std::printf("re-reflection with a paddle at 0.95 of Biesel, 15 ms late: exact paddle %.4f, uncalibrated %.4f, "
              "calibrated %.4f; transfer %.4f at %.2f deg (true %.4f at %.2f deg)\n",
              exact, plain, calibrated, std::abs(measured), std::arg(measured) * 180.0 / M_PI, efficiency,
              phase * 180.0 / M_PI);
  CHECK(exact < 0.005);
  CHECK(plain > 0.03);  // the error the calibration removes
  CHECK(calibrated < 0.005);
  CHECK(std::abs(measured) == Approx(efficiency).margin(0.002));
  CHECK(std::arg(measured) == Approx(phase).margin(0.002));
  // Without a window (the structure too close) nothing is calibrated: the transfer stays 1.
  std::complex<double> none;
  rereflection_with_transfer(efficiency, lag, false, &none);
  CHECK(none == std::complex<double>(1.0, 0.0));
}
