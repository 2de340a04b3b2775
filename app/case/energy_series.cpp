// Energy CSV writer and progress line.
#include "app/case/energy_series.hpp"

#include "engine/analysis/flow_measures.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace flumelab {

double case_water_area(const FlumeCase& flume) {
  const FlumeLayout& layout = flume.layout();
  const Simulation& simulation = flume.simulation();
  const SurfaceScan scan = surface_scan(flume.config());
  double area = 0.0;
  for (std::size_t k = 0; k < layout.water.size(); ++k) {
    double x0 = layout.water[k].x_begin;
    if (k == 0 && flume.wavemaker()) x0 += flume.wavemaker()->displacement(simulation.time()).x();
    area += water_area(simulation, x0, layout.water[k].x_end, scan);
  }
  return area;
}

// Every column the writer knows, in the order a new file has them. The last two (since stop 42)
// are the density filter's and particle shifting's jumps in kinetic + potential + internal energy,
// summed over the run (EnergyBudget::filter_change, shifting_change): total_J_per_m less both is
// what the pair terms' rates changed.
const std::vector<std::string>& energy_column_names() {
  static const std::vector<std::string> columns = {
      "kinetic_J_per_m",  "potential_J_per_m", "internal_J_per_m", "internal_eq10_J_per_m", "viscous_dissipation_J_per_m",
      "wall_work_J_per_m", "total_J_per_m",    "water_area_m2",    "fluid_volume_m2",       "density_filter_J_per_m",
      "shifting_J_per_m"};
  return columns;
}

std::vector<std::size_t> energy_column_selection(const std::string& header, const std::string& path) {
  std::vector<std::size_t> selected;
  const auto& all = energy_column_names();
  if (header.rfind("time_s", 0) != 0) {
    for (std::size_t k = 0; k < all.size(); ++k) selected.push_back(k);
    return selected;
  }
  std::stringstream fields(header.substr(6));
  std::string name;
  while (std::getline(fields, name, ',')) {
    if (!name.empty() && name.back() == '\r') name.pop_back();
    if (name.empty()) continue;
    const auto found = std::find(all.begin(), all.end(), name);
    if (found == all.end())
      throw std::runtime_error(path + ": the resumed energy table has a column \"" + name +
                               "\" that this version does not write");
    selected.push_back(static_cast<std::size_t>(found - all.begin()));
  }
  return selected;
}

namespace {

std::vector<std::size_t> resumed_columns(const std::string& path) {
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  return energy_column_selection(header, path);
}

}  // namespace

EnergySeriesWriter::EnergySeriesWriter(const std::string& path, const FlumeCase& flume, bool append,
                                       RunFileWriter* run_file)
    : path_(path), flume_(flume), run_file_(run_file) {
  columns_ = append ? resumed_columns(path) : energy_column_selection("", path);  // "": a new file, every column
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  std::vector<std::string> names;
  for (std::size_t k : columns_) names.push_back(energy_column_names()[k]);
  if (!append) {
    out_ << "time_s";
    for (const auto& c : names) out_ << ',' << c;
    out_ << '\n';
  }
  out_ << std::setprecision(12);
  if (!out_) throw std::runtime_error(path_ + ": cannot be written");
  if (run_file_) run_file_->begin_series("/energy", names, {});
}

void EnergySeriesWriter::on_output(const Simulation& simulation, int) {
  const EnergyBudget e = simulation.energy();
  const double all[] = {e.kinetic,         e.potential,          e.internal,
                        e.internal_eq10,     e.viscous_dissipation, e.wall_work,
                        e.mechanical_total(), case_water_area(flume_), fluid_volume(simulation),
                        e.filter_change,     e.shifting_change};
  static_assert(sizeof all / sizeof all[0] == 11, "one value per energy column");
  std::vector<double> row;
  for (std::size_t k : columns_) row.push_back(all[k]);
  out_ << simulation.time();
  for (double v : row) out_ << ',' << v;
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": cannot be written (a full disk?)");
  if (run_file_) run_file_->append("/energy", simulation.time(), row);
}

void ProgressPrinter::on_progress(const ProgressInfo& p) {
  if (!line_.due()) return;
  const int eta = static_cast<int>(p.eta_seconds + 0.5);
  char text[200];
  std::snprintf(text, sizeof text, "  t = %8.4f / %.4f s  | %8.1f steps/s | step %lld | dt %.3e s | ETA %02d:%02d:%02d",
                p.time, p.duration, p.steps_per_second, p.steps, p.dt, eta / 3600, (eta / 60) % 60, eta % 60);
  line_.print(text);
}

void ProgressPrinter::on_finish(const Simulation&) { line_.finish(); }

}  // namespace flumelab
