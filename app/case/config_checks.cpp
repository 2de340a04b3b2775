// Whole-config checks: every key against the parameter table, then geometry, waves and probes.
#include "app/case/flume_case.hpp"
#include "app/case/parameters.hpp"
#include "app/case/probe_tables.hpp"
#include "app/case/reflection_report.hpp"

#include "engine/waves/linear_wave_theory.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace flumelab {

double estimated_particles(const CaseConfig& config) {
  const double dp = config.sph.dp_m;
  const double water_width = config.water.column_width_m > 0.0 ? config.water.column_width_m : config.tank.length_m;
  const double fluid = water_width * config.water.depth_m / (dp * dp);
  // Walls and bed a few layers thick, and the structure's walls up to the tank's height.
  const double boundary = 4.0 * (config.tank.length_m + 2.0 * config.tank.height_m) / dp +
                          (config.structure.type != StructureType::none ? 3.0 * 4.0 * config.tank.height_m / dp : 0.0);
  return fluid + boundary;
}

std::vector<ConfigProblem> validate_config(const CaseConfig& config) {
  std::vector<ConfigProblem> problems;
  for (const auto& p : parameter_table()) {
    const std::string message = p.check(config);
    if (!message.empty()) problems.push_back({p.key, message});
  }
  if (!problems.empty()) return problems;

  const Real dp = config.sph.dp_m;
  if (config.water.depth_m > config.tank.height_m)
    problems.push_back({"water.depth_m", "water depth " + format_number(config.water.depth_m) +
                                             " m exceeds the wall height tank.height_m = " +
                                             format_number(config.tank.height_m) + " m"});
  if (config.water.sloshing_mode != std::round(config.water.sloshing_mode))
    problems.push_back({"water.sloshing_mode", "the sloshing mode " + format_number(config.water.sloshing_mode) +
                                                   " is not a whole number; allowed 1, 2, ... 8"});
  if (config.water.column_width_m > config.tank.length_m)
    problems.push_back({"water.column_width_m", "the water column is wider than tank.length_m = " +
                                                    format_number(config.tank.length_m) + " m"});
  if (config.water.depth_m < 4.0 * dp)
    problems.push_back({"sph.dp_m", "dp = " + format_number(dp) + " m leaves fewer than 4 particles over the depth " +
                                        format_number(config.water.depth_m) + " m; allowed dp <= depth/4"});
  const Real width = config.water.column_width_m > 0.0 ? config.water.column_width_m : config.tank.length_m;
  if (width < 4.0 * dp)
    problems.push_back({"sph.dp_m", "dp = " + format_number(dp) + " m leaves fewer than 4 particles across the water; "
                                        "allowed dp <= width/4"});
  if (config.time.output_interval_s > config.time.duration_s && config.time.duration_s > 0.0)
    problems.push_back({"time.output_interval_s", "output interval is longer than time.duration_s"});
  if (config.time.snapshot_interval_s > 0.0) {
    const Real ratio = config.time.snapshot_interval_s / config.time.output_interval_s;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio) || std::round(ratio) < 1.0)
      problems.push_back({"time.snapshot_interval_s",
                          "the snapshot interval " + format_number(config.time.snapshot_interval_s) +
                              " s is not a whole multiple of time.output_interval_s = " +
                              format_number(config.time.output_interval_s) + " s; allowed 0 (every output) or " +
                              format_number(config.time.output_interval_s) + " s times 1, 2, 3 ..."});
  }
  const Real snapshot_every = snapshot_interval(config.time);
  for (const Real t : config.picture.figure_times_s) {
    const Real ratio = t / snapshot_every;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio)) {
      problems.push_back({"picture.figure_times_s",
                          "the figure time " + format_number(t) + " s is not a snapshot time (a multiple of " +
                              format_number(snapshot_every) + " s, from time.snapshot_interval_s or "
                              "time.output_interval_s); nearest: " +
                              format_number(std::round(std::floor(ratio) * snapshot_every * 1e9) / 1e9) + " or " +
                              format_number(std::round(std::ceil(ratio) * snapshot_every * 1e9) / 1e9) + " s"});
      break;
    }
  }
  if (config.damping.start_x_m > 0.0 && config.damping.end_x_m <= config.damping.start_x_m)
    problems.push_back({"damping.end_x_m", "the damping zone must end after damping.start_x_m = " +
                                               format_number(config.damping.start_x_m) + " m"});
  if (config.damping.start_x_m > 0.0 && config.damping.start_x_m >= config.tank.length_m)
    problems.push_back({"damping.start_x_m", "the damping zone starts at " + format_number(config.damping.start_x_m) +
                                                 " m, outside the tank (tank.length_m = " +
                                                 format_number(config.tank.length_m) + " m); allowed 0 (none) or "
                                                 "0 < start < tank.length_m"});
  if (config.damping.start_x_m > 0.0 && config.damping.end_x_m > config.tank.length_m + 1e-9)
    problems.push_back({"damping.end_x_m", "the damping zone ends at " + format_number(config.damping.end_x_m) +
                                               " m, beyond the tank's end wall (tank.length_m = " +
                                               format_number(config.tank.length_m) + " m); allowed up to it"});
  if (config.analysis.window_end_s > 0.0 && config.analysis.window_end_s <= config.analysis.window_start_s)
    problems.push_back({"analysis.window_end_s", "the analysis window ends at " +
                                                     format_number(config.analysis.window_end_s) + " s, not after "
                                                     "its start analysis.window_start_s = " +
                                                     format_number(config.analysis.window_start_s) +
                                                     " s; allowed 0 (end of the run) or a time after the start"});
  const double particles = estimated_particles(config);
  const double gigabytes = particles * estimated_bytes_per_particle / 1e9;
  if (gigabytes > config.case_info.max_memory_gb)
    problems.push_back({"sph.dp_m", "dp = " + format_number(dp) + " m makes about " + format_number(std::round(particles / 1e5) / 10.0) +
                                        " million particles needing about " + format_number(std::round(gigabytes * 10.0) / 10.0) +
                                        " GB, more than case.max_memory_gb = " + format_number(config.case_info.max_memory_gb) +
                                        " GB; use a larger dp_m or raise case.max_memory_gb"});
  if (config.structure.type != StructureType::none && config.structure.width_m >= config.tank.length_m - 4.0 * dp)
    problems.push_back({"structure.width_m",
                        "the caisson leaves no water in front of it; allowed width < tank.length_m - 4 dp"});
  if (!problems.empty()) return problems;

  FlumeLayout layout;
  try {
    layout = flume_layout(config);
  } catch (const GeometryError& e) {
    problems.push_back({e.key(), e.what()});
    return problems;
  }
  const Real water_end = layout.open_water_end_x;
  if (!is_automatic(config.structure.chamber_fill_m)) {
    if (layout.water.size() < 2)
      problems.push_back({"structure.chamber_fill_m", "this structure has no chambers to fill; leave the key unset"});
    else if (config.structure.chamber_fill_m >= config.structure.height_m)
      problems.push_back({"structure.chamber_fill_m", "the chambers' water (" + format_number(config.structure.chamber_fill_m) +
                                                          " m) would overtop the walls (structure.height_m = " +
                                                          format_number(config.structure.height_m) + " m)"});
  }
  if (!layout.walls.empty() && config.water.depth_m >= config.structure.height_m)
    problems.push_back({"water.depth_m", "the still water (" + format_number(config.water.depth_m) +
                                             " m) is above the structure's top (structure.height_m = " +
                                             format_number(config.structure.height_m) + " m)"});
  if (config.water.column_width_m > 0.0 && config.water.column_width_m > water_end)
    problems.push_back({"water.column_width_m", "the water column reaches into the structure (face at x = " +
                                                    format_number(water_end) + " m)"});
  if (config.wavemaker.type == WavemakerType::piston) {
    const Real g = config.physics.gravity_m_s2;
    const LinearWave wave =
        make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m, config.water.depth_m, g);
    const Real miche = miche_breaking_height(config.wavemaker.period_s, config.water.depth_m, g);
    if (config.wavemaker.height_m > miche)
      problems.push_back({"wavemaker.height_m", "H = " + format_number(config.wavemaker.height_m) +
                                                    " m exceeds the Miche breaking limit 0.142 L tanh(kd) = " +
                                                    format_number(miche) + " m for T = " +
                                                    format_number(config.wavemaker.period_s) + " s, d = " +
                                                    format_number(config.water.depth_m) + " m"});
    const Real stroke = piston_stroke(wave);
    if (stroke > 0.1 * water_end)
      problems.push_back({"wavemaker.height_m", "the piston stroke S = " + format_number(stroke) +
                                                    " m (Biesel) is more than a tenth of the water length " +
                                                    format_number(water_end) + " m; allowed S <= " +
                                                    format_number(0.1 * water_end) +
                                                    " m (lower H or T, or lengthen the flume)"});
    if (config.wavemaker.absorption_calibration == AbsorberCalibration::on) {
      const std::string key = "wavemaker.absorption_calibration";
      if (!config.wavemaker.absorption)
        problems.push_back({key, "calibrates the absorber, and wavemaker.absorption is off; allowed: off or auto"});
      else if (config.wavemaker.absorption_filter != AbsorptionFilter::first_harmonic)
        problems.push_back({key, "needs wavemaker.absorption_filter = \"first-harmonic\" (the transfer is measured "
                                 "at the design frequency); allowed: off or auto with \"broadband\""});
      const CalibrationWindow window = absorber_calibration_window(config, water_end);
      const Real start = window.start_s, end = window.end_s;
      if (!window.usable(wave.period))
        problems.push_back({key, "no whole period between the start ramp's end plus a period (" +
                                     format_number(std::round(start * 100.0) / 100.0) +
                                     " s) and two periods before the reflection returns (" +
                                     format_number(std::round(end * 100.0) / 100.0) +
                                     " s): the structure is too close to the paddle for T = " +
                                     format_number(wave.period) +
                                     " s; allowed: off or auto, or a shorter ramp or a longer flume"});
    }
  }

  // Probes: names unique, placed where they can measure.
  for (std::size_t k = 0; k < config.probes.size(); ++k) {
    const ProbeSpec& probe = config.probes[k];
    const std::string key = "probe[" + std::to_string(k + 1) + "] '" + probe.name + "'";
    if (probe.name.empty()) problems.push_back({key, "every probe needs a name"});
    const bool safe = probe.name.size() <= 64 && std::all_of(probe.name.begin(), probe.name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    });
    if (!probe.name.empty() && !safe)
      problems.push_back({key + ".name", "a probe name is used in CSV headers, HDF5 column names and file names: "
                                         "allowed letters, digits, '_', '-' and '.', at most 64 characters"});
    for (std::size_t q = 0; q < k; ++q)
      if (config.probes[q].name == probe.name) problems.push_back({key + ".name", "probe names must be unique"});
    std::string problem;
    probe_x(probe, layout, &problem);
    if (!problem.empty()) {
      problems.push_back({key + (probe.at.empty() ? ".x_m" : ".at"), problem});
      continue;
    }
    if (probe.kind == ProbeKind::pressure) {
      const Face* face = layout.face_at(probe_x(probe, layout, &problem), 0.5 * dp);
      if (face && probe.z_m > face->z_top)
        problems.push_back({key + ".z_m", "z = " + format_number(probe.z_m) + " m is above the top of " + face->name +
                                              " (" + format_number(face->z_top) + " m)"});
    }
    if (probe.kind == ProbeKind::wave_gauge_line && !probe.at.empty())
      problems.push_back({key + ".at", "a wave-gauge line runs from x_m to x_end_m; it takes no `at`"});
    if (probe.kind == ProbeKind::velocity_point && probe.z_m > config.water.depth_m)
      problems.push_back({key + ".z_m", "the velocity point is above still water (" +
                                            format_number(config.water.depth_m) + " m)"});
  }
  const std::pair<const char*, const std::string*> gauges[] = {{"analysis.gauge_1", &config.analysis.gauge_1},
                                                                 {"analysis.gauge_2", &config.analysis.gauge_2},
                                                                 {"analysis.gauge_3", &config.analysis.gauge_3}};
  for (const auto& [key, gauge] : gauges) {
    if (gauge->empty()) continue;
    bool found = false;
    for (const auto& probe : config.probes) found = found || (probe.name == *gauge && probe.kind == ProbeKind::wave_gauge);
    if (!found) problems.push_back({key, "gauge '" + *gauge + "' is not a wave-gauge probe of this preset"});
  }
  return problems;
}

