// Probes declared in presets, sampled with the solver's own kernel: wave gauges (the free surface
// where the kernel-weighted volume fraction falls to 1/2, scanning up from the bed so splashes
// above the first crossing do not count), pressure points on wall faces and velocity points and
// lines (Shepard-normalised SPH interpolation from the fluid).
#pragma once
#include "engine/simulation.hpp"

#include <string>
#include <vector>

namespace flumelab {

// Surface elevation (m above still water) at x; NaN where the column is dry.
double surface_elevation(const Simulation& simulation, double x, double scan_from_z = 0.0);

// Shepard-normalised interpolation from fluid particles at a point; `weight` receives
// sum V W (0 where no fluid is in reach: the point is dry).
double interpolate_pressure(const Simulation& simulation, const Vec& point, double* weight = nullptr);
Vec interpolate_velocity(const Simulation& simulation, const Vec& point, double* weight = nullptr);

// One column of a probe table.
struct ProbeColumn {
  std::string probe;   // probe name
  std::string name;    // CSV header, e.g. "G1_eta_m"
  std::string unit;
};

// All probes of one kind ("wave-gauge", "pressure", "velocity") as one table.
class ProbeTable {
 public:
  ProbeTable(std::string kind, const std::vector<ProbeSpec>& probes, double still_water_depth);
  const std::string& kind() const { return kind_; }
  const std::vector<ProbeColumn>& columns() const { return columns_; }
  bool empty() const { return columns_.empty(); }
  // One row of values (SI), in column order.
  std::vector<double> sample(const Simulation& simulation) const;

 private:
  struct Point {
    std::string probe;
    Vec position;
  };
  std::string kind_;
  std::vector<ProbeSpec> probes_;   // of this table's kind
  std::vector<Point> velocity_points_;
  std::vector<ProbeColumn> columns_;
};

// The piston paddle's record, one row per output (no columns unless wavemaker.type = "piston"):
// paddle position and velocity, the absorption correction (position and velocity), and the
// absorber's last update: its gauge reading, the paddle's near field modelled there, the
// reflected-wave estimate (near-field-free reading less target) and that estimate's two-period
// mean, which the correction leaves out.
std::vector<ProbeColumn> wavemaker_columns(const SimulationConfig& config);
std::vector<double> sample_wavemaker(const Simulation& simulation);

}  // namespace flumelab
