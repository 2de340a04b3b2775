// `flumelab bench`: speed of the step on a still-water flume (or a preset), as JSON; `--scaling`
// repeats it from 10^4 to 10^6 particles.
#include "app/case/case_runner.hpp"
#include "app/case/flume_case.hpp"
#include "app/case/preset_file.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/frame_output.hpp"

#include "engine/sph/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

namespace flumelab {

namespace {

CaseConfig still_water_flume(double dp) {
  CaseConfig c;
  c.case_info.name = "bench-still-water-flume";
  c.tank.length_m = 6.0;
  c.tank.height_m = 0.8;
  c.water.depth_m = 0.6;
  c.sph.dp_m = dp;
  return c;
}

struct BenchResult {
  std::string name;
  std::size_t particles = 0, fluid = 0, boundary = 0;
  int steps = 0;
  std::size_t rebuilds = 0;  // neighbour-list rebuilds (with reordering) during the timed steps
  double start_time_s = 0.0;
  double sim_s = 0.0, wall_s = 0.0, dp = 0.0;
  std::size_t memory_bytes = 0, field_bytes_per_particle = 0;
  std::vector<std::string> phase_names;
  std::vector<double> phase_ms;
  double wall_per_sim_s() const { return wall_s / sim_s; }
  double ns_per_particle_step() const { return 1e9 * wall_s / (static_cast<double>(particles) * steps); }
  double bytes_per_particle() const { return static_cast<double>(memory_bytes) / static_cast<double>(particles); }
  // Figure 9 of the paper: 16 cases of 12 s in the 6 m flume at dp = 0.01 m. Particles scale as
  // dp^-2 and steps as dp^-1, so a bench at another dp is scaled by (dp / 0.01)^3.
  // presets/sweeps/fig9-B.toml and fig9-d.toml: 10 cases of 20 s at dp = 0.01 m (particles and
  // steps scale as dp^-2 and dp^-1).
  // The two figure-9 sweeps share one case (T = 1.0 s, B = 0.4 m; `sweep --reuse-from`): 9 cases.
  double figure9_sweep_estimate_s() const { return 9.0 * 20.0 * wall_per_sim_s() * std::pow(dp / 0.01, 3.0); }
};

BenchResult measure(const CaseConfig& config, int steps, double after_s) {
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const double far = 1e9;
  for (int k = 0; k < 5; ++k) simulation.step(far);  // warm-up
  while (simulation.time() < after_s) simulation.step(after_s);
  const double t0 = simulation.time();
  const auto phases_before = simulation.timers().seconds();
  const std::size_t rebuilds_before = simulation.neighbour_search().rebuild_count();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) simulation.step(far);
  BenchResult r;
  r.rebuilds = simulation.neighbour_search().rebuild_count() - rebuilds_before;
  r.start_time_s = t0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.sim_s = simulation.time() - t0;
  r.name = config.case_info.name;
  r.particles = simulation.particles().size();
  r.fluid = simulation.fluid_count();
  r.boundary = simulation.boundary_count();
  r.steps = steps;
  r.dp = config.sph.dp_m;
  r.memory_bytes = simulation.memory_bytes();
  r.field_bytes_per_particle = simulation.particles().bytes_per_particle();
  r.phase_names = simulation.timers().names();
  const auto& seconds = simulation.timers().seconds();
  for (std::size_t k = 0; k < r.phase_names.size(); ++k)
    r.phase_ms.push_back((seconds[k] - phases_before[k]) / steps * 1e3);
  return r;
}

std::string to_json(const BenchResult& r, const CaseConfig& config, int threads) {
  std::ostringstream phases;
  for (std::size_t k = 0; k < r.phase_names.size(); ++k)
    phases << (k ? ", " : "") << "\"" << r.phase_names[k] << "\": " << r.phase_ms[k];
  std::ostringstream out;
  out.precision(6);
  out << "{\"case\": \"" << r.name << "\", \"particles\": " << r.particles << ", \"fluid\": " << r.fluid
      << ", \"boundary\": " << r.boundary << ", \"steps\": " << r.steps << ", \"sim_s\": " << r.sim_s
      << ", \"wall_s\": " << r.wall_s << ", \"wall_per_sim_s\": " << r.wall_per_sim_s()
      << ", \"ns_per_particle_step\": " << r.ns_per_particle_step() << ", \"threads\": " << threads
      << ", \"scheme\": \"" << choice_name("sph.scheme", config) << "\", \"dt\": " << r.sim_s / r.steps << ", \"dp\": " << r.dp
      << ", \"bytes_per_particle\": " << r.bytes_per_particle()
      << ", \"field_bytes_per_particle\": " << r.field_bytes_per_particle
      << ", \"fig9_sweep_estimate_s\": " << r.figure9_sweep_estimate_s() << ", \"timed_from_s\": " << r.start_time_s
      << ", \"neighbour_rebuilds\": " << r.rebuilds << ", \"phase_ms_per_step\": {"
      << phases.str() << "}}";
  return out.str();
}

void print_text(const BenchResult& r, int threads) {
  std::printf("bench %s: %zu particles (%zu fluid, %zu boundary), %d steps, dt %.3e s, %d threads\n",
              r.name.c_str(), r.particles, r.fluid, r.boundary, r.steps, r.sim_s / r.steps, threads);
  std::printf("  %.1f ns per particle-step, %.1f s wall per simulated second, %.0f bytes per particle\n",
              r.ns_per_particle_step(), r.wall_per_sim_s(), r.bytes_per_particle());
  std::printf("  figure-9 sweeps (fig9-B and fig9-d, one case shared: 9 cases x 20 s at dp = 0.01 m): about %.2f h\n", r.figure9_sweep_estimate_s() / 3600);
  for (std::size_t k = 0; k < r.phase_names.size(); ++k)
    std::printf("  %-18s %8.3f ms/step\n", r.phase_names[k].c_str(), r.phase_ms[k]);
}

// The still-water flume from about 10^4 to 10^6 particles; the timed steps shrink with size so
// that each point costs a few seconds.
int scaling(const BenchOptions& options, int threads) {
  const std::vector<double> spacings{0.02, 0.01, 0.005, 0.0035, 0.0025, 0.002};
  std::vector<BenchResult> results;
  double lowest = 1e300, highest = 0.0;
  for (double dp : spacings) {
    const CaseConfig config = still_water_flume(dp);
    const double particles_estimate = 6.0 * 0.6 / (dp * dp);
    const int steps = std::max(5, std::min(options.steps, static_cast<int>(2e7 / particles_estimate)));
    results.push_back(measure(config, steps, 0.0));
    const double ns = results.back().ns_per_particle_step();
    lowest = std::min(lowest, ns);
    highest = std::max(highest, ns);
    if (!options.json)
      std::printf("  dp %.4f m  %8zu particles  %4d steps  %7.1f ns/particle-step  %5.0f bytes/particle\n", dp,
                  results.back().particles, steps, ns, results.back().bytes_per_particle());
  }
  const double mean = [&] {
    double s = 0.0;
    for (const auto& r : results) s += r.ns_per_particle_step();
    return s / results.size();
  }();
  const double spread = std::max(highest / mean - 1.0, 1.0 - lowest / mean);
  if (options.json) {
    std::cout << "{\"scaling\": [";
    for (std::size_t k = 0; k < results.size(); ++k)
      std::cout << (k ? ", " : "") << to_json(results[k], still_water_flume(spacings[k]), threads);
    std::cout << "], \"mean_ns_per_particle_step\": " << mean << ", \"largest_deviation_from_mean\": " << spread
              << "}\n";
  } else {
    std::printf("cost per particle-step: mean %.1f ns, largest deviation from the mean %.1f %%\n", mean,
                100.0 * spread);
  }
  return 0;
}

// Milliseconds per rendered frame (1280 x 720 by default) of each style, for the case's
// particles at t = 0 (the still-water flume: about 40 000 particles at dp = 0.01 m).
int render_bench(const CaseConfig& config, const BenchOptions& options, int threads) {
  FlumeCase flume(config);
  const Simulation& simulation = flume.simulation();
  const FieldView view = simulation_view(simulation, case_title(config), still_water_line(config));
  FieldRenderer renderer(case_frame_options(config));
  const int repeats = 5;
  std::ostringstream styles;
  std::vector<std::pair<std::string, double>> costs;
  for (FrameStyle style : all_frame_styles()) {
    renderer.render(view, style);  // warm-up: pipeline set-up and shader compilation
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k) renderer.render(view, style);
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
    costs.emplace_back(frame_style_name(style), ms);
  }
  const int width = renderer.options().width, height = renderer.options().height;
  if (options.json) {
    std::cout << "{\"case\": \"" << config.case_info.name << "\", \"particles\": " << simulation.particles().size()
              << ", \"width\": " << width << ", \"height\": " << height << ", \"threads\": " << threads
              << ", \"render_ms_per_frame\": {";
    for (std::size_t k = 0; k < costs.size(); ++k)
      std::cout << (k ? ", " : "") << "\"" << costs[k].first << "\": " << costs[k].second;
    std::cout << "}}\n";
  } else {
    std::printf("render bench %s: %zu particles, %d x %d pixels\n", config.case_info.name.c_str(),
                simulation.particles().size(), width, height);
    for (const auto& [name, ms] : costs) std::printf("  %-9s %8.1f ms per frame (render only, no PNG)\n", name.c_str(), ms);
  }
  return 0;
}

}  // namespace

int bench_command(const BenchOptions& options) {
  CaseConfig config;
  try {
    std::vector<std::string> overrides = options.overrides;
    if (options.dp > 0.0) overrides.push_back("sph.dp_m=" + format_number(options.dp));
    if (options.preset.empty()) {
      config = still_water_flume(0.01);
      apply_overrides(config, overrides, "--set");
      check_config(config, "bench flume");
    } else {
      config = load_preset(options.preset, overrides);
    }
  } catch (const PresetError& e) {
    std::cerr << "flumelab bench: bad input:\n" << e.what() << "\n";
    return 2;
  }
  const int threads = apply_thread_count(options.threads);
  if (options.scaling) return scaling(options, threads);
  if (options.render) return render_bench(config, options, threads);
  const BenchResult result = measure(config, options.steps, options.after_s);
  if (options.json)
    std::cout << to_json(result, config, threads) << "\n";
  else
    print_text(result, threads);
  return 0;
}

}  // namespace flumelab
