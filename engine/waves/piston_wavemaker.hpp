// Piston wavemaker: Biesel (1951) first-order transfer, optional Madsen (1971) second-order
// paddle motion, a smooth start ramp, and active absorption after Schaffer & Klopman (2000)
// (AWAS-style velocity correction from the elevation measured at the paddle) with drift control.
// The absorption gauge sits a little in front of the paddle: its reading is moved to the paddle
// by the travel time of the design wave (the reflected wave reaches the gauge first, the paddle's
// own wave reaches it later), so the offset does not re-reflect part of the returning wave.
#pragma once
#include "engine/sph/body_motion.hpp"
#include "engine/waves/linear_wave_theory.hpp"

#include <complex>
#include <deque>
#include <functional>
#include <limits>
#include <utility>

namespace flumelab {

struct PistonSettings {
  LinearWave wave;               // target incident wave
  bool second_order = false;     // add Madsen's second-harmonic paddle motion
  double ramp_periods = 2.0;
  // > 0: stop making waves after this many periods (ramped down like the start): a wave train for
  // testing the absorption alone. 0: waves for the whole run.
  double generation_periods = 0.0;
  bool absorption = true;
  double drift_correction_periods = 4.0;
  double gauge_offset = 0.0;     // m: how far in front of the paddle measure_elevation samples
  // Take the paddle's own near field (evanescent modes, piston_near_field_gain) out of the gauge
  // reading before it is compared with the target wave.
  bool near_field_correction = true;
  // What of the reflected-wave estimate drives the correction. FirstHarmonic: only its
  // design-frequency part over the last period (regular waves: the standing wave's bound
  // harmonics and set-up at the gauge are no reflected wave and make no paddle motion).
  // Broadband: all of it less its two-period mean.
  enum class Filter { FirstHarmonic, Broadband };
  Filter filter = Filter::FirstHarmonic;
  // In-situ calibration of the paddle's transfer at the design frequency (FirstHarmonic only).
  // From calibration_start to calibration_end (s), while only the paddle's own wave passes its
  // gauge, the absorber is held off and the gauge's design-frequency part is compared with the
  // target's: their complex ratio is the transfer the paddle really has (amplitude and phase).
  // Afterwards the reflected-wave estimate is the reading less the target times that transfer,
  // and the correction is divided by it, so a paddle that makes 5 % less than Biesel's wave no
  // longer reads that shortfall as a reflected wave. A window under one whole period: none.
  double calibration_start = 0.0;
  double calibration_end = 0.0;
};

// Mean of a sampled signal over exactly the last `window` seconds (trapezoids, the window's start
// interpolated); 0 until a whole window is in.
class RunningMean {
 public:
  double add(double time, double value, double window);
  void save_state(StateWriter& archive, const std::string& name) const;
  void load_state(const StateReader& archive, const std::string& name);

 private:
  struct Sample {
    double time;
    double value;
    double integral;  // of value from the first sample to `time`
  };
  std::deque<Sample> samples_;
};

// A sampled signal kept for `length` seconds and read back, interpolated, at an earlier time.
class DelayLine {
 public:
  explicit DelayLine(double length) : length_(length) {}
  void add(double time, double value);
  // The value at `time` (linear between samples); NaN before the first sample.
  double at(double time) const;
  // Whether a sample at or before `time` is held (false until the signal reaches that far back).
  bool holds(double time) const { return !samples_.empty() && samples_.front().first <= time; }
  void save_state(StateWriter& archive, const std::string& name) const;
  void load_state(const StateReader& archive, const std::string& name);

 private:
  double length_;
  std::deque<std::pair<double, double>> samples_;
};

// Horizontal paddle motion X(t) = ramp(t) [(S/2) sin wt + S2 sin 2wt] + absorption correction.
class PistonWavemaker : public BodyMotion {
 public:
  // The surface elevation at the paddle's absorption gauge now, given the simulation's state and
  // the paddle's current x (used when absorption is on; it may be empty otherwise).
  using AbsorptionGauge = std::function<double(const Simulation& simulation, double paddle_x)>;
  PistonWavemaker(PistonSettings settings, AbsorptionGauge gauge);

  Vec displacement(Real time) const override;
  Vec velocity(Real time) const override;
  Vec acceleration(Real time) const override;
  // The absorber's update after a step: reads the gauge in the simulation.
  void advance(Real time, const Simulation& simulation) override;
  // The same update with the gauge's reading given by `measure(paddle_x)` (a flume model instead
  // of a simulation; tests).
  void advance(Real time, const std::function<double(double)>& measure);
  // The absorber's memory: correction state, delay lines and running means.
  void save_state(StateWriter& archive, const std::string& prefix) const override;
  void load_state(const StateReader& archive, const std::string& prefix) override;

