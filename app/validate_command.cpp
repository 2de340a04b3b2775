// `flumelab validate`: the validation cases against theory and experiment, as a table or JSON.
#include "app/commands.hpp"
#include "app/preset_file.hpp"
#include "app/validation_cases.hpp"
#include "app/wave_validation.hpp"

#include "engine/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <tuple>
#include <iostream>

namespace flumelab {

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
    // Each case measures its run and may hand the charts what it computed (the wall pressure's
    // fully nonlinear reference), so that they do not compute it again.
    using Validation = std::function<std::vector<ValidationRow>(const SimulationConfig&, const std::string&, PlotOptions&)>;
    const std::tuple<const char*, const char*, Validation> wave_cases[] = {
        {"progressive-wave", "validation-progressive-wave",
         [&](const SimulationConfig& c, const std::string& run, PlotOptions&) {
           return validate_progressive_wave(c, run, tolerances, quiet, options.reuse);
         }},
        {"standing-wave", "validation-standing-wave",
         [&](const SimulationConfig& c, const std::string& run, PlotOptions&) {
           return validate_standing_wave(c, run, tolerances, quiet, options.reuse);
         }},
        {"wall-pressure", "validation-wall-pressure",
         [&](const SimulationConfig& c, const std::string& run, PlotOptions& plot) {
           return validate_wall_pressure(c, run, tolerances, quiet, options.reuse, &plot.nonlinear_wall_pressure);
         }}};
    for (const auto& [name, preset, validate] : wave_cases) {
      if (!wanted(name)) continue;
      SimulationConfig config = load_preset(dir + "/" + preset + ".toml");
      if (options.full) config.sph.dp_m *= 0.5;
      const std::string run_directory = options.work_directory + "/" + preset;
      // Paper figures 2 and 3: every gauge and pressure probe of the case against theory, in
      // RUN_DIR/plots/ (the charts of `flumelab plot RUN_DIR`). A failed chart is reported by
      // plot_command and does not fail the validation.
      PlotOptions plot;
      plot.run_directory = run_directory;
      plot.quiet = options.json;
      const auto r = validate(config, run_directory, plot);
      rows.insert(rows.end(), r.begin(), r.end());
      plot_command(plot);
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
