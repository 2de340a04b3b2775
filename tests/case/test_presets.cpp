// Tier 1: presets — shipped files load, mistakes name the file, the key and the allowed range.
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"
#include "app/case/parameters.hpp"
#include "app/case/flume_case.hpp"
#include "app/case/flume_layout.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace flumelab;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_preset(text, "case.toml");
  } catch (const PresetError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Every shipped preset loads and validates", "[presets]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(preset_directory())) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path());
    REQUIRE_NOTHROW(load_preset(entry.path().string()));
    ++count;
  }
  REQUIRE(count >= 2);
}

TEST_CASE("Unknown keys, wrong types and out-of-range values are clear errors", "[presets]") {
  const std::string unknown = error_of("[sph]\ndp = 0.01\n");
  CHECK(unknown.find("case.toml:2") != std::string::npos);
  CHECK(unknown.find("unknown key 'sph.dp'") != std::string::npos);
  CHECK(unknown.find("dp_m") != std::string::npos);  // lists the keys it knows

  const std::string section = error_of("[solver]\nscheme = \"riemann\"\n");
  CHECK(section.find("unknown section 'solver'") != std::string::npos);

  const std::string type = error_of("[sph]\ndp_m = \"small\"\n");
  CHECK(type.find("key 'sph.dp_m' must be a number in [0.0001, 1] m") != std::string::npos);

  const std::string range = error_of("[sph]\ncoefh = 7.0\n");
  CHECK(range.find("case.toml:2: key 'sph.coefh': value 7 is outside the allowed range [1, 2.5]") != std::string::npos);

  const std::string choice = error_of("[sph]\nscheme = \"sph4\"\n");
  CHECK(choice.find("one of \"riemann\", \"delta-sph\"") != std::string::npos);

  const std::string integer = error_of("[sph]\ndensity_filter_interval = 2.5\n");
  CHECK(integer.find("must be an integer") != std::string::npos);

  const std::string depth = error_of("[tank]\nheight_m = 0.3\n[water]\ndepth_m = 0.5\n");
  CHECK(depth.find("key 'water.depth_m'") != std::string::npos);

  const std::string syntax = error_of("[sph\n");
  CHECK(syntax.find("TOML syntax error") != std::string::npos);
}

TEST_CASE("A written preset reads back to the same config, probes and unset keys included", "[presets]") {
  std::vector<CaseConfig> configs;
  for (const auto& entry : std::filesystem::directory_iterator(preset_directory()))
    if (entry.path().extension() == ".toml") configs.push_back(load_preset(entry.path().string()));
  CaseConfig quoted = load_preset(preset_directory() + "/dambreak.toml");
  quoted.case_info.description = "quote \" and backslash \\ survive";
  configs.push_back(quoted);
  CaseConfig front_set = load_preset(preset_directory() + "/double-perforated-caisson.toml");
  front_set.structure.front_chamber_width_m = 0.15;  // B1 set, B2 left unset
  configs.push_back(front_set);
  for (const CaseConfig& config : configs) {
    const CaseConfig back = parse_preset(write_preset(config), "written.toml");
    INFO(config.case_info.name);
    for (const auto& p : parameter_table()) {
      INFO(p.key);
      REQUIRE(p.value_string(back) == p.value_string(config));
    }
    REQUIRE(back.probes.size() == config.probes.size());
    for (std::size_t k = 0; k < config.probes.size(); ++k)
      for (const auto& p : probe_parameter_table()) {
        INFO(config.probes[k].name << "." << p.key);
        if ((p.key == "x_m" && !config.probes[k].at.empty())) continue;  // not read with `at`
        REQUIRE(p.value_string(back.probes[k]) == p.value_string(config.probes[k]));
      }
  }
  // An optional key set and unset again through --set.
  CaseConfig config = front_set;
  apply_overrides(config, {"structure.front_chamber_width_m=unset"}, "--set");
  CHECK(is_automatic(config.structure.front_chamber_width_m));
  CHECK_THROWS_AS(apply_overrides(config, {"sph.dp_m=unset"}, "--set"), PresetError);  // not optional
}

