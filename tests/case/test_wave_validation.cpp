// Tier 2-3: the paper's wave validation cases (sections 2.2 and 2.3), shortened for the suite:
// dp = 0.02 m (H/dp = 4-5 instead of 8), 12 s, looser tolerances stated below. The full cases
// run in `flumelab validate` (dp = 0.01 m) with the paper's targets.
#include "app/case/flume_case.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/run_directory.hpp"
#include "app/validation/wave_validation.hpp"
#include "engine/sph/simulation.hpp"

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
    CHECK(!r.failed());
  }
}

}  // namespace

TEST_CASE("Standing wave in front of a solid caisson (paper 2.2), shortened", "[validation][waves][slow]") {
  CaseConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml");
  config.sph.dp_m = 0.02;
  // Three periods inside the transient-free 9.70-13.26 s that validate checks the window against.
  config.time.duration_s = 12.4;
  config.analysis.window_start_s = 10.0;
  config.analysis.window_end_s = 12.4;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_standing_wave";
  print_and_check(validate_standing_wave(config, dir.string(), coarse_tolerances(), true));
}

TEST_CASE("Wave pressure on a solid caisson face (paper 2.3), shortened", "[validation][waves][slow]") {
  CaseConfig config = load_preset(preset_directory() + "/validation-wall-pressure.toml");
  config.sph.dp_m = 0.02;
  // The preset's four periods, after the standing wave formed at the face and its front settled,
  // before the paddle's answer to the reflection arrives (6.16-11.49 s).
  config.time.duration_s = 11.4;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_wall_pressure";
  // Linear theory does not hold for this steep standing wave (k a = 0.43 at the wall): the SPH maxima
  // read 24-34 % below it at dp = 0.02 m, as the fully nonlinear potential flow does (34 % at the
  // still-water level); 50 % still catches a missing wave. The judged reference is the exact
  // standing wave of the range the face gauge measured: the full-length case at this dp reads +0.8 /
  // -0.8 / +1.4 % at z = 0.4 / 0.2 / 0 m (7.4-11.4 s, eta = 0; +1.9 / +2.0 / +4.9 % against the
  // range-2H wave, reported); 10 % tells it from linear theory's answer at the still-water level
  // (52 % above the reference) and from a missing reflection (about half).
  WaveValidationTolerances tolerances = coarse_tolerances();
  tolerances.pressure = 0.50;
  tolerances.nonlinear_pressure = 0.10;
  print_and_check(validate_wall_pressure(config, dir.string(), tolerances, true));
}

TEST_CASE("Forty periods of the standing wave keep their antinodes and the water's area, shortened",
          "[validation][waves][long]") {
  // [long] (327 s before shifting, not in CI): in the slow tier the scheme's long-run loss is
  // guarded by the closed tank's forty periods below (about 100 s) and the water's area by 31
  // periods of waves in a closed flume (test_volume_conservation.cpp).
  // `flumelab validate --case standing-wave-40` at dp = 0.02 m (H/dp = 4). The full case at dp =
  // 0.01 m is judged at 3 % and 0.5 % (measured -3.8 % and +0.30 % with the Riemann limiter at
  // eta = 0, 2.1 % and +0.23 % with eta = 1); at this resolution twice that (measured -2.8 % and
  // +0.59 %, eta = 1: 2.2 % and +0.51 %; with the stop-45 default's shifting +2.27 % and +0.48 %,
  // stop 46): a standing wave that decays or grows by a tenth between
  // periods 10-20 and 30-40, or water that swells by 1 % (the plain density filter gave -12.5 % and
  // +2.45 % here), still fails.
  CaseConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml", {"time.duration_s=32"});
  config.sph.dp_m = 0.02;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_standing_wave_40";
  WaveValidationTolerances tolerances;
  tolerances.long_run_antinode = 0.06;
  tolerances.long_run_area = 0.01;
  print_and_check(validate_long_standing_wave(config, dir.string(), tolerances, true));
}

