// One case into a run directory.
#include "app/case/case_runner.hpp"

#include "app/case/energy_series.hpp"
#include "app/case/parameters.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/quoted_text.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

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

CaseRunResult run_case(const CaseConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads, RunOutputs* outputs) {
  RunDirectory directory(run_directory, overwrite);
  remove_earlier_visual_outputs(directory);
  directory.write_preset(config);
  directory.write_status("running", "");
  for (const auto& w : config_warnings(config))
    std::fprintf(stderr, "warning: key '%s': %s\n", w.key.c_str(), w.message.c_str());

  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  if (!quiet)
    std::fprintf(stderr, "flumelab run %s: %zu particles (%zu fluid, %zu boundary), h = %.4g m, c0 = %.4g m/s, %d threads\n",
                 config.case_info.name.c_str(), simulation.particles().size(), simulation.fluid_count(),
                 simulation.boundary_count(), simulation.smoothing_length(), simulation.sound_speed(), threads);

  Runner runner(simulation, config.time.duration_s, config.time.output_interval_s);
  EnergySeriesWriter energy(directory.file("energy.csv"), flume);
  CsvProbeSink probe_sink(directory.file("probes"));
  ProbeRecorder probes(flume, probe_sink);
  ProgressPrinter progress;
  runner.add_observer(energy);
  runner.add_observer(probes);
  try {
    if (outputs) outputs->attach(flume, directory, runner);
  } catch (const std::exception& e) {  // no OSMesa context, unwritable directory
    directory.write_status("failed", e.what());
    throw;
  }
  if (!quiet) runner.add_observer(progress);
  CaseRunResult result;
  try {
    result.summary = runner.run();
  } catch (const std::exception& e) {  // a guard tripped (SimulationFailure) or an output failed
    if (!quiet) std::fprintf(stderr, "\n");
    directory.write_status("failed", e.what());
    throw;
  }
  result.particles = simulation.particles().size();
  result.fluid = simulation.fluid_count();
  result.boundary = simulation.boundary_count();
  result.last_dt = simulation.last_dt();
  const auto& faces = simulation.solid_faces();
  {
    std::ofstream out(directory.file("summary.json"));
    out << "{\"particles\": " << result.particles << ", \"fluid\": " << result.fluid
        << ", \"boundary\": " << result.boundary << ", \"steps\": " << result.summary.steps
        << ", \"sim_s\": " << result.summary.simulated_seconds << ", \"wall_s\": " << result.summary.wall_seconds
        << ", \"outputs\": " << result.summary.outputs << ", \"threads\": " << threads << ", \"scheme\": \""
        << choice_name("sph.scheme", config) << "\", \"last_dt\": " << result.last_dt;
    // How often fluid was found behind a solid face and put back (0 in a sound run).
    if (!faces.empty()) {
      out << ", \"particles_returned\": {";
      for (std::size_t f = 0; f < faces.size(); ++f)
        out << (f ? ", " : "") << quoted_string(faces[f].name) << ": " << simulation.face_returns()[f];
      out << "}";
    }
    if (outputs) outputs->write_summary(out);
    out << "}\n";
  }
  directory.write_status("finished", "");
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (simulation.face_returns()[f] > 0)
      std::fprintf(stderr, "note: %lld times a fluid particle was found among the %s's particles and put back in front "
                           "of it (summary.json: particles_returned)\n",
                   simulation.face_returns()[f], faces[f].name.c_str());
  return result;
}

}  // namespace flumelab