TEST_CASE("Every parameter is declared with a label, a description and a sane range", "[presets]") {
  for (const auto& p : parameter_table()) {
    INFO(p.key);
    REQUIRE(p.key.find('.') != std::string::npos);
    REQUIRE(!p.label.empty());
    REQUIRE(!p.description.empty());
    REQUIRE(find_parameter(p.key) == &p);
    if (p.type == ParameterType::number || p.type == ParameterType::integer) REQUIRE(p.minimum < p.maximum);
    if (p.type == ParameterType::choice) REQUIRE(p.choices.size() >= 2);
  }
}

TEST_CASE("A list of numbers: figure times from a preset, from --set, written back, checked", "[presets]") {
  const CaseConfig config = parse_preset("[time]\nduration_s = 8.0\n[picture]\nfigure_times_s = [6.54, 6.96]\n", "case.toml");
  REQUIRE(config.picture.figure_times_s == std::vector<Real>{6.54, 6.96});
  // The preset as run carries the list and reads back to the same numbers.
  const CaseConfig again = parse_preset(write_preset(config), "preset.toml");
  CHECK(again.picture.figure_times_s == config.picture.figure_times_s);
  CHECK(write_preset(config).find("figure_times_s = [6.54, 6.96]") != std::string::npos);

  CaseConfig overridden = config;
  apply_overrides(overridden, {"picture.figure_times_s=1.2,2.4"}, "--set");
  CHECK(overridden.picture.figure_times_s == std::vector<Real>{1.2, 2.4});
  apply_overrides(overridden, {"picture.figure_times_s=[]"}, "--set");
  CHECK(overridden.picture.figure_times_s.empty());
  try {
    apply_overrides(overridden, {"picture.figure_times_s=1.2,soon"}, "--set");
    FAIL("a list with a word was accepted");
  } catch (const PresetError& e) {
    CHECK(std::string(e.what()).find("--set: key 'picture.figure_times_s': \"1.2,soon\" is not a list of numbers") !=
          std::string::npos);
  }
  CHECK(overridden.picture.figure_times_s.empty());  // unchanged by the refused value

  CHECK(error_of("[picture]\nfigure_times_s = 6.54\n").find("must be an array of numbers, each [0, 1000] s") !=
        std::string::npos);
  CHECK(error_of("[picture]\nfigure_times_s = [1.0, \"late\"]\n").find("key 'picture.figure_times_s'") !=
        std::string::npos);
  CHECK(error_of("[picture]\nfigure_times_s = [1.0, -2.0]\n").find("element -2 is outside the allowed range") !=
        std::string::npos);
}

TEST_CASE("Snapshot interval: a whole multiple of the output interval, figure times on snapshots", "[presets]") {
  const std::string base = "[time]\nduration_s = 8.0\noutput_interval_s = 0.02\n";
  const CaseConfig config = parse_preset(base + "snapshot_interval_s = 0.06\n", "case.toml");
  CHECK(snapshot_stride(config.time) == 3);
  CHECK(snapshot_interval(config.time) == Approx(0.06));
  CHECK(snapshot_stride(parse_preset(base, "case.toml").time) == 1);

  const std::string uneven = error_of(base + "snapshot_interval_s = 0.05\n");
  CHECK(uneven.find("time.snapshot_interval_s") != std::string::npos);
  CHECK(uneven.find("not a whole multiple of time.output_interval_s = 0.02 s") != std::string::npos);

  // 6.54 = 109 x 0.06 and 6.96 = 116 x 0.06 are snapshot times; 6.5 is not (nearest 6.48 or 6.54).
  CHECK_NOTHROW(parse_preset(base + "snapshot_interval_s = 0.06\n[picture]\nfigure_times_s = [6.54, 6.96]\n", "case.toml"));
  const std::string off = error_of(base + "snapshot_interval_s = 0.06\n[picture]\nfigure_times_s = [6.5]\n");
  CHECK(off.find("picture.figure_times_s") != std::string::npos);
  CHECK(off.find("nearest: 6.48 or 6.54 s") != std::string::npos);

  const CaseConfig late = parse_preset(base + "[picture]\nfigure_times_s = [9.0]\n", "case.toml");
  const auto warnings = config_warnings(late);
  CHECK(std::count_if(warnings.begin(), warnings.end(),
                      [](const ConfigProblem& w) { return w.key == "picture.figure_times_s"; }) == 1);
}

