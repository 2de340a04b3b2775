// `flumelab figures RUN_DIR`: the paper's figure-10 field pictures (Tang et al. 2024, fig. 10) and
// the velocity-line charts of its figures 11-12 at the run's figure times, with their data as CSV.
#include "app/commands/commands.hpp"
#include "app/commands/frame_output.hpp"
#include "app/case/run_file.hpp"
#include "app/case/parameters.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"

#include "render/chart_plot.hpp"
#include "render/vtu_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flumelab {

namespace fs = std::filesystem;

namespace {

// Times match when they agree to a microsecond (output times are multiples of the interval).
constexpr double time_tolerance = 1e-6;

std::string time_label(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", t);
  return text;
}

// "t6.54s": a time as part of a file name.
std::string time_tag(double t) { return "t" + time_label(t) + "s"; }

// The snapshot at time t, or a message naming the nearest ones.
const RunSnapshot* snapshot_at(const std::vector<RunSnapshot>& snapshots, double t, std::string* problem) {
  const RunSnapshot* nearest = nullptr;
  for (const RunSnapshot& s : snapshots) {
    if (std::abs(s.time - t) <= time_tolerance) return &s;
    if (!nearest || std::abs(s.time - t) < std::abs(nearest->time - t)) nearest = &s;
  }
  *problem = "no snapshot at t = " + time_label(t) + " s" +
             (nearest ? " (nearest: " + time_label(nearest->time) + " s)" : std::string(" (no snapshots)"));
  return nullptr;
}

// Row of a probe table at time t (-1 when there is none).
long row_at(const ProbeSeries& series, double t) {
  if (series.columns.empty()) return -1;
  const std::vector<double>& time = series.columns[0];
  for (std::size_t k = 0; k < time.size(); ++k)
    if (std::abs(time[k] - t) <= time_tolerance) return static_cast<long>(k);
  return -1;
}

// One velocity line of the probe table: heights and the columns of u and w.
struct VelocityLine {
  std::string name;
  std::string at;
  std::vector<double> z;
  std::vector<const std::vector<double>*> u;
  std::vector<const std::vector<double>*> w;
};

// Columns "<name>_z<z>_u_m_s" and "<name>_z<z>_w_m_s" of probes/velocity.csv.
VelocityLine velocity_line(const ProbeSeries& series, const ProbeSpec& probe) {
  VelocityLine line;
  line.name = probe.name;
  line.at = probe.at;
  const std::string prefix = probe.name + "_z";
  const std::string u_suffix = "_u_m_s";
  for (const std::string& column : series.names) {
    if (column.size() <= prefix.size() + u_suffix.size() || column.compare(0, prefix.size(), prefix) != 0) continue;
    if (column.compare(column.size() - u_suffix.size(), u_suffix.size(), u_suffix) != 0) continue;
    const std::string z_text = column.substr(prefix.size(), column.size() - prefix.size() - u_suffix.size());
    char* end = nullptr;
    const double z = std::strtod(z_text.c_str(), &end);
    if (end != z_text.c_str() + z_text.size()) continue;
    const std::vector<double>* u = series.column(column);
    const std::vector<double>* w = series.column(prefix + z_text + "_w_m_s");
    if (!u || !w) continue;
    line.z.push_back(z);
    line.u.push_back(u);
    line.w.push_back(w);
  }
  return line;
}

// The two charts of a line (u against z, w against z) side by side, and the table behind them.
void write_velocity_line(const VelocityLine& line, const std::vector<double>& times, const std::vector<long>& rows,
                         double perforation_bottom, const FiguresOptions& options, const std::string& title,
                         const fs::path& folder, std::vector<std::string>& written) {
  const fs::path csv = folder / ("velocity_" + line.name + ".csv");
  {
    std::ofstream out(csv);
    out << "z_m";
    for (double t : times) out << ",u_" << time_tag(t) << "_m_s,w_" << time_tag(t) << "_m_s";
    out << "\n";
    for (std::size_t k = 0; k < line.z.size(); ++k) {
      out << format_number(line.z[k]);
      for (long row : rows) out << "," << format_number((*line.u[k])[row]) << "," << format_number((*line.w[k])[row]);
      out << "\n";
    }
    out.flush();
    if (!out) throw std::runtime_error("could not write " + csv.string());
  }
  written.push_back(csv.string());

  std::vector<RgbImage> charts;
  for (int component = 0; component < 2; ++component) {
    std::vector<ChartSeries> series;
    double low = 0.0, high = 0.0;
    for (std::size_t j = 0; j < times.size(); ++j) {
      ChartSeries s;
      s.name = "t = " + time_label(times[j]) + " s";
      s.colour = chart_palette_colour(j);
      for (std::size_t k = 0; k < line.z.size(); ++k) {
        const double v = (*(component == 0 ? line.u[k] : line.w[k]))[rows[j]];
        s.x.push_back(v);
        s.y.push_back(line.z[k]);
        low = std::min(low, v);
        high = std::max(high, v);
      }
      series.push_back(std::move(s));
    }
    if (std::isfinite(perforation_bottom)) {
      ChartSeries zone;
      zone.name = "bottom of the perforated zone";
      zone.style = SeriesStyle::dashed_line;
      zone.colour = RgbColour{0.5, 0.5, 0.5};
      zone.line_width = 1.0;
      zone.x = {low, high};
      zone.y = {perforation_bottom, perforation_bottom};
      series.push_back(std::move(zone));
    }
    ChartOptions chart;
    chart.width = options.chart_width;
    chart.height = options.chart_height;
    chart.title = title + (component == 0 ? ": horizontal velocity u" : ": vertical velocity w");
    chart.x_title = component == 0 ? "u (m/s)" : "w (m/s)";
    chart.y_title = "z above the bed (m)";
    if (!line.z.empty()) chart.y_range = std::array<double, 2>{0.0, line.z.back()};
    charts.push_back(render_chart(series, chart));
  }
  const fs::path png = folder / ("velocity_" + line.name + ".png");
  write_png(tile_images({charts}), png.string());
  written.push_back(png.string());
}

// The name of a chamber from a velocity line's place ("front-chamber.middle" -> "front chamber").
std::string place_title(const VelocityLine& line) {
  std::string place = line.at.empty() ? line.name : line.at.substr(0, line.at.find('.'));
  std::replace(place.begin(), place.end(), '-', ' ');
  return line.name + " (" + place + ")";
}

}  // namespace

