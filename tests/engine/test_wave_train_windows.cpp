// Tier 2: transient-free windows from the wave train's travel times (exact values of the linear
// group-speed arrivals) and the cut to whole periods.
#include "engine/analysis/wave_train_windows.hpp"
#include "engine/waves/linear_wave_theory.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <stdexcept>

using namespace flumelab;

TEST_CASE("Wave-train windows: arrivals by the group speed, whole periods, bad input", "[analysis]") {
  // The 2.2 flume: paddle at 0, face at 3.5 m, T = 0.8 s, d = 0.4 m, a ramp of two periods.
  const LinearWave wave = make_linear_wave(0.8, 0.08, 0.4, 9.81);
  const WaveTrainTravel travel{0.0, 3.5, wave.group_speed, 1.6, 0.8};
  const double cg = wave.group_speed;
  std::printf("2.2 flume: c_g = %.4f m/s\n", cg);
  CHECK(cg == Approx(0.6555).epsilon(2e-4));
  // Incident only at A1-A2 (0.8 and 1.0468 m): full height at the far gauge, until the face's
  // reflection of the leading edge reaches it.
  const TimeWindow incident = incident_only_window(travel, 0.8, 1.0468);
  CHECK(incident.start == Approx(1.6 + 1.0468 / cg));
  CHECK(incident.end == Approx((7.0 - 1.0468) / cg));
  // The standing wave from the face out to 1.68 m: formed when the reflected full height has come
  // back 1.68 m, until the paddle's answer reaches 1.68 m from the face.
  const TimeWindow standing = standing_wave_window(travel, 0.0, 1.68);
  CHECK(standing.start == Approx(1.6 + (3.5 + 1.68) / cg));
  CHECK(standing.end == Approx((10.5 - 1.68) / cg));
  std::printf("incident only at A: %.3f-%.3f s, standing out to 1.68 m: %.3f-%.3f s\n", incident.start, incident.end,
              standing.start, standing.end);
  // The preset's window lies inside the standing one less a quarter period at each end.
  const TimeWindow margin{standing.start + 0.2, standing.end - 0.2};
  CHECK(margin.contains({10.0, 13.2}));
  CHECK_FALSE(margin.contains({11.6, 15.6}));  // the window used before: across the paddle's answer
  // Whole periods after a margin, the start on the sampling grid.
  const TimeWindow cut = whole_periods(incident, 0.8, 0.2, 0.02);
  CHECK(cut.start == Approx(3.40));  // 3.197 + 0.2 up to the 0.02 s grid
  CHECK(cut.length() == Approx(6 * 0.8));
  CHECK(whole_periods({1.0, 1.5}, 0.8, 0.0).length() == 0.0);  // no whole period fits
  // A reflection that comes back before the full height arrives leaves no incident-only window.
  CHECK(incident_only_window(WaveTrainTravel{0.0, 1.0, cg, 5.0, 0.8}, 0.5, 0.6).length() < 0.0);
  CHECK_THROWS_AS(incident_only_window(WaveTrainTravel{1.0, 1.0, cg, 0.0, 0.8}, 0.5, 0.6), std::invalid_argument);
  CHECK_THROWS_AS(standing_wave_window(WaveTrainTravel{0.0, 1.0, 0.0, 0.0, 0.8}, 0.0, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(whole_periods({0.0, 1.0}, 0.0, 0.0), std::invalid_argument);
}