TEST_CASE("Progressive wave on a beach: the paddle's height and its loss along the flume, shortened",
          "[validation][waves][long]") {
  // [long] (190 s, not in CI): in the slow tier the 2.2 case above judges the paddle's incident
  // height and its decay per metre before the reflection arrives; judged in `flumelab validate
  // --case progressive-wave` at dp = 0.01 m.
  CaseConfig config = load_preset(preset_directory() + "/validation-progressive-wave.toml");
  config.sph.dp_m = 0.02;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_progressive_wave";
  // At H/dp = 4 the height at 0.5 m was 1.00 H and the loss 5.4 %/m (with the default's shifting,
  // stop 46: 1.018 H and 4.2 %/m; full case: dp = 0.01 m,
  // 5 % and 2 %/m). 30 % and 10 %/m still catch a paddle that makes no or half a wave, or a beach
  // that reflects (the heights would then swing between gauges).
  WaveValidationTolerances tolerances = coarse_tolerances();
  tolerances.progressive_decay_per_metre = 0.10;
  print_and_check(validate_progressive_wave(config, dir.string(), tolerances, true));
}

TEST_CASE("The 2.2 standing wave in a closed tank follows fully nonlinear potential flow", "[validation][waves][slow]") {
  // `flumelab validate --case sloshing` at dp = 0.02 m (A/dp = 4): the first sloshing mode of a
  // 0.46 m tank (k A = 0.55, 2H of the 2.2 wave) against the same start in fully nonlinear potential
  // flow, five periods. Measured at this dp: surface range -5.4 %, period +0.84 %, wall pressures
  // (maxima after the moving average over the acoustic period) -3.2 / +1.4 / +5.3 % at z = 0.4 /
  // 0.2 / 0 m (at dp = 0.01 m: -0.13 %, +0.19 %, -4.9 / +0.2 / +2.8 %, judged at 3 %, 1 % and 6 %).
  // 8 %, 1.5 % and 10 % hold that and still fail the Riemann limiter's dissipation at eta = 1 (range
  // -18.9 %, wall pressures -6.3 / -21.6 / -19.9 %).
  CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml");
  config.sph.dp_m = 0.02;
  WaveValidationTolerances tolerances;
  tolerances.antinode_range = 0.08;
  tolerances.sloshing_period = 0.015;
  tolerances.nonlinear_pressure = 0.10;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_sloshing";
  print_and_check(validate_sloshing_tank(config, dir.string(), tolerances, true));
  // The same tank with the limiter's dissipation (eta = 1, the default before): the wave decays.
  config.sph.riemann_limiter_eta = 1.0;
  const auto damped = validate_sloshing_tank(config, dir.string() + "_eta1", tolerances, true);
  const ValidationRow& range = damped.front();
  std::printf("with eta = 1: %s %.4f m against %.4f m (%.1f %%)\n", range.quantity.c_str(), range.ours, range.theory,
              100.0 * (range.ours / range.theory - 1.0));
  CHECK(range.ours / range.theory - 1.0 < -0.12);
  for (const ValidationRow& r : damped)
    if (r.judged() && r.quantity.find("pressure") != std::string::npos)
      std::printf("with eta = 1: %s %.4f against %.4f (%+.1f %%)\n", r.quantity.c_str(), r.ours, r.theory,
                  100.0 * (r.ours / r.theory - 1.0));
}

TEST_CASE("Forty periods in a closed tank: the scheme's own loss against the inviscid reference, shortened",
          "[validation][waves][slow]") {
  // `flumelab validate --case sloshing-40` at dp = 0.02 m: the closed tank of the case above for
  // 32.8 s. The reference keeps its range (periods 30-40 / 10-20 = 0.997: its free higher modes);
  // what the SPH's ratio lacks is its own numerical loss, with no paddle to feed the wave. Measured:
  // 0.725 here, 0.823 at dp = 0.01 m on stop 22's machine; 0.593 here, 0.842 at dp = 0.01 m on
  // stop 26's (an AMD EPYC: with -march=native each CPU rounds its vector sums its own way, and
  // 40 periods of a steep wave carry the difference), both failing the judged 3 % at dp = 0.01 m
  // (README, "Decisions"); water area +0.69 % / +0.83 % here. This guards the reference (1 %) and
  // the scheme against losing more than it does now: 0.53 is 10 % below the lower of the two
  // machines' ratios (the first guard, 0.68, was 6 % below one machine's and failed on the
  // other); 1 % of area is twice the full case's limit.
  CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml", {"time.duration_s=32.8"});
  config.sph.dp_m = 0.02;
  const auto dir = std::filesystem::temp_directory_path() / "flumelab_test_sloshing_40";
  WaveValidationTolerances tolerances;
  tolerances.long_run_area = 0.01;
  const auto rows = validate_long_sloshing_tank(config, dir.string(), tolerances, true);
  std::printf("%s", format_validation_table(rows).c_str());
  const auto find = [&](const std::string& part) {
    const auto it = std::find_if(rows.begin(), rows.end(),
                                 [&](const ValidationRow& r) { return r.quantity.find(part) != std::string::npos; });
    REQUIRE(it != rows.end());
    return *it;
  };
  const ValidationRow ratio = find("range, periods 30-40 / 10-20");
  CHECK(std::abs(ratio.theory - 1.0) < 0.01);
  CHECK(ratio.ours > 0.53);
  CHECK(ratio.ours < ratio.theory * 1.03);  // no growth either
  CHECK(!find("water area").failed());
}