  // The target (incident) elevation at the paddle: ramp(t) (H/2) cos wt.
  double target_elevation(double time) const;
  double stroke() const { return stroke_; }
  double second_harmonic_amplitude() const { return second_amplitude_; }
  double correction_displacement() const { return correction_displacement_; }
  // The correction's drift (its displacement's mean over the last period), which the spring pulls back.
  double correction_drift() const { return correction_drift_; }
  double correction_velocity() const { return correction_velocity_; }
  // The last absorption update: the gauge's reading, the paddle's near field modelled there, and
  // the reflected-wave estimate (the near-field-free reading moved to the paddle's time, less the
  // target) and the part of it the paddle absorbs (FirstHarmonic: its design-frequency part;
  // Broadband: all but its two-period mean). NaN before the first update.
  double absorption_reading() const { return last_reading_; }
  double near_field_estimate() const { return last_near_field_; }
  double reflected_estimate() const { return last_reflected_; }
  double reflected_absorbed() const { return last_reflected_absorbed_; }
  double largest_excursion() const;   // bound on |X| for the geometry (with absorption margin)
  // The calibrated transfer (gauge's design-frequency part over the target's, complex; phase
  // positive for a wave arriving late); 1 until the calibration window has closed.
  std::complex<double> transfer() const { return transfer_; }
  bool calibrated() const { return calibrated_; }

 private:
  double ramp(double time) const;
  double ramp_rate(double time) const;
  double target_displacement(double time) const;
  double target_velocity(double time) const;
  double target_acceleration(double time) const;
  // At the gauge, from the paddle's oscillating motion now (`correction`: the absorption
  // correction's oscillating displacement).
  double near_field_elevation(double time, double correction) const;
  // The part of the reflected-wave estimate (at `time`) that drives the correction (settings' filter).
  double filtered_reflection(double time, double reflected);
  // Whether the calibration window is open at `time` (whole periods from calibration_start).
  bool calibrating(double time) const;
  void accumulate_calibration(double time, double reflected, double target);

  PistonSettings settings_;
  AbsorptionGauge gauge_;
  double omega_;
  double stroke_;
  double second_amplitude_;
  double absorption_gain_;          // paddle velocity per metre of reflected elevation
  double correction_velocity_ = 0.0;
  double correction_displacement_ = 0.0;
  double correction_drift_ = 0.0;
  double correction_time_ = 0.0;     // time of the last correction update
  double travel_time_ = 0.0;         // s: gauge offset / phase speed of the design wave
  double near_field_gain_ = 0.0;      // piston_near_field_gain at the gauge, design frequency
  double near_field_gain_second_ = 0.0;  // the same at twice it (the Madsen harmonic's motion)
  DelayLine readings_;                // near-field-free gauge elevation over the last travel time
  DelayLine absorption_velocities_;   // the correction's absorbing part over the last quarter period
  RunningMean reflected_mean_;        // one-period mean of the reflected-wave estimate
  RunningMean reflected_mean_twice_;  // and of that mean: the level left out of the correction
  RunningMean reflected_cosine_;      // one-period means of the estimate times cos wt and sin wt:
  RunningMean reflected_sine_;        // its design-frequency part (Filter::FirstHarmonic)
  RunningMean correction_mean_;       // one-period mean of the correction's displacement: its drift
  // Calibration: integrals over the window of the reflected estimate and of the target, times
  // cos wt and sin wt (trapezoids from the previous sample), and the transfer they give.
  double calibration_end_ = 0.0;      // calibration_start + whole periods (0: no calibration)
  double calibration_time_ = -1.0;    // time of the last accumulated sample (< 0: none yet)
  double calibration_last_[4] = {0.0, 0.0, 0.0, 0.0};
  double calibration_sum_[4] = {0.0, 0.0, 0.0, 0.0};
  std::complex<double> transfer_{1.0, 0.0};
  bool calibrated_ = false;
  double last_reading_ = std::numeric_limits<double>::quiet_NaN();
  double last_near_field_ = std::numeric_limits<double>::quiet_NaN();
  double last_reflected_ = std::numeric_limits<double>::quiet_NaN();
  double last_reflected_absorbed_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace flumelab
