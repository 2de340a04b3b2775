// Transient-free windows from the wave train's linear group speed (Dean & Dalrymple 1991, ch. 4).
#include "engine/analysis/wave_train_windows.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flumelab {

namespace {

void check(const WaveTrainTravel& t) {
  if (!(t.face_x > t.paddle_x) || !(t.group_speed > 0.0) || !(t.period > 0.0) || !(t.ramp_s >= 0.0))
    throw std::invalid_argument("wave-train travel: needs face_x > paddle_x, group_speed > 0, period > 0, ramp_s >= 0");
}

}  // namespace

TimeWindow incident_only_window(const WaveTrainTravel& travel, double x_near, double x_far) {
  check(travel);
  const double far = std::max(x_near, x_far) - travel.paddle_x, span = travel.face_x - travel.paddle_x;
  // Full height at the farthest point; the reflected leading edge reaches the farthest point first.
  return {travel.ramp_s + far / travel.group_speed, (2.0 * span - far) / travel.group_speed};
}

TimeWindow standing_wave_window(const WaveTrainTravel& travel, double near_distance, double far_distance) {
  check(travel);
  const double far = std::max(near_distance, far_distance), span = travel.face_x - travel.paddle_x;
  // The reflected full height has travelled span + far; the paddle's answer to the leading edge
  // starts after 2 span and comes back span - far.
  return {travel.ramp_s + (span + far) / travel.group_speed, (3.0 * span - far) / travel.group_speed};
}

TimeWindow whole_periods(const TimeWindow& window, double period, double margin, double sample_interval) {
  if (!(period > 0.0)) throw std::invalid_argument("whole_periods: period must be positive");
  double start = window.start + margin;
  const double end = window.end - margin;
  if (sample_interval > 0.0) start = std::ceil(start / sample_interval - 1e-9) * sample_interval;
  const double periods = std::floor((end - start) / period + 1e-9);
  if (periods < 1.0) return {start, start};
  return {start, start + periods * period};
}

}  // namespace flumelab
