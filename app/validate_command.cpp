// `flumelab validate`: the validation cases against theory and experiment, as a table or JSON.
#include "app/commands.hpp"
#include "app/preset_file.hpp"
#include "app/validation_cases.hpp"
#include "app/wave_validation.hpp"

#include "engine/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>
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
  auto wanted = [&](const std::string& name) {
    return options.cases.empty() || std::find(options.cases.begin(), options.cases.end(), name) != options.cases.end();
  };
  const std::string dir = preset_directory();
  std::vector<ValidationRow> rows;
  try {
    if (wanted("hydrostatic")) {
      for (const char* scheme : {"riemann", "delta-sph"}) {
        SimulationConfig hydrostatic = load_preset(dir + "/hydrostatic.toml");
        hydrostatic.sph.scheme = scheme;
        if (!options.full) hydrostatic.sph.dp_m = 0.02;
        const auto r = validate_hydrostatic(hydrostatic, options.quiet || options.json);
        rows.insert(rows.end(), r.begin(), r.end());
      }
    }
    if (wanted("dam-break")) {
      SimulationConfig dambreak = load_preset(dir + "/dambreak.toml");
      if (!options.full) dambreak.sph.dp_m = dambreak.water.column_width_m / 25.0;
      const auto r = validate_dambreak(dambreak, options.quiet || options.json);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    // The paper's wave cases at the presets' resolution (dp = 0.01 m, H/dp >= 8); --full halves dp.
    WaveValidationTolerances tolerances;
    if (options.full) {
      tolerances.pressure = 0.03;
      tolerances.nonlinear_pressure = 0.03;
    }
    const bool quiet = options.quiet || options.json;
    using Validation = std::vector<ValidationRow> (*)(const SimulationConfig&, const std::string&,
                                                      const WaveValidationTolerances&, bool, bool);
    const std::tuple<const char*, const char*, Validation> wave_cases[] = {
        {"progressive-wave", "validation-progressive-wave", validate_progressive_wave},
        {"standing-wave", "validation-standing-wave", validate_standing_wave},
        {"wall-pressure", "validation-wall-pressure", validate_wall_pressure}};
    for (const auto& [name, preset, validate] : wave_cases) {
      if (!wanted(name)) continue;
      SimulationConfig config = load_preset(dir + "/" + preset + ".toml");
      if (options.full) config.sph.dp_m *= 0.5;
      const std::string run_directory = options.work_directory + "/" + preset;
      const auto r = validate(config, run_directory, tolerances, quiet, options.reuse);
      rows.insert(rows.end(), r.begin(), r.end());
      write_plots(run_directory, options.json);
    }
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
