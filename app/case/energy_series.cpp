// Energy CSV writer and progress line.
#include "app/case/energy_series.hpp"

#include "engine/analysis/flow_measures.hpp"

#include <cstdio>
#include <iomanip>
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

namespace {

const std::vector<std::string>& energy_columns() {
  static const std::vector<std::string> columns = {
      "kinetic_J_per_m",  "potential_J_per_m", "internal_J_per_m", "internal_eq10_J_per_m", "viscous_dissipation_J_per_m",
      "wall_work_J_per_m", "total_J_per_m",    "water_area_m2",    "fluid_volume_m2"};
  return columns;
}

}  // namespace

EnergySeriesWriter::EnergySeriesWriter(const std::string& path, const FlumeCase& flume, bool append,
                                       RunFileWriter* run_file)
    : path_(path), out_(path, append ? std::ios::app : std::ios::trunc), flume_(flume), run_file_(run_file) {
  if (!append) {
    out_ << "time_s";
    for (const auto& c : energy_columns()) out_ << ',' << c;
    out_ << '\n';
  }
  out_ << std::setprecision(12);
  if (!out_) throw std::runtime_error(path_ + ": cannot be written");
  if (run_file_) run_file_->begin_series("/energy", energy_columns(), {});
}

void EnergySeriesWriter::on_output(const Simulation& simulation, int) {
  const EnergyBudget e = simulation.energy();
  const std::vector<double> row = {e.kinetic,   e.potential,         e.internal, e.internal_eq10, e.viscous_dissipation,
                                   e.wall_work, e.mechanical_total(), case_water_area(flume_), fluid_volume(simulation)};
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
