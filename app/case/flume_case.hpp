// A runnable case built from a config in one call: the flume's layout, the particles of the tank,
// the structure and the water (at rest in hydrostatic equilibrium), the solver, and the paddle's
// motion with its absorption gauge. Bodies are named ("tank", "paddle", "front-wall", ...).
#pragma once
#include "app/case/case_config.hpp"
#include "app/case/flume_layout.hpp"

#include "engine/sph/field_sampling.hpp"
#include "engine/sph/simulation.hpp"
#include "engine/waves/piston_wavemaker.hpp"

#include <string>
#include <vector>

namespace flumelab {

class FlumeCase {
 public:
  // Builds everything. Throws GeometryError when the structure cannot be built (validate_config
  // reports the same problems before a run).
  explicit FlumeCase(const CaseConfig& config);

  const CaseConfig& config() const { return config_; }
  const FlumeLayout& layout() const { return layout_; }
  Simulation& simulation() { return simulation_; }
  const Simulation& simulation() const { return simulation_; }
  // The piston's motion (owned by the simulation), or null without a wavemaker.
  const PistonWavemaker* wavemaker() const;
  // Index of a named body in the particles' `body` field, -1 when the case has none of that name.
  int body_index(const std::string& name) const;
  const std::vector<std::string>& body_names() const { return bodies_; }

 private:
  struct Parts;
  static Parts build_parts(const CaseConfig& config);
  FlumeCase(const CaseConfig& config, Parts parts);
  CaseConfig config_;
  FlumeLayout layout_;
  std::vector<std::string> bodies_;
  Simulation simulation_;
};

// The piston's settings from the config (target wave from linear theory).
PistonSettings piston_settings(const CaseConfig& config);
// Largest paddle excursion |X| the geometry must allow for (0 without a wavemaker).
double wavemaker_excursion(const CaseConfig& config);

// The absorber calibration's window (s): from a period after the start ramp until two periods
// before the structure's reflection of the train's front can be back at the paddle's gauge (the
// group speed over the way there and back; `water_end_x` the structure's face), and not after the
// paddle stops making waves. Empty (end <= start) where it holds no whole period.
struct CalibrationWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  bool usable(double period) const { return end_s - start_s >= period; }
};
CalibrationWindow absorber_calibration_window(const CaseConfig& config, double water_end_x);
// Whether this case calibrates its absorber ("on", or "auto" with a window; absorption on,
// first-harmonic filter).
bool calibrates_absorber(const CaseConfig& config, double water_end_x);

// How the case's wave gauges scan for the free surface: still-water level, up to the higher of the
// tank's walls and twice the depth.
SurfaceScan surface_scan(const CaseConfig& config, double scan_from_z = 0.0);

// The pressure of the case's still water at height z above the bed (Pa): what a wall probe there
// reads before the waves arrive, and the zero of its wave pressure (hydrostatic_pressure).
double still_water_pressure(const CaseConfig& config, double z);

}  // namespace flumelab
