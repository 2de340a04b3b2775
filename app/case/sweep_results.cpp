// The results of a sweep's cases from their run directories.
#include "app/case/run_file.hpp"
#include "app/case/sweep_results.hpp"

#include "app/case/design_model.hpp"
#include "app/case/flume_case.hpp"
#include "app/case/flume_layout.hpp"
#include "app/case/parameters.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/reflection_report.hpp"

#include "engine/analysis/record_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace flumelab {
namespace {

const double nan = std::nan("");

// The pressure probe at the still-water level on the front wall's seaward face (or the structure's
// seaward face), or null.
const ProbeSpec* still_water_level_probe(const CaseConfig& config, const FlumeLayout& layout) {
  const double d = config.water.depth_m, dp = config.sph.dp_m;
  for (const ProbeSpec& probe : config.probes) {
    if (probe.kind != ProbeKind::pressure || std::abs(probe.z_m - d) > 0.5 * dp) continue;
    if (probe.at == "front-wall.seaward") return &probe;
    if (probe.at.empty() && std::abs(probe.x_m - layout.open_water_end_x) <= 0.5 * dp) return &probe;
  }
  return nullptr;
}

double summary_wall_seconds(const std::string& run_directory) {
  std::ifstream in(run_directory + "/summary.json");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string s = text.str();
  // A resumed case: the whole run's wall time where its checkpoint recorded the earlier parts.
  if (std::regex_search(s, match, std::regex("\"total_wall_s\": *([-+0-9.eE]+)"))) return std::stod(match[1]);
  if (std::regex_search(s, match, std::regex("\"wall_s\": *([-+0-9.eE]+)"))) return std::stod(match[1]);
  return nan;
}

}  // namespace

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> columns = {
      "case",     "T",          "H",        "d",        "B",         "mu",        "dp",
      "L",        "B_over_L",   "d_over_L", "H_over_L", "H_incident", "Kr_2gauge", "Kr_3gauge",
      "Kr_model", "p_swl_max",  "p_swl_min", "wall_s",  "status"};
  return columns;
}

SweepRow sweep_row(const std::string& case_name, const CaseConfig& config, const std::string& run_directory,
                   const std::string& status) {
  SweepRow row;
  row.case_name = case_name;
  row.status = status;
  row.T = config.wavemaker.period_s;
  row.H = config.wavemaker.height_m;
  row.d = config.water.depth_m;
  row.dp = config.sph.dp_m;
  row.H_incident = row.Kr_2gauge = row.Kr_3gauge = row.Kr_model = row.p_swl_max = row.p_swl_min = row.wall_s = nan;
  row.L = row.B_over_L = row.d_over_L = row.H_over_L = row.B = row.mu = nan;
  FlumeLayout layout;
  bool built = false;
  try {
    layout = flume_layout(config);
    built = true;
  } catch (const std::exception&) {
  }
  if (built) {
    double chambers = 0.0;
    for (std::size_t j = 1; j < layout.water.size(); ++j) chambers += layout.water[j].x_end - layout.water[j].x_begin;
    // Rounded to 1e-9 m, far below any spacing: the sum of the lattice's widths reads 0.2, not
    // 0.20000000000000018.
    row.B = std::round(chambers * 1e9) / 1e9;
    row.mu = layout.walls.empty() ? nan : layout.walls.front().slots.porosity_realised;
  }
  if (row.T > 0.0 && row.d > 0.0) {
    const LinearWave wave = make_linear_wave(row.T, row.H, row.d);
    row.L = wave.length;
    row.B_over_L = row.B / row.L;
    row.d_over_L = row.d / row.L;
    row.H_over_L = row.H / row.L;
  }
  if (status != "finished") return row;
  row.wall_s = summary_wall_seconds(run_directory);
  const ReflectionReport report = analyze_run(run_directory);
  if (report.has_two_gauge) {
    row.H_incident = report.two_gauge.incident_height;
    row.Kr_2gauge = report.two_gauge.reflection_coefficient;
  }
  if (report.has_three_gauge) row.Kr_3gauge = report.three_gauge.reflection_coefficient;
  if (report.design_model.applies) row.Kr_model = report.design_model.result.reflection;
  // The still-water-level probe's row of the analysis: its harmonic series' extremes, not the raw
  // phase average's, which one wetting impact in the window sets (WallPressureRow).
  if (built)
    if (const ProbeSpec* probe = still_water_level_probe(config, layout))
      for (const WallPressureRow& wall : report.wall_pressures)
        if (wall.probe == probe->name) {
          row.p_swl_max = wall.series_maximum;
          row.p_swl_min = wall.series_minimum;
        }
  return row;
}

std::string sweep_header() {
  std::string line;
  for (const std::string& c : sweep_columns()) line += (line.empty() ? "" : ",") + c;
  return line;
}

std::vector<std::string> parse_sweep_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (c == '"' && quoted && k + 1 < line.size() && line[k + 1] == '"') {
      cells.back() += c;  // "" inside quotes is a quote
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

std::string format_sweep_row(const SweepRow& row) {
  auto number = [](double v) { return std::isfinite(v) ? format_number(v) : std::string("nan"); };
  std::string status = row.status;
  if (status.find_first_of(",\"\n") != std::string::npos) {
    std::string quoted = "\"";
    for (char c : status) {
      if (c == '\n') c = ' ';
      quoted += c;
      if (c == '"') quoted += '"';
    }
    status = quoted + "\"";
  }
  std::ostringstream out;
  out << row.case_name;
  for (double v : {row.T, row.H, row.d, row.B, row.mu, row.dp, row.L, row.B_over_L, row.d_over_L, row.H_over_L,
                   row.H_incident, row.Kr_2gauge, row.Kr_3gauge, row.Kr_model, row.p_swl_max, row.p_swl_min, row.wall_s})
    out << "," << number(v);
  out << "," << status;
  return out.str();
}

}  // namespace flumelab