std::vector<ConfigProblem> config_warnings(const CaseConfig& config) {
  std::vector<ConfigProblem> warnings;
  if (config.wavemaker.type == WavemakerType::piston && config.wavemaker.height_m / config.sph.dp_m < 8.0)
    warnings.push_back({"sph.dp_m", "H/dp = " + format_number(config.wavemaker.height_m / config.sph.dp_m) +
                                        " is below 8: the wave height is resolved by too few particles and will "
                                        "decay faster (use dp <= H/8 = " +
                                        format_number(config.wavemaker.height_m / 8.0) + " m)"});
  if (config.wavemaker.type == WavemakerType::piston && !config.analysis.gauge_1.empty() &&
      !config.analysis.gauge_2.empty() && !(config.analysis.window_start_s > 0.0)) {
    try {
      const Real start = automatic_window_start(config);
      const Real period = config.wavemaker.period_s;
      if (config.time.duration_s < start + 2.0 * period - 1e-9)
        warnings.push_back({"time.duration_s",
                            "the reflection analysis's automatic window opens at " + format_number(std::round(start * 100) / 100) +
                                " s (the ramp, the reflected wave's way back to the paddle, one period) and the run ends at " +
                                format_number(config.time.duration_s) + " s: K_r and the pressure extremes need at least " +
                                format_number(std::ceil(start + 3.0 * period)) +
                                " s (time.duration_s), or an earlier analysis.window_start_s"});
    } catch (const std::exception&) {
      // no linear wave or no layout: validate_config reports it
    }
  }
  for (const Real t : config.picture.figure_times_s)
    if (t > config.time.duration_s * (1.0 + 1e-9)) {
      warnings.push_back({"picture.figure_times_s", "the figure time " + format_number(t) +
                                                        " s lies past time.duration_s = " +
                                                        format_number(config.time.duration_s) +
                                                        " s: its pictures and charts will be missing"});
      break;
    }
  return warnings;
}

}  // namespace flumelab
