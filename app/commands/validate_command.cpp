// `flumelab validate`: the validation cases against theory and experiment, as a table or JSON.
#include "app/case/case_runner.hpp"
#include "app/case/preset_file.hpp"
#include "app/commands/commands.hpp"
#include "app/validation/structure_validation.hpp"
#include "app/validation/validation_cases.hpp"
#include "app/validation/wave_validation.hpp"

#include "engine/sph/simulation.hpp"

#include "render/chart_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <cstdio>
#include <functional>
#include <tuple>
#include <iostream>

namespace flumelab {

namespace {

// The paper's exact configuration (Tang et al. 2024, section 1): CSPM in the momentum and the
// continuity equation, Monaghan's viscosity alpha = 0.01, beta = 0, the Riemann solver's full
// pressure jump in U* (no weight, no reconstruction), Zhang et al.'s limiter eta = 3, no particle
// shifting.
const std::vector<std::string>& paper_method() {
  static const std::vector<std::string> keys = {"sph.kernel_correction=cspm", "sph.artificial_viscosity_alpha=0.01",
                                                "sph.artificial_viscosity_beta=0",
                                                "sph.riemann_velocity_dissipation=1",
                                                "sph.riemann_limiter_eta=3", "sph.riemann_reconstruction=none",
                                                "sph.shifting=none"};
  return keys;
}

// The charts of a structure case as PNG files in `directory` (a failed chart is reported and does
// not fail the validation).
void write_figures(const std::vector<ValidationFigure>& figures, const std::string& directory, bool quiet) {
  for (const ValidationFigure& figure : figures) {
    std::vector<ChartSeries> series;
    for (const FigureSeries& s : figure.series) {
      ChartSeries c;
      c.name = s.name;
      c.x = s.x;
      c.y = s.y;
      c.style = s.points ? SeriesStyle::points : (s.dashed ? SeriesStyle::dashed_line : SeriesStyle::line);
      if (s.points) c.line_width = 5.0;
      series.push_back(c);
    }
    ChartOptions chart;
    chart.title = figure.title;
    chart.x_title = figure.x_title;
    chart.y_title = figure.y_title;
    const std::string path = (std::filesystem::path(directory) / figure.file).string();
    try {
      std::filesystem::create_directories(directory);
      write_chart_png(series, chart, path);
      if (!quiet) std::printf("%s\n", path.c_str());
    } catch (const std::exception& e) {
      std::cerr << "flumelab validate: chart " << path << " not drawn: " << e.what() << "\n";
    }
  }
}

}  // namespace

int validate_command(const ValidateOptions& options) {
  apply_thread_count(options.threads);
  if (options.method != "flumelab" && options.method != "paper") {
    std::cerr << "flumelab validate: bad input: --method must be \"flumelab\" or \"paper\", not \"" << options.method
              << "\"\n";
    return 2;
  }
  // Every case's preset gets the method's keys, then the user's --set.
  std::vector<std::string> overrides = options.method == "paper" ? paper_method() : std::vector<std::string>{};
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  auto load = [&](const std::string& path, const std::vector<std::string>& extra) {
    std::vector<std::string> keys = extra;
    keys.insert(keys.end(), overrides.begin(), overrides.end());
    return load_preset(path, keys);
  };
  auto wanted = [&](const std::string& name) {
    return options.cases.empty() || std::find(options.cases.begin(), options.cases.end(), name) != options.cases.end();
  };
  const std::string dir = preset_directory();
  std::vector<ValidationRow> rows;
  const bool quiet = options.quiet || options.json;
  try {
    if (wanted("hydrostatic")) {
      for (const char* scheme : {"riemann", "delta-sph"}) {
        std::vector<std::string> keys = {std::string("sph.scheme=") + scheme};
        if (!options.full) keys.push_back("sph.dp_m=0.02");
        const CaseConfig hydrostatic = load(dir + "/hydrostatic.toml", keys);
        const auto r = validate_hydrostatic(hydrostatic, options.quiet || options.json);
        rows.insert(rows.end(), r.begin(), r.end());
      }
    }
    // The plates of the structure layer: water on both sides, a chamber draining through a slot.
    const std::pair<const char*, const char*> structure_cases[] = {{"plate", "validation-plate"},
                                                                   {"slot-drain", "validation-slot-drain"}};
    for (const auto& [name, preset] : structure_cases) {
      if (!wanted(name)) continue;
      CaseConfig config = load(dir + "/" + preset + ".toml", {});
      if (options.full) {
        config.sph.dp_m *= 0.5;
        check_config(config, dir + "/" + preset + ".toml (--full: half the preset's dp)");
      }
      const StructureValidation result = std::string(name) == "plate" ? validate_two_level_plate(config, quiet)
                                                                      : validate_slot_drain(config, quiet);
      rows.insert(rows.end(), result.rows.begin(), result.rows.end());
      write_figures(result.figures, options.work_directory + "/" + preset, options.json);
    }
    if (wanted("dam-break")) {
      const CaseConfig column = load(dir + "/dambreak.toml", {});
      const CaseConfig dambreak =
          options.full ? column
                       : load(dir + "/dambreak.toml", {"sph.dp_m=" + format_number(column.water.column_width_m / 25.0)});
      const auto r = validate_dambreak(dambreak, options.quiet || options.json);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    // The paper's wave cases at the presets' resolution (dp = 0.01 m, H/dp >= 8); --full halves dp.
    WaveValidationTolerances tolerances;
    if (options.full) {
      tolerances.pressure = 0.03;
      tolerances.nonlinear_pressure = 0.03;
    }
    // Each case measures its run and may hand the charts what it computed (the wall pressure's
    // fully nonlinear reference), so that they do not compute it again.
    using Validation = std::function<std::vector<ValidationRow>(const CaseConfig&, const std::string&, PlotOptions&)>;
    struct WaveCase {
      const char* name;                 // --case NAME
      const char* preset;               // presets/<preset>.toml
      const char* run;                  // its run directory under --out
      std::vector<std::string> keys;    // the case's own overrides of the preset
      Validation validate;
    };
    const WaveCase wave_cases[] = {
        {"progressive-wave", "validation-progressive-wave", "validation-progressive-wave", {},
         [&](const CaseConfig& c, const std::string& run, PlotOptions&) {
           return validate_progressive_wave(c, run, tolerances, quiet, options.reuse);
         }},
        {"standing-wave", "validation-standing-wave", "validation-standing-wave", {},
         [&](const CaseConfig& c, const std::string& run, PlotOptions&) {
           return validate_standing_wave(c, run, tolerances, quiet, options.reuse);
         }},
        // The same waves for 40 periods (32 s): does the standing wave stay sharp?
        {"standing-wave-40", "validation-standing-wave", "validation-standing-wave-40", {"time.duration_s=32"},
         [&](const CaseConfig& c, const std::string& run, PlotOptions&) {
           return validate_long_standing_wave(c, run, tolerances, quiet, options.reuse);
         }},
        // The 2.2 standing wave in a closed tank against fully nonlinear potential flow.
        {"sloshing", "validation-sloshing", "validation-sloshing", {},
         [&](const CaseConfig& c, const std::string& run, PlotOptions&) {
           return validate_sloshing_tank(c, run, tolerances, quiet, options.reuse);
         }},
        // The closed tank for 40 periods (32.8 s): what the scheme itself loses, against the
        // inviscid reference, with no paddle to feed the wave.
        {"sloshing-40", "validation-sloshing", "validation-sloshing-40", {"time.duration_s=32.8"},
         [&](const CaseConfig& c, const std::string& run, PlotOptions&) {
           return validate_long_sloshing_tank(c, run, tolerances, quiet, options.reuse);
         }},
        {"wall-pressure", "validation-wall-pressure", "validation-wall-pressure", {},
         [&](const CaseConfig& c, const std::string& run, PlotOptions& plot) {
           return validate_wall_pressure(c, run, tolerances, quiet, options.reuse, &plot.nonlinear_wall_pressure);
         }}};
    for (const auto& wave_case : wave_cases) {
      if (!wanted(wave_case.name)) continue;
      const std::string path = dir + "/" + wave_case.preset + ".toml";
      CaseConfig config = load(path, wave_case.keys);
      if (options.full) {
        config.sph.dp_m *= 0.5;
        check_config(config, path + " (--full: half the preset's dp)");
      }
      const std::string run_directory = options.work_directory + "/" + wave_case.run;
      // Paper figures 2 and 3: every gauge and pressure probe of the case against theory, in
      // RUN_DIR/plots/ (the charts of `flumelab plot RUN_DIR`). A failed chart is reported by
      // plot_command and does not fail the validation.
      PlotOptions plot;
      plot.run_directory = run_directory;
      plot.quiet = options.json;
      const auto r = wave_case.validate(config, run_directory, plot);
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
  for (const auto& r : rows) all = all && !r.failed();
  return all ? 0 : 1;
}

}  // namespace flumelab
