// Reflection analysis of a finished run from its probe series (Goda & Suzuki 1976, Mansard & Funke 1980).
#include "app/case/run_file.hpp"
#include "app/case/reflection_report.hpp"

#include "app/case/flume_case.hpp"
#include "app/case/flume_layout.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/probe_tables.hpp"
#include "app/case/run_directory.hpp"

#include "engine/analysis/record_statistics.hpp"
#include "engine/waves/linear_wave_theory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

namespace flumelab {

double automatic_window_start(const CaseConfig& c) {
  const LinearWave wave = make_linear_wave(c.wavemaker.period_s, c.wavemaker.height_m, c.water.depth_m,
                                           c.physics.gravity_m_s2);
  const double face = flume_layout(c).open_water_end_x;
  return c.wavemaker.ramp_periods * wave.period + 2.0 * face / wave.group_speed + wave.period;
}

namespace {

// The paddle's own estimate of the returning wave (wavemaker.csv: the first harmonic of the part of
// the reflected-wave estimate it absorbs) as a height in each window; NaN where the file, the
// column or a finite estimate over the whole window is missing.
std::vector<double> paddle_reflected_heights(const std::string& run_directory, const std::vector<ReflectionResult>& windows,
                                             double period) {
  std::vector<double> heights(windows.size(), std::nan(""));
  if (!has_run_probes(run_directory, "wavemaker")) return heights;
  const ProbeSeries paddle = read_run_probes(run_directory, "wavemaker");
  const std::vector<double>* absorbed = paddle.column("reflected_absorbed_m");
  const std::vector<double>& time = paddle.columns.at(0);
  if (!absorbed || time.size() < 3 || absorbed->size() != time.size()) return heights;
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  for (std::size_t k = 0; k < windows.size(); ++k) {
    try {
      const TrimmedWindow trimmed = trim_to_whole_periods(absorbed->size(), dt, time.front(), period,
                                                          windows[k].window.start, windows[k].window.end + dt);
      heights[k] = 2.0 * harmonic_component(*absorbed, dt, time.front(), period, 1, trimmed).amplitude;
    } catch (const std::invalid_argument&) {
      // the paddle's record does not cover this window, or has no estimate in all of it yet
    }
  }
  return heights;
}

// summary.json's "paddle_transfer": {"amplitude": A, "phase_deg": P}; false where the run has none
// (an uncalibrated absorber, or a run still going).
bool read_paddle_transfer(const std::string& run_directory, double& amplitude, double& phase_deg) {
  if (!std::filesystem::is_regular_file(run_directory + "/summary.json")) return false;
  const std::string summary = read_run_file(run_directory, "summary.json");
  std::smatch match;
  const std::regex pattern(
      "\"paddle_transfer\": *\\{\"amplitude\": *([-+0-9.eE]+), *\"phase_deg\": *([-+0-9.eE]+)\\}");
  if (!std::regex_search(summary, match, pattern)) return false;
  amplitude = std::stod(match[1]);
  phase_deg = std::stod(match[2]);
  return true;
}

}  // namespace

ReflectionReport separate_gauge_series(const ProbeSeries& series, const CaseConfig& config,
                                       const std::vector<std::string>& gauges, double window_start, double window_end,
                                       const std::string& source) {
  if (config.wavemaker.type != WavemakerType::piston)
    throw std::runtime_error("the run has no wavemaker: reflection analysis needs wavemaker.period_s");
  const FlumeLayout layout = flume_layout(config);
  ReflectionReport report;
  std::vector<GaugeRecord> records;
  for (const auto& name : gauges) {
    const std::vector<double>* column = series.column(name + "_eta_m");
    double x = std::nan("");
    std::string problem;
    for (const auto& probe : config.probes)
      if (probe.name == name) x = probe_x(probe, layout, &problem);
    if (!column || !std::isfinite(x))
      throw std::runtime_error("gauge '" + name + "' is not in " + source);
    GaugeRecord record{x, *column};
    for (double& v : record.elevation)
      if (!std::isfinite(v)) v = 0.0;  // a dry instant counts as still water
    records.push_back(record);
    report.gauges.push_back(name);
    report.gauge_x.push_back(x);
  }
  if (series.columns.empty() || series.columns[0].size() < 3)
    throw std::runtime_error(source + ": the probe series is too short");
  const std::vector<double>& time = series.columns.at(0);
  ReflectionSettings settings;
  settings.period = config.wavemaker.period_s;
  settings.depth = config.water.depth_m;
  settings.gravity = config.physics.gravity_m_s2;
  settings.sampling_interval = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  settings.record_start_time = time.front();
  settings.window_start = window_start > 0.0 ? window_start : automatic_window_start(config);
  settings.window_end = window_end > 0.0 ? std::min(window_end, time.back()) : time.back();
  settings.reference_position = layout.open_water_end_x;
  report.window_start = settings.window_start;
  report.window_end = settings.window_end;
  if (settings.window_end - settings.window_start < 2.0 * settings.period - 1e-9)
    throw std::runtime_error(
        "the analysis window " + format_number(std::round(settings.window_start * 100.0) / 100.0) + " - " +
        format_number(std::round(settings.window_end * 100.0) / 100.0) +
        " s holds less than two periods (2 T = " + format_number(2.0 * settings.period) + " s)" +
        (window_start > 0.0 ? std::string()
                            : std::string(": the automatic window opens after the ramp, the reflected wave's way back "
                                          "to the paddle and one period; run until at least ") +
                                  format_number(std::ceil(settings.window_start + 3.0 * settings.period)) +
                                  " s (time.duration_s) or set analysis.window_start_s"));
  if (records.size() >= 2) {
    report.two_gauge = goda_suzuki_two_gauge(records[0], records[1], settings);
    report.has_two_gauge = true;
  }
  if (records.size() >= 3) {
    report.three_gauge = mansard_funke_three_gauge(records[0], records[1], records[2], settings);
    report.has_three_gauge = true;
  }
  report.settings = settings;
  report.records = records;
  return report;
}

ReflectionReport analyze_reflection(const std::string& run_directory, const CaseConfig& config,
                                    const std::vector<std::string>& gauges, double window_start, double window_end,
                                    int periods_per_window) {
  const ProbeSeries series = read_run_probes(run_directory, "wave_gauges");
  ReflectionReport report = separate_gauge_series(series, config, gauges, window_start, window_end,
                                                  run_directory + "/probes/wave_gauges.csv");
  const FlumeLayout layout = flume_layout(config);
  const std::vector<GaugeRecord>& records = report.records;
  const ReflectionSettings& settings = report.settings;
  const std::vector<double>& time = series.columns.at(0);
  // The pressure probes on the faces, and the model at their heights.
  std::vector<const ProbeSpec*> on_faces;
  std::vector<std::string> face_names;
  std::vector<double> heights;
  for (const ProbeSpec& probe : config.probes) {
    if (probe.kind != ProbeKind::pressure) continue;
    std::string problem;
    const Face* face = layout.face_at(probe_x(probe, layout, &problem), 0.51 * layout.lattice.dp);
    if (!face) continue;
    on_faces.push_back(&probe);
    face_names.push_back(face->name);
    heights.push_back(probe.z_m);
  }
  report.design_model =
      case_design_model(config, report.has_two_gauge ? report.two_gauge.incident_height : std::nan(""), heights);
  if (!on_faces.empty() && report.has_two_gauge) {
    const ProbeSeries pressure = read_run_probes(run_directory, "pressure");
    for (std::size_t k = 0; k < on_faces.size(); ++k) {
      const std::vector<double>* values = pressure.column(on_faces[k]->name + "_p_Pa");
      if (!values) continue;
      std::vector<double> wave = *values;
      const double still = still_water_pressure(config, on_faces[k]->z_m);
      for (double& p : wave) p -= still;
      const std::vector<double> averaged = phase_averaged_record(pressure.columns.at(0), wave, settings.period,
                                                                 report.two_gauge.window.start, report.two_gauge.window.end);
      if (averaged.empty()) continue;
      WallPressureRow row;
      row.probe = on_faces[k]->name;
      row.face = face_names[k];
      row.z = on_faces[k]->z_m;
      row.maximum = *std::max_element(averaged.begin(), averaged.end());
      row.minimum = *std::min_element(averaged.begin(), averaged.end());
      row.harmonics = acoustic_free_harmonics(config.sound_speed(), config.water.depth_m, settings.period);
      const double start = report.two_gauge.window.start, end = report.two_gauge.window.end;
      row.series_maximum = harmonic_series_maximum(pressure.columns.at(0), wave, settings.period, start, end, row.harmonics);
      for (double& p : wave) p = -p;
      row.series_minimum = -harmonic_series_maximum(pressure.columns.at(0), wave, settings.period, start, end, row.harmonics);
      row.model_amplitude = design_model_pressure(report.design_model, row.face, row.z);
      report.wall_pressures.push_back(row);
    }
  }
  read_paddle_transfer(run_directory, report.paddle_transfer_amplitude, report.paddle_transfer_phase_deg);
  if (periods_per_window > 0) {
    if (records.size() < 2) throw std::runtime_error("the time-resolved separation needs two wave gauges");
    report.periods_per_window = periods_per_window;
    ReflectionSettings whole = settings;
    whole.window_start = whole.window_end = time.front();  // the whole record
    report.windows = goda_suzuki_in_windows(records[0], records[1], whole, periods_per_window);
    if (config.wavemaker.absorption)
      report.absorber_reflected_height = paddle_reflected_heights(run_directory,
                                                                  report.windows, settings.period);
    else
      report.absorber_reflected_height.assign(report.windows.size(), std::nan(""));
  }
  return report;
}

std::vector<std::string> analysis_gauges(const CaseConfig& config) {
  std::vector<std::string> gauges;
  for (const auto* g : {&config.analysis.gauge_1, &config.analysis.gauge_2, &config.analysis.gauge_3})
    if (!g->empty()) gauges.push_back(*g);
  return gauges;
}

ReflectionReport analyze_run(const std::string& run_directory, int periods_per_window) {
  const CaseConfig config = load_preset(run_directory + "/preset.toml");
  const std::vector<std::string> gauges = analysis_gauges(config);
  if (gauges.size() < 2)
    throw PresetError(run_directory + "/preset.toml: keys 'analysis.gauge_1' and 'analysis.gauge_2' must name two "
                                      "wave gauges for the reflection analysis");
  return analyze_reflection(run_directory, config, gauges, config.analysis.window_start_s,
                            config.analysis.window_end_s, periods_per_window);
}

namespace {

void describe(std::ostringstream& out, const char* method, const ReflectionResult& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%-26s H_I = %.4f m  H_R = %.4f m  K_r = %.3f  (window %.2f-%.2f s, %d periods)\n",
                method, r.incident_height, r.reflected_height, r.reflection_coefficient, r.window.start, r.window.end,
                r.window.period_count);
  out << line;
  for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
}

void json_result(std::ostringstream& out, const ReflectionResult& r) {
  out << "{\"H_I\": " << r.incident_height << ", \"H_R\": " << r.reflected_height
      << ", \"K_r\": " << r.reflection_coefficient << ", \"reflection_phase\": " << r.reflection_phase
      << ", \"window_start\": " << r.window.start << ", \"window_end\": " << r.window.end
      << ", \"periods\": " << r.window.period_count << ", \"warnings\": [";
  for (std::size_t k = 0; k < r.warnings.size(); ++k) {
    std::string w;
    for (char c : r.warnings[k]) w += (c == '"' ? '\'' : c);
    out << (k ? ", " : "") << "\"" << w << "\"";
  }
  out << "]}";
}

}  // namespace

