// `flumelab validate`: the validation cases against theory and experiment, as a table or JSON.
#include "app/commands.hpp"
#include "app/preset_file.hpp"
#include "app/validation_cases.hpp"
#include "app/wave_validation.hpp"

#include "engine/simulation.hpp"

#include <cstdio>
#include <iostream>

namespace flumelab {

namespace {

// Paper figures 2 and 3: every gauge and pressure probe of a wave case against linear theory,
// in RUN_DIR/plots/ (the same charts as `flumelab plot RUN_DIR`). A failed chart is reported by
// plot_command and does not fail the validation.
void write_plots(const std::string& run_directory, bool json) {
  PlotOptions plot;
  plot.run_directory = run_directory;
  plot.quiet = json;
  plot_command(plot);
}

}  // namespace

int validate_command(const ValidateOptions& options) {
  apply_thread_count(options.threads);
  const std::string dir = preset_directory();
  std::vector<ValidationRow> rows;
  try {
    for (const char* scheme : {"riemann", "delta-sph"}) {
      SimulationConfig hydrostatic = load_preset(dir + "/hydrostatic.toml");
      hydrostatic.sph.scheme = scheme;
      if (!options.full) hydrostatic.sph.dp_m = 0.02;
      auto r = validate_hydrostatic(hydrostatic, options.quiet || options.json);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    SimulationConfig dambreak = load_preset(dir + "/dambreak.toml");
    if (!options.full) dambreak.sph.dp_m = dambreak.water.column_width_m / 25.0;
    auto r = validate_dambreak(dambreak, options.quiet || options.json);
    rows.insert(rows.end(), r.begin(), r.end());
    // The paper's wave cases at the presets' resolution (dp = 0.01 m, H/dp >= 8); --full halves dp.
    WaveValidationTolerances tolerances;
    if (options.full) tolerances.pressure = 0.03;
    const bool quiet = options.quiet || options.json;
    SimulationConfig progressive = load_preset(dir + "/validation-progressive-wave.toml");
    if (options.full) progressive.sph.dp_m *= 0.5;
    r = validate_progressive_wave(progressive, options.work_directory + "/validation-progressive-wave", tolerances,
                                  quiet);
    rows.insert(rows.end(), r.begin(), r.end());
    write_plots(options.work_directory + "/validation-progressive-wave", options.json);
    SimulationConfig standing = load_preset(dir + "/validation-standing-wave.toml");
    if (options.full) standing.sph.dp_m *= 0.5;
    r = validate_standing_wave(standing, options.work_directory + "/validation-standing-wave", tolerances, quiet);
    rows.insert(rows.end(), r.begin(), r.end());
    write_plots(options.work_directory + "/validation-standing-wave", options.json);
    SimulationConfig pressure = load_preset(dir + "/validation-wall-pressure.toml");
    if (options.full) pressure.sph.dp_m *= 0.5;
    r = validate_wall_pressure(pressure, options.work_directory + "/validation-wall-pressure", tolerances, quiet);
    rows.insert(rows.end(), r.begin(), r.end());
    write_plots(options.work_directory + "/validation-wall-pressure", options.json);
  } catch (const PresetError& e) {
    std::cerr << "flumelab validate: bad preset:\n" << e.what() << "\n";
    return 2;
  } catch (const SimulationFailure& e) {
    std::cerr << "flumelab validate: a validation run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {
    std::cerr << "flumelab validate: " << e.what() << "\n";
    return 1;
  }
  if (options.json)
    std::cout << format_validation_json(rows);
  else
    std::cout << format_validation_table(rows);
  bool all = true;
  for (const auto& r : rows) all = all && r.pass;
  return all ? 0 : 1;
}

}  // namespace flumelab