int figures_command(const FiguresOptions& options) {
  const fs::path run(options.run_directory);
  const fs::path preset = run / "preset.toml";
  if (!fs::is_regular_file(preset)) {
    std::cerr << "flumelab figures: bad input: " << preset.string() << " not found (is " << options.run_directory
              << " a run directory?)\n";
    return 2;
  }
  CaseConfig config;
  try {
    config = load_preset(preset.string());
  } catch (const PresetError& e) {
    std::cerr << "flumelab figures: bad input: " << e.what() << "\n";
    return 2;
  }
  const std::vector<double> times = options.times.empty() ? config.picture.figure_times_s : options.times;
  if (times.empty()) {
    std::cerr << "flumelab figures: bad input: no figure times: set picture.figure_times_s in the preset or give "
                 "--times T1,T2\n";
    return 2;
  }
  const fs::path folder = run / "figures";
  std::vector<std::string> written;
  try {
    fs::create_directories(folder);
    // Figure 10: total pressure, wave pressure and velocity, one row per time, one renderer so
    // that every picture has the same colour ranges and framing.
    const std::vector<RunSnapshot> snapshots = run_snapshots(run.string());
    std::vector<std::string> problems;
    std::vector<const RunSnapshot*> chosen;
    for (double t : times) {
      std::string problem;
      const RunSnapshot* s = snapshot_at(snapshots, t, &problem);
      if (!s) problems.push_back(problem);
      chosen.push_back(s);
    }
    if (!problems.empty()) {
      std::cerr << "flumelab figures: bad input: " << (run / "run.pvd").string() << ":";
      for (const auto& p : problems) std::cerr << " " << p << ";";
      std::cerr << " figure times must be snapshot times (time.snapshot_interval_s)\n";
      return 2;
    }
    FrameOptions frame = case_frame_options(config);
    frame.width = options.panel_width;  // the preset's picture size is for frames, not figure panels
    frame.height = options.panel_height;
    FieldRenderer renderer(frame);
    const std::vector<FrameStyle> styles = {FrameStyle::pressure, FrameStyle::wave_pressure, FrameStyle::velocity};
    std::vector<std::vector<RgbImage>> grid;
    for (std::size_t j = 0; j < times.size(); ++j) {
      FieldSnapshot snapshot = read_run_snapshot(chosen[j]->path);
      snapshot.title = case_title(config);
      snapshot.still_water_level = still_water_line(config);
      std::vector<RgbImage> row;
      for (FrameStyle style : styles) {
        RgbImage picture = renderer.render(snapshot.view(), style);
        const fs::path png = folder / ("figure10_" + std::string(frame_style_name(style)) + "_" + time_tag(times[j]) + ".png");
        write_png(picture, png.string());
        written.push_back(png.string());
        row.push_back(std::move(picture));
      }
      grid.push_back(std::move(row));
    }
    const fs::path figure10 = folder / "figure10.png";
    write_png(tile_images(grid), figure10.string());
    written.push_back(figure10.string());

    // Figures 11-12: the velocity lines at the same times.
    const fs::path velocity_csv = run / "probes" / "velocity.csv";
    std::vector<const ProbeSpec*> lines;
    for (const ProbeSpec& p : config.probes)
      if (p.kind == ProbeKind::velocity_line) lines.push_back(&p);
    if (!lines.empty() && has_run_probes(run.string(), "velocity")) {
      const ProbeSeries series = read_run_probes(run.string(), "velocity");
      std::vector<long> rows;
      for (double t : times) {
        const long row = row_at(series, t);
        if (row < 0) {
          std::cerr << "flumelab figures: bad input: " << velocity_csv.string() << " has no row at t = "
                    << time_label(t) << " s\n";
          return 2;
        }
        rows.push_back(row);
      }
      const double perforation_bottom =
          config.structure.type == StructureType::none
              ? std::nan("")
              : (is_automatic(config.structure.perforation_bottom_m) ? 0.5 * config.water.depth_m
                                                                     : config.structure.perforation_bottom_m);
      for (const ProbeSpec* probe : lines) {
        const VelocityLine line = velocity_line(series, *probe);
        if (line.z.empty()) continue;
        write_velocity_line(line, times, rows, perforation_bottom, options, place_title(line), folder, written);
      }
    }

    // Where the water stands in the structure at each time, to place the pictures in the wave's
    // cycle (the paper: t = 6.54 s run-up at its highest, chamber below still water; 6.96 s falling).
    if (!options.quiet && has_run_probes(run.string(), "wave_gauges")) {
      const ProbeSeries gauges = read_run_probes(run.string(), "wave_gauges");
      for (double t : times) {
        const long row = row_at(gauges, t);
        if (row < 0) continue;
        std::printf("t = %s s:", time_label(t).c_str());
        for (const ProbeSpec& p : config.probes) {
          if (p.kind != ProbeKind::wave_gauge || p.at.empty()) continue;
          const std::vector<double>* eta = gauges.column(p.name + "_eta_m");
          if (!eta) continue;
          const std::vector<double>& time = gauges.columns[0];
          const std::size_t a = row > 0 ? row - 1 : row, b = std::min<std::size_t>(row + 1, time.size() - 1);
          const double rate = b > a ? ((*eta)[b] - (*eta)[a]) / (time[b] - time[a]) : 0.0;
          std::printf("  %s (%s) eta = %+.4f m, %s", p.name.c_str(), p.at.c_str(), (*eta)[row],
                      rate > 0.0 ? "rising" : "falling");
        }
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "flumelab figures: " << e.what() << "\n";
    return 1;
  }
  if (!options.quiet)
    for (const std::string& path : written) std::printf("%s\n", path.c_str());
  return 0;
}

}  // namespace flumelab