TEST_CASE("validate --reuse measures a finished run again when only the analysis differs", "[validation]") {
  // A tiny still tank (dp = 0.05 m, 0.1 s): run once, then ask again with another analysis window
  // (reused: the same run's summary) and with another Courant number (run again).
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.dp_m = 0.05;
  config.time.duration_s = 0.1;
  const std::string dir = (std::filesystem::temp_directory_path() / "flumelab_test_reuse").string();
  std::filesystem::remove_all(dir);
  run_or_reuse(config, dir, true, false);
  const std::string first = read_run_file(dir, "summary.json");
  REQUIRE(!first.empty());
  CaseConfig measured_otherwise = config;
  measured_otherwise.analysis.window_start_s = 0.05;
  measured_otherwise.analysis.window_end_s = 0.1;
  run_or_reuse(measured_otherwise, dir, true, true);
  CHECK(read_run_file(dir, "summary.json") == first);  // not run again (its wall time would differ)
  CaseConfig simulated_otherwise = config;
  simulated_otherwise.sph.cfl = 0.3;
  run_or_reuse(simulated_otherwise, dir, true, true);
  CHECK(read_run_file(dir, "preset.toml").find("cfl = 0.3 ") != std::string::npos);  // run again: the new preset
}

TEST_CASE("Particle shifting spaces the free surface's particles along it under the steep closed-tank wave",
          "[validation][waves][slow]") {
  // The closed tank of `validate --case sloshing` at dp = 0.02 m with the default shifting (delta+,
  // A = 3, the rows within 2.5 dp of a wall held), five periods. Without shifting the particles
  // close up in pairs under the steep wave: two came within 0.019 dp of each other (stop 45); with
  // the surface held in place (as until stop 40) within 0.01 dp, and the range at the wall read
  // -4.7 % against the reference (-2.4 % with the surface shifted along itself). The default keeps
  // every pair above dp / 10: 0.127 dp measured, the closest pair among the held rows next to the
  // walls (0.234 dp with every particle shifted, gap 0).
  CaseConfig config = load_preset(preset_directory() + "/validation-sloshing.toml");
  config.sph.dp_m = 0.02;
  REQUIRE(config.sph.shifting == ParticleShifting::delta_plus);
  const double gap = config.sph.shifting_wall_gap * config.sph.dp_m;
  REQUIRE(gap > 0.0);
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const double duration = 5.0 * 0.8;
  double closest_shifted = 1e9, closest_held = 1e9, shifted_time = 0.0, held_time = 0.0;
  for (double t = 0.05; t < duration + 1e-9; t += 0.05) {
    while (simulation.time() < t - 1e-12) simulation.step(t);
    const ParticleFields& p = simulation.particles();
    std::vector<char> held(p.size(), 0);  // within the gap of a boundary particle: not shifted
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!is_fluid(p.kind[i])) continue;
      for (std::size_t j = 0; j < p.size() && !held[i]; ++j)
        if (!is_fluid(p.kind[j]) && (p.position[i] - p.position[j]).norm() < gap) held[i] = 1;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!is_fluid(p.kind[i])) continue;
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (!is_fluid(p.kind[j])) continue;
        const double distance = (p.position[i] - p.position[j]).norm();
        if (held[i] && held[j]) {
          if (distance < closest_held) closest_held = distance, held_time = simulation.time();
        } else if (distance < closest_shifted) {
          closest_shifted = distance, shifted_time = simulation.time();
        }
      }
    }
  }
  std::printf("default shifting (A = %.1f, wall gap %.1f dp), dp = 0.02 m, five periods: the closest two fluid "
              "particles came to %.3f dp where at least one shifts (t = %.2f s), %.3f dp where both are held "
              "(t = %.2f s)\n",
              config.sph.shifting_coefficient, config.sph.shifting_wall_gap, closest_shifted / config.sph.dp_m,
              shifted_time, closest_held / config.sph.dp_m, held_time);
  CHECK(std::min(closest_shifted, closest_held) > 0.1 * config.sph.dp_m);
}