TEST_CASE("A run too short for the automatic analysis window is warned about, naming the duration it needs", "[presets]") {
  // The double caisson, T = 1.2 s: the window opens at 2 T + 2 x 5.35 m / c_g + T = 13.65 s.
  CaseConfig config = load_preset(preset_directory() + "/double-perforated-caisson.toml");
  auto duration_warnings = [](const CaseConfig& c) {
    std::vector<std::string> found;
    for (const auto& w : config_warnings(c))
      if (w.key == "time.duration_s") found.push_back(w.message);
    return found;
  };
  CHECK(duration_warnings(config).empty());  // the preset's 18 s hold 3.6 periods of it
  config.time.duration_s = 12.0;
  const auto warnings = duration_warnings(config);
  REQUIRE(warnings.size() == 1);
  INFO(warnings[0]);
  CHECK(warnings[0].find("opens at 13.65 s") != std::string::npos);
  CHECK(warnings[0].find("need at least 18.0 s") != std::string::npos);
  config.analysis.window_start_s = 8.0;  // an explicit window is the user's choice
  CHECK(duration_warnings(config).empty());
}

TEST_CASE("The absorber's calibration window closes before the structure's reflection can return", "[presets]") {
  // The 2.2 flume: face 3.5 m from the paddle, gauge 0.05 m in front of it, T = 0.8 s, group speed
  // 0.655 m/s: the front's reflection is back at the gauge after 2 x 3.45 / 0.655 = 10.5 s; the
  // window runs from the 1.6 s ramp plus a period to two periods before that.
  CaseConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml");
  const double face = flume_layout(config).open_water_end_x;
  const CalibrationWindow window = absorber_calibration_window(config, face);
  const double group_speed = make_linear_wave(0.8, 0.08, 0.4).group_speed;
  std::printf("2.2 flume: calibration window %.3f-%.3f s (face %.3f m, group speed %.4f m/s)\n", window.start_s,
              window.end_s, face, group_speed);
  CHECK(window.start_s == Approx(2.4));
  CHECK(window.end_s == Approx(2.0 * (face - 0.05) / group_speed - 1.6));
  CHECK(window.end_s < 2.0 * (face - 0.05) / group_speed - 1.5);  // well before the reflection
  config.wavemaker.absorption_calibration = AbsorberCalibration::automatic;
  CHECK(calibrates_absorber(config, face));
  config.wavemaker.absorption_calibration = AbsorberCalibration::off;
  CHECK_FALSE(calibrates_absorber(config, face));
  // A ramp of 10 periods leaves no whole period: auto falls back to none, on is refused.
  config.wavemaker.ramp_periods = 10.0;
  config.wavemaker.absorption_calibration = AbsorberCalibration::automatic;
  CHECK_FALSE(calibrates_absorber(config, face));
  config.wavemaker.absorption_calibration = AbsorberCalibration::on;
  const auto problems = validate_config(config);
  CHECK(std::any_of(problems.begin(), problems.end(),
                    [](const ConfigProblem& p) { return p.key == "wavemaker.absorption_calibration"; }));
  // A train shorter than the window ends it where the paddle stops.
  config.wavemaker.ramp_periods = 2.0;
  config.wavemaker.generation_periods = 6.0;
  CHECK(absorber_calibration_window(config, face).end_s == Approx(4.8));
}
