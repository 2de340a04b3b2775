// Piston wavemaker motion with second-order correction, ramp and active absorption.
#include "engine/waves/piston_wavemaker.hpp"

#include <cmath>

namespace flumelab {

void DelayLine::add(double time, double value) {
  samples_.emplace_back(time, value);
  // Keep one sample at or before the oldest time still asked for.
  while (samples_.size() > 2 && samples_[1].first <= time - length_) samples_.pop_front();
}

double DelayLine::at(double time) const {
  if (samples_.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (time <= samples_.front().first) return samples_.front().second;
  for (std::size_t k = 1; k < samples_.size(); ++k) {
    const auto& [t1, v1] = samples_[k];
    if (t1 < time) continue;
    const auto& [t0, v0] = samples_[k - 1];
    return t1 > t0 ? v0 + (v1 - v0) * (time - t0) / (t1 - t0) : v1;
  }
  return samples_.back().second;
}

PistonWavemaker::PistonWavemaker(PistonSettings settings, AbsorptionGauge gauge)
    : settings_(settings),
      gauge_(std::move(gauge)),
      travel_time_(settings.gauge_offset > 0.0 ? settings.gauge_offset / settings.wave.phase_speed : 0.0),
      readings_(travel_time_),
      absorption_velocities_(0.25 * settings.wave.period) {
  omega_ = settings_.wave.angular_frequency;
  stroke_ = piston_stroke(settings_.wave);
  second_amplitude_ = settings_.second_order ? madsen_second_harmonic_amplitude(settings_.wave) : 0.0;
  // Linear transfer at the design frequency: a paddle velocity amplitude U makes a wave of
  // amplitude U m1 / w (m1 = H/S), so a reflected wave eta_R is absorbed by dU = -w eta_R / m1.
  // In shallow water m1 -> kd and the gain becomes sqrt(g/d), the classic AWAS value.
  absorption_gain_ = omega_ / piston_height_to_stroke(settings_.wave.kd());
  if (settings_.absorption && settings_.near_field_correction) {
    const LinearWave& w = settings_.wave;
    const double offset = std::max(0.0, settings_.gauge_offset);
    near_field_gain_ = piston_near_field_gain(w, offset);
    near_field_gain_second_ =
        piston_near_field_gain(make_linear_wave(0.5 * w.period, w.height, w.depth, w.gravity), offset);
  }
  // Whole periods only: a steady wave's projections on cos and sin then have no cross terms.
  const double period = settings_.wave.period;
  const double whole = std::floor((settings_.calibration_end - settings_.calibration_start) / period);
  if (settings_.absorption && settings_.filter == PistonSettings::Filter::FirstHarmonic && whole >= 1.0)
    calibration_end_ = settings_.calibration_start + whole * period;
}

bool PistonWavemaker::calibrating(double t) const {
  return calibration_end_ > 0.0 && !calibrated_ && t <= calibration_end_;
}

void PistonWavemaker::accumulate_calibration(double t, double reflected, double target) {
  if (t < settings_.calibration_start) return;
  const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
  const double now[4] = {reflected * c, reflected * s, target * c, target * s};
  if (calibration_time_ >= 0.0)
    for (int k = 0; k < 4; ++k) calibration_sum_[k] += 0.5 * (calibration_last_[k] + now[k]) * (t - calibration_time_);
  for (int k = 0; k < 4; ++k) calibration_last_[k] = now[k];
  calibration_time_ = t;
}

double PistonWavemaker::near_field_elevation(double t, double correction) const {
  // Each part of the motion at its own frequency; the correction (absorbing design-frequency
  // waves) at the design frequency.
  const double first = ramp(t) * 0.5 * stroke_ * std::sin(omega_ * t) + correction;
  const double second = ramp(t) * second_amplitude_ * std::sin(2.0 * omega_ * t);
  return near_field_gain_ * first + near_field_gain_second_ * second;
}

namespace {

// Cosine ramp from 0 at t = 0 to 1 at t = length (a step at t = 0 for length <= 0), and its rate.
double cosine_ramp(double t, double length) {
  if (length <= 0.0) return t >= 0.0 ? 1.0 : 0.0;
  if (t >= length) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(M_PI * t / length));
}

double cosine_ramp_rate(double t, double length) {
  if (length <= 0.0 || t >= length || t <= 0.0) return 0.0;
  return 0.5 * M_PI / length * std::sin(M_PI * t / length);
}

}  // namespace

// The start ramp, times (with generation_periods > 0) the same ramp down after that many periods.
double PistonWavemaker::ramp(double t) const {
  const double length = settings_.ramp_periods * settings_.wave.period;
  const double up = cosine_ramp(t, length);
  if (settings_.generation_periods <= 0.0) return up;
  const double stop = settings_.generation_periods * settings_.wave.period;
  return up * (1.0 - cosine_ramp(t - stop, length));
}

double PistonWavemaker::ramp_rate(double t) const {
  const double length = settings_.ramp_periods * settings_.wave.period;
  const double up = cosine_ramp(t, length), up_rate = cosine_ramp_rate(t, length);
  if (settings_.generation_periods <= 0.0) return up_rate;
  const double stop = settings_.generation_periods * settings_.wave.period;
  const double down = 1.0 - cosine_ramp(t - stop, length), down_rate = -cosine_ramp_rate(t - stop, length);
  return up_rate * down + up * down_rate;
}

double PistonWavemaker::target_displacement(double t) const {
  return ramp(t) * (0.5 * stroke_ * std::sin(omega_ * t) + second_amplitude_ * std::sin(2.0 * omega_ * t));
}

double PistonWavemaker::target_velocity(double t) const {
  const double shape = 0.5 * stroke_ * std::sin(omega_ * t) + second_amplitude_ * std::sin(2.0 * omega_ * t);
  const double shape_rate =
      0.5 * stroke_ * omega_ * std::cos(omega_ * t) + 2.0 * omega_ * second_amplitude_ * std::cos(2.0 * omega_ * t);
  return ramp_rate(t) * shape + ramp(t) * shape_rate;
}

double PistonWavemaker::target_acceleration(double t) const {
  const double e = 1e-5 * settings_.wave.period;
  return (target_velocity(t + e) - target_velocity(t - e)) / (2.0 * e);
}

double PistonWavemaker::target_elevation(double t) const {
  return ramp(t) * 0.5 * settings_.wave.height * std::cos(omega_ * t);
}

Vec PistonWavemaker::displacement(Real t) const {
  const double correction = correction_displacement_ + correction_velocity_ * (t - correction_time_);
  return Vec(target_displacement(t) + correction, 0.0);
}

Vec PistonWavemaker::velocity(Real t) const { return Vec(target_velocity(t) + correction_velocity_, 0.0); }

Vec PistonWavemaker::acceleration(Real t) const { return Vec(target_acceleration(t), 0.0); }

double RunningMean::add(double time, double value, double window) {
  double integral = 0.0;
  if (!samples_.empty()) {
    const Sample& last = samples_.back();
    integral = last.integral + 0.5 * (last.value + value) * (time - last.time);
  }
  samples_.push_back({time, value, integral});
  const double start = time - window;
  while (samples_.size() > 2 && samples_[1].time <= start) samples_.pop_front();
  const Sample& first = samples_.front();
  if (first.time > start || samples_.size() < 2) return 0.0;  // less than a window so far
  // The integral at exactly time - window, within the first interval (linear values there).
  const Sample& next = samples_[1];
  const double s = next.time > first.time ? (start - first.time) / (next.time - first.time) : 0.0;
  const double value_at_start = first.value + s * (next.value - first.value);
  const double integral_at_start = first.integral + 0.5 * (first.value + value_at_start) * (start - first.time);
  return (integral - integral_at_start) / window;
}

void PistonWavemaker::advance(Real t, const Simulation& simulation) {
  if (!gauge_) {
    advance(t, std::function<double(double)>());
    return;
  }
  advance(t, [&](double paddle_x) { return gauge_(simulation, paddle_x); });
}

void PistonWavemaker::advance(Real t, const std::function<double(double)>& measure) {
  correction_displacement_ += correction_velocity_ * (t - correction_time_);
  correction_time_ = t;
  if (!settings_.absorption || !measure) return;
  const double gauge = measure(displacement(t).x());
  if (!std::isfinite(gauge)) return;  // no reading now (gauge dry): keep the correction
  // The gauge sees the paddle's evanescent near field as well as the waves (26 % of the wave
  // amplitude, in quadrature, at 5 cm in the section 2.2 case). Left in, it reads as a reflected
  // wave and moves the paddle off its target motion: by 27 % of the stroke in the linear model of
  // the tests. The near field is local, so it comes out at the reading's own time.
  // Only the correction's oscillation makes a near field: its displacement at the design
  // frequency is its absorbing velocity of a quarter period ago over omega. Its slow part (the
  // paddle's drift) makes none, and counted in (the displacement itself, or high-passed over two
  // periods) it closed a slow positive loop through the reflected estimate (gain x near-field gain
  // = 2 /s here) that walked the paddle 2-4 cm off and out of the flume at dp = 0.02 m.
  const double period = settings_.wave.period;
  const double absorbing = absorption_velocities_.at(t - 0.25 * period);
  const double near_field = near_field_elevation(t, std::isfinite(absorbing) ? absorbing / omega_ : 0.0);
  last_reading_ = gauge;
  last_near_field_ = near_field;
  readings_.add(t, gauge - near_field);
  // At the gauge the returning wave is tau ahead of the paddle and the paddle's wave tau behind, so
  // the reading of tau ago holds the reflected wave at the paddle now plus the outgoing wave of
  // 2 tau ago, which under absorption is the target (linear, design frequency). With the offset
  // read as if it were zero, a 0.05 m offset at kd = 2.5 sends back 16 % of the returning wave.
  if (!readings_.holds(t - travel_time_)) return;  // no reading old enough yet
  const double reading = readings_.at(t - travel_time_);
  const double target = target_elevation(t - 2.0 * travel_time_);
  double reflected = reading - target;
  if (calibrating(t)) {
    // Only the paddle's own wave at the gauge: what the reading differs from the target by is the
    // paddle's transfer error, not a reflected wave. The absorber waits; the drift spring acts.
    accumulate_calibration(t, reflected, target);
    last_reflected_ = reflected;
    last_reflected_absorbed_ = 0.0;
    absorption_velocities_.add(t, 0.0);
    correction_drift_ = correction_mean_.add(t, correction_displacement_, period);
    correction_velocity_ = -correction_drift_ / (settings_.drift_correction_periods * period);
    return;
  }
  if (calibration_end_ > 0.0 && !calibrated_) {
    // transfer = P(reading) / P(target) = 1 + P(reflected) / P(target), P(x) = integral x e^{i w t}.
    const std::complex<double> target_phasor(calibration_sum_[2], calibration_sum_[3]);
    if (std::abs(target_phasor) > 0.0)
      transfer_ = 1.0 + std::complex<double>(calibration_sum_[0], calibration_sum_[1]) / target_phasor;
    calibrated_ = true;
  }
  if (calibrated_) {
    // The target's design-frequency part times (transfer - 1): the rest of the paddle's own wave.
    const std::complex<double> error = transfer_ - 1.0;
    const double phase = omega_ * (t - 2.0 * travel_time_);
    reflected -= ramp(t - 2.0 * travel_time_) * 0.5 * settings_.wave.height *
                 (error.real() * std::cos(phase) + error.imag() * std::sin(phase));
  }
  // Only the oscillating part is a reflected wave. The mean (the standing wave's set-up at the
  // gauge, a few mm in the section 2.2 case) would otherwise hold the paddle back by
  // gain x mean x drift time: 5 cm at dp = 0.02 m, which lowered the water in the flume by
  // 7-11 mm over the run. The gauge also sits in the standing wave's bound harmonics (5-10 mm at
  // twice the design frequency in the section 2.2 case at dp = 0.01 m): read as reflected waves
  // they shook the paddle at 2w (30-40 mm/s) and sent free second harmonics down the flume.
  const double absorbed = filtered_reflection(t, reflected);
  last_reflected_ = reflected;
  last_reflected_absorbed_ = absorbed;
  const double drift_time = settings_.drift_correction_periods * period;
  const double absorbing_velocity = -absorption_gain_ * absorbed;
  absorption_velocities_.add(t, absorbing_velocity);
  // The spring pulls back the correction's drift only, its mean over the last period: on the
  // displacement itself it also acted on the absorbing oscillation, 1/(w tau) = 4 % of it in
  // quadrature at tau = 4 T, and re-reflected that much of the returning wave.
  correction_drift_ = correction_mean_.add(t, correction_displacement_, period);
  correction_velocity_ = absorbing_velocity - correction_drift_ / drift_time;
}

double PistonWavemaker::filtered_reflection(double t, double reflected) {
  const double period = settings_.wave.period;
  if (settings_.filter == PistonSettings::Filter::FirstHarmonic) {
    // The estimate's Fourier component at w over exactly the last period, rebuilt at t: it passes
    // a steady design-frequency wave unchanged and no mean or harmonic of it. Until a whole period
    // is in, the means are 0 and nothing is absorbed. In the absorption loop the one-period window
    // acts on the envelope as a moving average, whose frequency response stays inside the unit
    // circle, so the loop stays stable.
    const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
    const double a = reflected_cosine_.add(t, reflected * c, period);
    const double b = reflected_sine_.add(t, reflected * s, period);
    // Divided by the calibrated transfer (1 without calibration): the paddle's correction makes
    // its wave through the same transfer as its target motion.
    if (!calibrated_) return 2.0 * (a * c + b * s);
    const std::complex<double> part = std::complex<double>(a, b) / transfer_;
    return 2.0 * (part.real() * c + part.imag() * s);
  }
  // A moving average over exactly one period taken twice (a triangular window of two periods)
  // passes no harmonic of the design wave and is smooth. It still feeds a little of the loop's fast
  // oscillations back; in the delayed-gauge model of the tests that grows with the gauge offset,
  // which is why the offset is limited to 0.06 m.
  return reflected - reflected_mean_twice_.add(t, reflected_mean_.add(t, reflected, period), period);
}

double PistonWavemaker::largest_excursion() const {
  // Target motion plus room for the absorption correction (at most the reflected wave of a
  // fully reflecting structure, i.e. as much again as the target).
  return 2.0 * (0.5 * stroke_ + std::abs(second_amplitude_)) + 0.05 * stroke_;
}

}  // namespace flumelab

