// `flumelab run PRESET --out RUN_DIR`: one case, with the preset as run, energy and probe series.
#include "app/case_runner.hpp"
#include "app/commands.hpp"
#include "app/energy_series.hpp"
#include "app/preset_file.hpp"
#include "app/probe_series.hpp"
#include "app/run_directory.hpp"

#include "engine/case_setup.hpp"
#include "engine/parameters.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace flumelab {

int apply_thread_count(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

namespace {

// The visual outputs of an earlier run in the same directory would mix with this run's.
void remove_earlier_visual_outputs(const RunDirectory& directory) {
  std::error_code ignored;
  for (const char* relative : {"vtu", "frames", "plots", "run.pvd"})
    std::filesystem::remove_all(directory.file(relative), ignored);
}

}  // namespace

CaseRunResult run_case(const SimulationConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads, const CaseOutputs& outputs) {
  RunDirectory directory(run_directory, overwrite);
  remove_earlier_visual_outputs(directory);
  directory.write_preset(config);
  directory.write_status("running", "");
  for (const auto& w : config_warnings(config))
    std::fprintf(stderr, "warning: key '%s': %s\n", w.key.c_str(), w.message.c_str());

  CaseParticles setup = build_tank_case(config);
  Simulation simulation(config, std::move(setup.particles), setup.domain_min, setup.domain_max);
  attach_case_motions(simulation);
  if (!quiet)
    std::fprintf(stderr, "flumelab run %s: %zu particles (%zu fluid, %zu boundary), h = %.4g m, c0 = %.4g m/s, %d threads\n",
                 config.case_info.name.c_str(), simulation.particles().size(), simulation.fluid_count(),
                 simulation.boundary_count(), simulation.smoothing_length(), simulation.sound_speed(), threads);

  Runner runner(simulation, config.time.duration_s, config.time.output_interval_s);
  EnergySeriesWriter energy(directory.file("energy.csv"));
  CsvProbeSink probe_sink(directory.file("probes"));
  ProbeRecorder probes(config, probe_sink);
  ProbeRecorder* probe_observer = &probes;
  ProgressPrinter progress;
  runner.add_observer(energy);
  runner.add_observer(*probe_observer);
  std::unique_ptr<VtuOutput> vtu;
  std::unique_ptr<FrameOutput> frames;
  try {
    const std::string title = case_title(config);
    if (outputs.vtu) vtu = std::make_unique<VtuOutput>(directory.path(), title);
    if (outputs.frames) {
      FrameOutputOptions frame_options = outputs.frame_options;
      frame_options.frame = case_frame_options(config, frame_options.frame);
      frames = std::make_unique<FrameOutput>(directory.path(), title, frame_options);
    }
  } catch (const std::exception& e) {  // no OSMesa context, unwritable directory
    directory.write_status("failed", e.what());
    throw;
  }
  if (vtu) runner.add_observer(*vtu);
  if (frames) runner.add_observer(*frames);
  if (!quiet) runner.add_observer(progress);
  CaseRunResult result;
  try {
    result.summary = runner.run();
  } catch (const std::exception& e) {  // a guard tripped (SimulationFailure) or an output failed
    if (!quiet) std::fprintf(stderr, "\n");
    directory.write_status("failed", e.what());
    throw;
  }
  if (vtu) {
    result.vtu_steps = vtu->steps();
    result.vtu_ms = vtu->milliseconds();
  }
  if (frames) {
    result.frame_outputs = frames->frames();
    result.frame_ms = frames->milliseconds();
    result.frame_png_ms = frames->encode_milliseconds();
  }
  result.particles = simulation.particles().size();
  result.fluid = simulation.fluid_count();
  result.boundary = simulation.boundary_count();
  result.last_dt = simulation.last_dt();
  {
    std::ofstream out(directory.file("summary.json"));
    out << "{\"particles\": " << result.particles << ", \"fluid\": " << result.fluid
        << ", \"boundary\": " << result.boundary << ", \"steps\": " << result.summary.steps
        << ", \"sim_s\": " << result.summary.simulated_seconds << ", \"wall_s\": " << result.summary.wall_seconds
        << ", \"outputs\": " << result.summary.outputs << ", \"threads\": " << threads << ", \"scheme\": \""
        << config.sph.scheme << "\", \"last_dt\": " << result.last_dt;
    if (vtu) out << ", \"vtu_steps\": " << result.vtu_steps << ", \"vtu_ms\": " << result.vtu_ms;
    if (frames)
      out << ", \"frame_outputs\": " << result.frame_outputs << ", \"frame_ms\": " << result.frame_ms
          << ", \"frame_png_ms\": " << result.frame_png_ms
          << ", \"frame_styles\": " << outputs.frame_options.styles.size();
    out << "}\n";
  }
  directory.write_status("finished", "");
  return result;
}

CaseRunResult run_case(const SimulationConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads) {
  static const CaseOutputs no_visual_outputs;
  return run_case(config, run_directory, quiet, overwrite, threads, no_visual_outputs);
}

int run_command(const RunOptions& options) {
  SimulationConfig config;
  try {
    config = load_preset(options.preset);
    if (options.duration >= 0.0) config.time.duration_s = options.duration;
    if (options.dp > 0.0) config.sph.dp_m = options.dp;
    check_config(config, options.preset + " (with command-line overrides)");
  } catch (const PresetError& e) {
    std::cerr << "flumelab run: bad input:\n" << e.what() << "\n";
    return 2;
  }
  const int threads = apply_thread_count(options.threads);
  CaseRunResult result;
  try {
    CaseOutputs outputs;
    outputs.vtu = !options.no_vtu;
    outputs.frames = options.render;
    result = run_case(config, options.out, options.quiet, options.overwrite, threads, outputs);
  } catch (const PresetError& e) {
    std::cerr << "flumelab run: " << e.what() << "\n";
    return 2;
  } catch (const SimulationFailure& e) {
    std::cerr << "flumelab run: the simulation failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "flumelab run: output failed: " << e.what() << "\n";
    return 1;
  }
  if (!options.quiet) {
    std::string listing = "preset.toml, energy.csv, probes/";
    if (result.vtu_steps > 0) listing += ", run.pvd, vtu/";
    if (result.frame_outputs > 0) listing += ", frames/";
    std::fprintf(stderr, "finished: %lld steps, %.3f s simulated in %.1f s wall; outputs in %s (%s)\n",
                 result.summary.steps, result.summary.simulated_seconds, result.summary.wall_seconds,
                 options.out.c_str(), listing.c_str());
    if (result.vtu_steps > 0)
      std::fprintf(stderr, "vtu: %zu steps, %.1f ms per step\n", result.vtu_steps,
                   result.vtu_ms / static_cast<double>(result.vtu_steps));
    if (result.frame_outputs > 0)
      std::fprintf(stderr, "frames: %d outputs x 3 pictures, %.1f ms per output (%.1f ms per picture)\n",
                   result.frame_outputs, result.frame_ms / result.frame_outputs, result.frame_ms / result.frame_outputs / 3.0);
  }
  return 0;
}

}  // namespace flumelab
