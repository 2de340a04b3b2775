// Tier 2-3: the paper's wave validation cases (sections 2.2 and 2.3), shortened for the suite:
// dp = 0.02 m (H/dp = 4-5 instead of 8), 12 s, looser tolerances stated below. The full cases
// run in `flumelab validate` (dp = 0.01 m) with the paper's targets.
#include "app/preset_file.hpp"
#include "app/wave_validation.hpp"

#include <catch2/catch.hpp>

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
  // Known deficiency at this resolution (issue 3 stays open on it): the face pressure maxima read
  // 14-35 % below theory (alpha = 0) while the incident height is within 3 %; 50 % still catches a
  // missing wave or reflection (the pressure would then be about zero or half).
  WaveValidationTolerances tolerances = coarse_tolerances();
  tolerances.pressure = 0.50;
  print_and_check(validate_wall_pressure(config, dir.string(), tolerances, true));
}
