// `flumelab plot RUN_DIR`: RUN_DIR/plots/ with a chart per probe (wave gauges: elevation; pressure
// probes: pressure in kPa) and the linear standing-wave theory where the run's preset has a piston
// wavemaker and a solid caisson; pressure charts also get the fully nonlinear maximum.
#include "app/commands/commands.hpp"
#include "app/case/run_file.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/reflection_report.hpp"

#include "app/case/flume_case.hpp"
#include "app/case/probe_tables.hpp"
#include "engine/waves/linear_wave_theory.hpp"
#include "engine/waves/nonlinear_standing_wave.hpp"

#include "render/chart_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace flumelab {

namespace fs = std::filesystem;

namespace {

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// A probe name as part of a file name: letters, digits, '.', '-' and '_' kept, others '_'.
std::string file_safe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return out;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const ProbeSpec* find_probe(const std::optional<CaseConfig>& config, const std::string& name, ProbeKind kind) {
  if (!config) return nullptr;
  for (const ProbeSpec& p : config->probes)
    if (p.name == name && p.kind == kind) return &p;
  return nullptr;
}

// The run's standing wave in front of its caisson, if the preset has one.
std::optional<LinearWave> standing_wave(const std::optional<CaseConfig>& config) {
  if (!config || config->wavemaker.type == WavemakerType::none || !flume_layout(*config).fully_reflecting)
    return std::nullopt;
  try {
    return make_linear_wave(config->wavemaker.period_s, config->wavemaker.height_m, config->water.depth_m,
                            config->physics.gravity_m_s2);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// The finite samples of a column against time (dry gauges and dry pressure points give NaN).
ChartSeries measured(const std::string& name, const std::vector<double>& time, const std::vector<double>& values,
                     double scale) {
  ChartSeries s;
  s.name = name;
  for (std::size_t k = 0; k < time.size() && k < values.size(); ++k) {
    if (!std::isfinite(time[k]) || !std::isfinite(values[k])) continue;
    s.x.push_back(time[k]);
    s.y.push_back(values[k] * scale);
  }
  return s;
}

ChartSeries constant(const std::string& name, const std::vector<double>& time, double value, std::size_t colour) {
  ChartSeries s;
  s.name = name;
  s.x = {time.empty() ? 0.0 : time.front(), time.empty() ? 1.0 : time.back()};
  s.y = {value, value};
  s.style = SeriesStyle::dashed_line;
  s.colour = chart_palette_colour(colour);
  return s;
}

// The fully nonlinear maximum wave pressure (engine/nonlinear_standing_wave), (height above the bed,
// Pa), at the given heights for the standing wave of range 2H and period T; empty with a warning when
// the tank cannot be tuned to that wave (too steep: it breaks).
std::vector<std::pair<double, double>> nonlinear_maxima(const CaseConfig& config, const LinearWave& wave,
                                                        const std::vector<double>& heights) {
  if (heights.empty()) return {};
  try {
    const std::vector<double> maxima =
        nonlinear_standing_wave_wall_pressure(wave, heights, config.physics.rest_density_kg_m3).maximum_wave_pressure;
    std::vector<std::pair<double, double>> out;
    for (std::size_t m = 0; m < heights.size(); ++m) out.emplace_back(heights[m], maxima[m]);
    return out;
  } catch (const std::exception& e) {
    std::cerr << "flumelab plot: warning: no fully nonlinear pressure drawn: " << e.what() << "\n";
    return {};
  }
}

// The value listed for height z, if any.
std::optional<double> at_height(const std::vector<std::pair<double, double>>& values, double z) {
  for (const auto& [height, value] : values)
    if (std::abs(height - z) < 1e-9) return value;
  return std::nullopt;
}

std::string case_prefix(const std::optional<CaseConfig>& config) {
  return config ? config->case_info.name + ": " : std::string();
}

}  // namespace

int plot_command(const PlotOptions& options) {
  const fs::path run_directory(options.run_directory);
  if (!fs::is_directory(run_directory)) {
    std::cerr << "flumelab plot: bad input: " << options.run_directory << " is not a run directory\n";
    return 2;
  }
  const std::string run_text = run_directory.string();
  const bool has_gauges = has_run_probes(run_text, "wave_gauges"), has_pressure = has_run_probes(run_text, "pressure");
  if (!has_gauges && !has_pressure) {
    std::cerr << "flumelab plot: bad input: no wave-gauge or pressure series in " << run_text
              << " (run.h5 /probes, or probes/wave_gauges.csv, pressure.csv): the preset declares no wave gauge or "
                 "pressure probe\n";
    return 2;
  }
  std::optional<CaseConfig> config;
  const fs::path preset = run_directory / "preset.toml";
  if (fs::is_regular_file(preset)) {
    try {
      config = load_preset(preset.string());
    } catch (const std::exception& e) {
      std::cerr << "flumelab plot: warning: " << preset.string() << " not read, no theory drawn: " << e.what() << "\n";
    }
  }
  const std::optional<LinearWave> wave = standing_wave(config);
  const fs::path plots = run_directory / "plots";
  ChartOptions chart;
  chart.width = options.width;
  chart.height = options.height;
  chart.x_title = "t (s)";
  int written = 0;
  try {
    fs::create_directories(plots);
    if (has_gauges) {
      const ProbeSeries gauges = read_run_probes(run_text, "wave_gauges");
      const std::vector<double>& time = gauges.columns.at(0);
      // A wave-gauge line: one chart of its envelope (the highest and lowest surface at each gauge
      // over the last five periods, or the analysis window) against x, instead of a chart per gauge.
      std::set<std::string> line_columns;
      if (config)
        for (const ProbeSpec& probe : config->probes) {
          if (probe.kind != ProbeKind::wave_gauge_line) continue;
          const double period = config->wavemaker.period_s;
          const double end = config->analysis.window_end_s > 0.0 ? config->analysis.window_end_s : time.back();
          const double start = config->analysis.window_start_s > 0.0 ? config->analysis.window_start_s
                                                                      : std::max(time.front(), end - 5.0 * period);
          ChartSeries highest, lowest;
          highest.name = "SPH highest";
          lowest.name = "SPH lowest";
          lowest.colour = chart_palette_colour(0);
          ChartSeries theory_high{"theory +H|cos ks|", {}, {}, SeriesStyle::dashed_line, chart_palette_colour(1)};
          ChartSeries theory_low{"theory -H|cos ks|", {}, {}, SeriesStyle::dashed_line, chart_palette_colour(1)};
          const double face = flume_layout(*config).open_water_end_x;
          for (const double x : wave_gauge_line_positions(probe)) {
            const std::string name = wave_gauge_line_column(probe, x);
            line_columns.insert(name);
            const std::vector<double>* eta = gauges.column(name);
            if (!eta) continue;
            double hi = -1e300, lo = 1e300;
            for (std::size_t k = 0; k < time.size(); ++k)
              if (time[k] >= start - 1e-9 && time[k] <= end + 1e-9 && std::isfinite((*eta)[k])) {
                hi = std::max(hi, (*eta)[k]);
                lo = std::min(lo, (*eta)[k]);
              }
            if (hi < lo) continue;
            highest.x.push_back(x);
            highest.y.push_back(hi);
            lowest.x.push_back(x);
            lowest.y.push_back(lo);
            if (wave) {
              const double amplitude = standing_wave_elevation_amplitude(*wave, face - x);
              theory_high.x.push_back(x);
              theory_high.y.push_back(amplitude);
              theory_low.x.push_back(x);
              theory_low.y.push_back(-amplitude);
            }
          }
          std::vector<ChartSeries> series = {highest, lowest};
          if (wave) series.insert(series.end(), {theory_high, theory_low});
          ChartOptions envelope = chart;
          envelope.x_title = "x (m)";
          envelope.y_title = "eta (m)";
          envelope.title = case_prefix(config) + "envelope along gauge line " + probe.name + ", t = " +
                           format_value(start) + "-" + format_value(end) + " s";
          const fs::path path = plots / ("wave_gauge_line_" + file_safe(probe.name) + ".png");
          write_chart_png(series, envelope, path.string());
          if (!options.quiet) std::printf("%s\n", path.string().c_str());
          ++written;
        }
      for (std::size_t k = 1; k < gauges.names.size(); ++k) {
        const std::string& column = gauges.names[k];
        if (line_columns.count(column)) continue;
        const std::string name = ends_with(column, "_eta_m") ? column.substr(0, column.size() - 6) : column;
        std::vector<ChartSeries> series = {measured("SPH", time, gauges.columns[k], 1.0)};
        chart.title = case_prefix(config) + "wave gauge " + name;
        chart.y_title = "eta (m)";
        if (const ProbeSpec* probe = find_probe(config, name, ProbeKind::wave_gauge)) {
          const FlumeLayout layout = flume_layout(*config);
          std::string problem;
          const double x = probe_x(*probe, layout, &problem);
          const double s = layout.open_water_end_x - x;
          chart.title += ", x = " + format_value(x) + " m";
          if (wave) {
            // eta = H cos(k s) cos(w t + phase): the phase is not known, the envelope is.
            const double amplitude = standing_wave_elevation_amplitude(*wave, s);
            chart.title += " (s = " + format_value(s) + " m from the caisson face)";
            series.push_back(constant("theory +H|cos ks| = " + format_value(amplitude) + " m", time, amplitude, 1));
            series.push_back(constant("theory -H|cos ks|", time, -amplitude, 1));
          }
        }
        const fs::path path = plots / ("wave_gauge_" + file_safe(name) + ".png");
        write_chart_png(series, chart, path.string());
        if (!options.quiet) std::printf("%s\n", path.string().c_str());
        ++written;
      }
    }
    if (has_pressure) {
      const ProbeSeries pressure = read_run_probes(run_text, "pressure");
      const std::vector<double>& time = pressure.columns.at(0);
      auto probe_name = [](const std::string& column) {
        return ends_with(column, "_p_Pa") ? column.substr(0, column.size() - 5) : column;
      };
      // The fully nonlinear maxima: those the caller has, and one tuned tank (about 40 s) for the
      // heights it lacks.
      std::vector<std::pair<double, double>> nonlinear = options.nonlinear_wall_pressure;
      std::vector<double> missing;
      for (std::size_t k = 1; k < pressure.names.size(); ++k) {
        const ProbeSpec* probe = find_probe(config, probe_name(pressure.names[k]), ProbeKind::pressure);
        if (wave && probe && probe->z_m >= 0.0 && !at_height(nonlinear, probe->z_m)) missing.push_back(probe->z_m);
      }
      if (!missing.empty()) {
        if (!options.quiet)
          std::fprintf(stderr, "flumelab plot: the fully nonlinear wall pressure for the pressure charts (about 40 s)\n");
        const auto computed = nonlinear_maxima(*config, *wave, missing);
        nonlinear.insert(nonlinear.end(), computed.begin(), computed.end());
      }
      for (std::size_t k = 1; k < pressure.names.size(); ++k) {
        const std::string name = probe_name(pressure.names[k]);
        std::vector<ChartSeries> series = {measured("SPH", time, pressure.columns[k], 1e-3)};
        chart.title = case_prefix(config) + "pressure probe " + name;
        chart.y_title = "p (kPa)";
        if (const ProbeSpec* probe = find_probe(config, name, ProbeKind::pressure)) {
          const double rho = config->physics.rest_density_kg_m3, d = config->water.depth_m;
          // The model's still water at the probe (what it reads before the waves come; the zero of
          // validate's wave pressure).
          const double still_water = still_water_pressure(*config, probe->z_m);
          std::string problem;
          const double x = probe_x(*probe, flume_layout(*config), &problem);
          chart.title += ", " + (probe->at.empty() ? "x = " + format_value(x) + " m" : probe->at) + ", z = " +
                         format_value(probe->z_m) + " m";
          if (wave && probe->z_m >= 0.0) {
            const double maximum = standing_wave_pressure_amplitude(*wave, probe->z_m - d, rho) + still_water;
            series.push_back(constant("linear theory max = " + format_value(maximum / 1000.0) + " kPa", time,
                                      maximum / 1000.0, 1));
            if (const std::optional<double> wave_pressure = at_height(nonlinear, probe->z_m)) {
              const double exact = *wave_pressure + still_water;
              series.push_back(constant("fully nonlinear max (range 2H) = " + format_value(exact / 1000.0) + " kPa", time,
                                        exact / 1000.0, 2));
            }
          }
          series.push_back(constant("still water", time, still_water / 1000.0, 7));
        }
        const fs::path path = plots / ("pressure_" + file_safe(name) + ".png");
        write_chart_png(series, chart, path.string());
        if (!options.quiet) std::printf("%s\n", path.string().c_str());
        ++written;
      }
    }
    // The wave pressure along the height of every face with three or more probes (paper section
    // 2.4): the SPH's extremes over the analysis window beside the design model's amplitude.
    if (config && config->wavemaker.type == WavemakerType::piston && !config->analysis.gauge_2.empty()) {
      std::optional<ReflectionReport> report;
      try {
        report = analyze_run(run_directory.string());
      } catch (const std::exception& e) {
        std::cerr << "flumelab plot: warning: no pressure profiles (the reflection analysis failed: " << e.what() << ")\n";
      }
      std::map<std::string, std::vector<const WallPressureRow*>> by_face;
      if (report)
        for (const WallPressureRow& row : report->wall_pressures) by_face[row.face].push_back(&row);
      for (const auto& [face, rows] : by_face) {
        if (rows.size() < 3) continue;
        ChartSeries highest{"SPH max", {}, {}, SeriesStyle::line, chart_palette_colour(0)};
        ChartSeries lowest{"SPH min", {}, {}, SeriesStyle::line, chart_palette_colour(2)};
        ChartSeries model{"design model +-amplitude", {}, {}, SeriesStyle::dashed_line, chart_palette_colour(1)};
        ChartSeries model_low{"design model -amplitude", {}, {}, SeriesStyle::dashed_line, chart_palette_colour(1)};
        std::vector<const WallPressureRow*> sorted = rows;
        std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->z < b->z; });
        for (const WallPressureRow* r : sorted) {
          highest.x.push_back(r->maximum / 1000.0);
          highest.y.push_back(r->z);
          lowest.x.push_back(r->minimum / 1000.0);
          lowest.y.push_back(r->z);
          if (std::isfinite(r->model_amplitude)) {
            model.x.push_back(r->model_amplitude / 1000.0);
            model.y.push_back(r->z);
            model_low.x.push_back(-r->model_amplitude / 1000.0);
            model_low.y.push_back(r->z);
          }
        }
        std::vector<ChartSeries> series = {highest, lowest};
        if (!model.x.empty()) {
          series.push_back(model);
          series.push_back(model_low);
        }
        ChartOptions profile = chart;
        profile.title = "wave pressure along the height, " + face + " (" + format_value(report->two_gauge.window.start) +
                        "-" + format_value(report->two_gauge.window.end) + " s, phase-averaged)";
        profile.x_title = "wave pressure (kPa)";
        profile.y_title = "z above the bed (m)";
        const fs::path path = plots / ("pressure_profile_" + file_safe(face) + ".png");
        write_chart_png(series, profile, path.string());
        if (!options.quiet) std::printf("%s\n", path.string().c_str());
        ++written;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "flumelab plot: " << e.what() << "\n";
    return 1;
  }
  std::fprintf(stderr, "flumelab plot: %d charts in %s%s\n", written, plots.string().c_str(),
               wave ? "" : " (no standing-wave theory: the preset has no wavemaker and solid caisson)");
  return 0;
}

}  // namespace flumelab