std::string format_reflection_report(const ReflectionReport& report) {
  std::ostringstream out;
  out.precision(4);
  out << "gauges:";
  for (std::size_t k = 0; k < report.gauges.size(); ++k)
    out << " " << report.gauges[k] << " (x = " << report.gauge_x[k] << " m)";
  out << "\nrequested window: " << report.window_start << " - " << report.window_end << " s\n";
  if (report.has_two_gauge) describe(out, "Goda & Suzuki (2 gauges)", report.two_gauge);
  if (report.has_three_gauge) describe(out, "Mansard & Funke (3 gauges)", report.three_gauge);
  out << format_design_model(report.design_model);
  if (std::isfinite(report.paddle_transfer_amplitude)) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "paddle transfer (absorber calibration): %.4f of the target wave at the gauge, %.2f deg late\n",
                  report.paddle_transfer_amplitude, report.paddle_transfer_phase_deg);
    out << line;
  }
  if (!report.wall_pressures.empty()) {
    char line[200];
    std::snprintf(line, sizeof line, "wave pressure on the faces over %.2f-%.2f s (phase-averaged, less the still water's):\n",
                  report.two_gauge.window.start, report.two_gauge.window.end);
    out << line;
    std::snprintf(line, sizeof line, "  %-18s %-22s %7s %10s %10s %18s %14s\n", "probe", "face", "z (m)", "max (Pa)",
                  "min (Pa)", "series max / min", "model amp (Pa)");
    out << line;
    for (const WallPressureRow& r : report.wall_pressures) {
      char model[32], series[40];
      if (std::isfinite(r.model_amplitude)) std::snprintf(model, sizeof model, "%.0f", r.model_amplitude);
      else std::snprintf(model, sizeof model, "-");
      std::snprintf(series, sizeof series, "%.0f / %.0f", r.series_maximum, r.series_minimum);
      std::snprintf(line, sizeof line, "  %-18s %-22s %7.3f %10.0f %10.0f %18s %14s\n", r.probe.c_str(), r.face.c_str(),
                    r.z, r.maximum, r.minimum, series, model);
      out << line;
    }
    std::snprintf(line, sizeof line, "  (series: the phase-averaged record's first %d harmonics, below the water column's "
                  "acoustic modes; sweeps report these as p_swl)\n", report.wall_pressures.front().harmonics);
    out << line;
  }
  if (report.periods_per_window > 0) {
    out << "\nGoda & Suzuki (" << report.gauges[0] << ", " << report.gauges[1] << ") in windows of "
        << report.periods_per_window << " periods; the paddle's estimate of the returning wave's height beside it:\n";
    char line[200];
    std::snprintf(line, sizeof line, "  %-15s %10s %10s %7s %12s\n", "window (s)", "H_I (m)", "H_R (m)", "K_r",
                  "paddle H_R (m)");
    out << line;
    for (std::size_t k = 0; k < report.windows.size(); ++k) {
      const ReflectionResult& w = report.windows[k];
      char span[32], estimate[32];
      std::snprintf(span, sizeof span, "%.2f-%.2f", w.window.start, w.window.end);
      const double a = report.absorber_reflected_height[k];
      if (std::isfinite(a)) std::snprintf(estimate, sizeof estimate, "%.4f", a);
      else std::snprintf(estimate, sizeof estimate, "-");
      std::snprintf(line, sizeof line, "  %-15s %10.4f %10.4f %7.3f %12s\n", span, w.incident_height,
                    w.reflected_height, w.reflection_coefficient, estimate);
      out << line;
    }
  }
  return out.str();
}

