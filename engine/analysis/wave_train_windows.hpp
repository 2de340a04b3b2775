// Time windows free of start-up transients in a flume with a paddle and a reflecting face, from the wave train's linear group speed (Dean & Dalrymple 1991, ch. 4).
#pragma once

namespace flumelab {

// A regular wave train started at t = 0 by a paddle at x = paddle_x that ramps its stroke up over
// ramp_s, travelling to a face at x = face_x that reflects it. Energy travels at the linear group
// speed. With F = face_x - paddle_x and x' = x - paddle_x, the train's full height arrives at x at
// ramp_s + x' / c_g; its leading edge (t = 0), reflected by the face, at (2 F - x') / c_g; and the
// paddle's answer to that reflection (its absorber's correction, or what it re-reflects) at
// (2 F + x') / c_g. Windows between these arrivals hold a stationary wave field; outside them the
// fronts and the absorber's start-up mix in (in the 2.2 flume a window across the paddle's answer
// read the incident height 10 % low at dp = 0.005 m and K_r = 1.06).
struct WaveTrainTravel {
  double paddle_x = 0.0;     // m
  double face_x = 0.0;       // m, > paddle_x
  double group_speed = 0.0;  // m/s, > 0
  double ramp_s = 0.0;       // s
  double period = 0.0;       // s, > 0
};

struct TimeWindow {
  double start = 0.0, end = 0.0;  // s; start >= end: empty
  double length() const { return end - start; }
  bool contains(const TimeWindow& inner, double slack = 1e-9) const {
    return inner.start >= start - slack && inner.end <= end + slack;
  }
};

// When only the incident wave, at full height, passes every point of [x_near, x_far] (measured
// between the paddle and the face): after the full height reached x_far, before the face's
// reflection of the leading edge reached x_far. Empty when the reflection comes first.
TimeWindow incident_only_window(const WaveTrainTravel& travel, double x_near, double x_far);

// When the standing wave in front of the face has formed, and the paddle has not yet answered it,
// at every point from `near_distance` to `far_distance` from the face: after the reflected full
// height reached far_distance, before the paddle's answer reached it.
TimeWindow standing_wave_window(const WaveTrainTravel& travel, double near_distance, double far_distance);

// The window shrunk by `margin` at each end, its start moved up to the next multiple of
// `sample_interval` (when positive: the first sample a record analysis uses), and cut to whole
// periods from there (empty when no whole period fits).
TimeWindow whole_periods(const TimeWindow& window, double period, double margin, double sample_interval = 0.0);

}  // namespace flumelab
