// `flumelab run PRESET --out RUN_DIR`, or `flumelab run --resume RUN_DIR`: one case, with the preset
// as run, energy and probe series, run.h5 and checkpoints; SIGINT / SIGTERM checkpoint and stop.
#include "app/case/case_runner.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/stop_signals.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/frame_output.hpp"

#include "engine/sph/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

namespace flumelab {

int run_command(const RunOptions& options) {
  // Before anything starts OpenMP's threads, so they inherit the blocked signals.
  RunControl control;
  StopSignals signals(control);
  const bool resume = !options.resume.empty();
  const std::string run_directory = resume ? options.resume : options.out;
  if (resume == !options.preset.empty() || (!resume && options.out.empty()) ||
      (resume && !options.out.empty() && options.out != options.resume)) {
    std::cerr << "flumelab run: give either PRESET --out RUN_DIR (a new run) or --resume RUN_DIR (continue one)\n";
    return 2;
  }
  CaseConfig config;
  try {
    if (resume) {
      if (!options.overrides.empty() || options.dp_given)
        throw PresetError("--resume continues the run as it was: --set and --dp cannot change it (only --duration)");
      if (options.duration_given && !(options.duration >= 0.0 && std::isfinite(options.duration)))
        throw PresetError("--duration " + format_number(options.duration) + ": must be a number >= 0 (s)");
      config = resume_config(run_directory, options.duration_given ? options.duration : -1.0);
    } else {
      std::vector<std::string> overrides = options.overrides;
      if (options.duration_given) overrides.push_back("time.duration_s=" + format_number(options.duration));
      if (options.dp_given) overrides.push_back("sph.dp_m=" + format_number(options.dp));
      if (options.checkpoint_every_given)
        overrides.push_back("time.checkpoint_interval_s=" + format_number(options.checkpoint_every));
      config = load_preset(options.preset, overrides);
    }
  } catch (const PresetError& e) {
    std::cerr << "flumelab run: bad input:\n" << e.what() << "\n";
    return 2;
  }
  if (options.threads_given && options.threads < 1) {
    std::cerr << "flumelab run: bad input:\n--threads " << options.threads << ": must be a whole number >= 1\n";
    return 2;
  }
  if (const int cores = static_cast<int>(std::thread::hardware_concurrency()); options.threads > cores && cores > 0)
    std::fprintf(stderr, "warning: --threads %d is more than this machine's %d cores: the run will be slower, not faster\n",
                 options.threads, cores);
  const int threads = apply_thread_count(options.threads);
  VisualOutputOptions visual;
  visual.vtu = !options.no_vtu;
  visual.frames = options.render;
  VisualOutputs outputs(visual);
  CaseRunOptions run_options;
  run_options.quiet = options.quiet;
  run_options.overwrite = options.overwrite;
  run_options.threads = threads;
  run_options.control = &control;
  run_options.threads_file = options.threads_file;
  run_options.outputs = &outputs;
  if (resume && options.checkpoint_every_given) run_options.checkpoint_interval_s = options.checkpoint_every;
  CaseRunResult result;
  try {
    result = resume ? resume_case(config, run_directory, run_options) : run_case(config, run_directory, run_options);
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
  if (result.interrupted) {
    std::fprintf(stderr, "flumelab run: interrupted at t = %.4f s; checkpoint written (%.1f MB, %.0f ms); "
                         "continue with: flumelab run --resume %s\n",
                 result.end_time, result.checkpoint_bytes / 1e6, result.checkpoint_ms, run_directory.c_str());
    return 1;
  }
  if (!options.quiet) {
    const VtuOutput* vtu = outputs.vtu();
    const FrameOutput* frames = outputs.frames();
    std::string listing = "preset.toml, run.h5, run.xdmf, snapshots/, checkpoint.h5, energy.csv, probes/";
    if (vtu && vtu->steps() > 0) listing += ", run.pvd, vtu/";
    if (frames && frames->frames() > 0) listing += ", frames/";
    std::fprintf(stderr, "finished: %lld steps, %.3f s simulated in %.1f s wall; outputs in %s (%s)\n",
                 result.summary.steps, result.summary.simulated_seconds, result.summary.wall_seconds,
                 run_directory.c_str(), listing.c_str());
    if (vtu && vtu->steps() > 0)
      std::fprintf(stderr, "vtu: %zu steps, %.1f ms per step\n", vtu->steps(),
                   vtu->milliseconds() / static_cast<double>(vtu->steps()));
    if (frames && frames->frames() > 0)
      std::fprintf(stderr, "frames: %d outputs x %zu pictures, %.1f ms per output\n", frames->frames(),
                   visual.frame_options.styles.size(), frames->milliseconds() / frames->frames());
    std::fprintf(stderr, "run.h5: snapshots %.1f MB in %.0f ms, %d checkpoints of %.1f MB in %.0f ms\n",
                 result.snapshot_bytes / 1e6, result.snapshot_ms, result.checkpoints, result.checkpoint_bytes / 1e6,
                 result.checkpoint_ms);
  }
  return 0;
}

}  // namespace flumelab