std::string format_reflection_json(const ReflectionReport& report) {
  std::ostringstream out;
  out.precision(8);
  out << "{\"gauges\": [";
  for (std::size_t k = 0; k < report.gauges.size(); ++k)
    out << (k ? ", " : "") << "{\"name\": \"" << report.gauges[k] << "\", \"x\": " << report.gauge_x[k] << "}";
  out << "], \"window_start\": " << report.window_start << ", \"window_end\": " << report.window_end;
  if (report.has_two_gauge) {
    out << ", \"goda_suzuki\": ";
    json_result(out, report.two_gauge);
  }
  if (report.has_three_gauge) {
    out << ", \"mansard_funke\": ";
    json_result(out, report.three_gauge);
  }
  out << ", \"design_model\": " << design_model_json(report.design_model) << ", \"wall_pressure\": [";
  for (std::size_t k = 0; k < report.wall_pressures.size(); ++k) {
    const WallPressureRow& r = report.wall_pressures[k];
    out << (k ? ", " : "") << "{\"probe\": \"" << r.probe << "\", \"face\": \"" << r.face << "\", \"z_m\": " << r.z
        << ", \"max_Pa\": " << r.maximum << ", \"min_Pa\": " << r.minimum << ", \"series_max_Pa\": " << r.series_maximum
        << ", \"series_min_Pa\": " << r.series_minimum << ", \"harmonics\": " << r.harmonics << ", \"model_amplitude_Pa\": ";
    if (std::isfinite(r.model_amplitude)) out << r.model_amplitude;
    else out << "null";
    out << "}";
  }
  out << "], \"paddle_transfer\": ";
  if (std::isfinite(report.paddle_transfer_amplitude))
    out << "{\"amplitude\": " << report.paddle_transfer_amplitude << ", \"phase_deg\": " << report.paddle_transfer_phase_deg
        << "}";
  else
    out << "null";
  if (report.periods_per_window > 0) {
    out << ", \"periods_per_window\": " << report.periods_per_window << ", \"windows\": [";
    for (std::size_t k = 0; k < report.windows.size(); ++k) {
      const ReflectionResult& w = report.windows[k];
      const double a = report.absorber_reflected_height[k];
      out << (k ? ", " : "") << "{\"window_start\": " << w.window.start << ", \"window_end\": " << w.window.end
          << ", \"H_I\": " << w.incident_height << ", \"H_R\": " << w.reflected_height
          << ", \"K_r\": " << w.reflection_coefficient << ", \"paddle_H_R\": ";
      if (std::isfinite(a)) out << a;
      else out << "null";
      out << "}";
    }
    out << "]";
  }
  out << "}\n";
  return out.str();
}

}  // namespace flumelab