namespace flumelab {

namespace {

// A sample list in an archive: `stride` numbers per sample, one after another.
std::vector<double> read_samples(const StateReader& archive, const std::string& name, std::size_t stride,
                                 const char* what) {
  std::vector<double> flat;
  archive.read_array(name, flat);
  if (flat.size() % stride != 0) throw StateMismatch(name + ": not a list of " + what + " samples");
  return flat;
}

}  // namespace

void RunningMean::save_state(StateWriter& archive, const std::string& name) const {
  std::vector<double> flat;
  for (const Sample& s : samples_) flat.insert(flat.end(), {s.time, s.value, s.integral});
  archive.write_array(name, flat);
}

void RunningMean::load_state(const StateReader& archive, const std::string& name) {
  const std::vector<double> flat = read_samples(archive, name, 3, "(time, value, integral)");
  samples_.clear();
  for (std::size_t k = 0; k < flat.size(); k += 3) samples_.push_back({flat[k], flat[k + 1], flat[k + 2]});
}

void DelayLine::save_state(StateWriter& archive, const std::string& name) const {
  std::vector<double> flat;
  for (const auto& [time, value] : samples_) flat.insert(flat.end(), {time, value});
  archive.write_array(name, flat);
}

void DelayLine::load_state(const StateReader& archive, const std::string& name) {
  const std::vector<double> flat = read_samples(archive, name, 2, "(time, value)");
  samples_.clear();
  for (std::size_t k = 0; k < flat.size(); k += 2) samples_.emplace_back(flat[k], flat[k + 1]);
}

void PistonWavemaker::save_state(StateWriter& archive, const std::string& prefix) const {
  archive.write_array(prefix + "correction",
                      std::vector<double>{correction_velocity_, correction_displacement_, correction_drift_,
                                          correction_time_, last_reading_, last_near_field_, last_reflected_,
                                          last_reflected_absorbed_});
  readings_.save_state(archive, prefix + "readings");
  absorption_velocities_.save_state(archive, prefix + "absorption_velocities");
  reflected_mean_.save_state(archive, prefix + "reflected_mean");
  reflected_mean_twice_.save_state(archive, prefix + "reflected_mean_twice");
  reflected_cosine_.save_state(archive, prefix + "reflected_cosine");
  reflected_sine_.save_state(archive, prefix + "reflected_sine");
  correction_mean_.save_state(archive, prefix + "correction_mean");
  if (calibration_end_ > 0.0)
    archive.write_array(prefix + "calibration",
                        std::vector<double>{calibration_time_, calibration_last_[0], calibration_last_[1],
                                            calibration_last_[2], calibration_last_[3], calibration_sum_[0],
                                            calibration_sum_[1], calibration_sum_[2], calibration_sum_[3],
                                            transfer_.real(), transfer_.imag(), calibrated_ ? 1.0 : 0.0});
}

void PistonWavemaker::load_state(const StateReader& archive, const std::string& prefix) {
  std::vector<double> c;
  archive.read_array(prefix + "correction", c, 8);
  correction_velocity_ = c[0];
  correction_displacement_ = c[1];
  correction_drift_ = c[2];
  correction_time_ = c[3];
  last_reading_ = c[4];
  last_near_field_ = c[5];
  last_reflected_ = c[6];
  last_reflected_absorbed_ = c[7];
  readings_.load_state(archive, prefix + "readings");
  absorption_velocities_.load_state(archive, prefix + "absorption_velocities");
  reflected_mean_.load_state(archive, prefix + "reflected_mean");
  reflected_mean_twice_.load_state(archive, prefix + "reflected_mean_twice");
  reflected_cosine_.load_state(archive, prefix + "reflected_cosine");
  reflected_sine_.load_state(archive, prefix + "reflected_sine");
  correction_mean_.load_state(archive, prefix + "correction_mean");
  if (calibration_end_ > 0.0) {
    std::vector<double> k;
    archive.read_array(prefix + "calibration", k, 12);
    calibration_time_ = k[0];
    for (int i = 0; i < 4; ++i) calibration_last_[i] = k[1 + i];
    for (int i = 0; i < 4; ++i) calibration_sum_[i] = k[5 + i];
    transfer_ = {k[9], k[10]};
    calibrated_ = k[11] != 0.0;
  }
}

}  // namespace flumelab
