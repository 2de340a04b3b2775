// flumelab: numerical wave flume and visual lab (command-line entry point).
#include "app/case/hdf5_file.hpp"
#include "app/commands/commands.hpp"
#include "app/visual/case_pictures.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace {

// A finite number > 0 (or >= 0): CLI11's own checks let NaN through.
CLI::Validator finite_number(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0.0 || (!zero_allowed && value == 0.0))
          return "'" + text + "' must be a finite number " + (zero_allowed ? ">= 0" : "> 0");
        return std::string();
      },
      zero_allowed ? "NUMBER >= 0" : "NUMBER > 0");
}

}  // namespace

int main(int argc, char** argv) {
  flumelab::keep_hdf5_exit_handler_off();
  CLI::App app{"flumelab: SPH numerical wave flume for caisson breakwaters (Tang et al. 2024)"};
  app.require_subcommand(1);

  flumelab::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run one case from a preset file");
  run_cmd->add_option("preset", run.preset, "preset file (TOML)");
  auto* run_out = run_cmd->add_option("--out", run.out, "run directory for the outputs (a new or empty folder)");
  run_cmd->add_option("--resume", run.resume, "continue the run in this directory from its last checkpoint");
  auto* run_duration =
      run_cmd->add_option("--duration", run.duration, "simulated time in seconds (overrides time.duration_s)");
  auto* run_dp = run_cmd->add_option("--dp", run.dp, "particle spacing in metres (overrides sph.dp_m)");
  auto* run_checkpoint = run_cmd->add_option("--checkpoint-every", run.checkpoint_every,
                                             "simulated seconds between checkpoints (overrides time.checkpoint_interval_s)");
  run_cmd->add_option("--set", run.overrides, "override a preset key: --set sph.coefh=1.5 (repeatable)");
  auto* run_threads = run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)");
  run_cmd->add_option("--threads-file", run.threads_file,
                      "read the thread count again from this file at every output (a sweep gives a case the cores "
                      "its finished neighbours free; the results do not depend on it)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace an earlier run in RUN_DIR");
  run_cmd->add_flag("--no-vtu", run.no_vtu, "do not write the VTU snapshots (RUN_DIR/vtu/, RUN_DIR/run.pvd)");
  run_cmd->add_flag("--render", run.render, "render pressure, velocity and panel frames into RUN_DIR/frames/");

  flumelab::BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "measure the cost of a time step");
  bench_cmd->add_option("--dp", bench.dp, "particle spacing of the still-water flume (m)")->check(finite_number(false));
  bench_cmd->add_option("--preset", bench.preset, "bench this preset instead of the still-water flume");
  bench_cmd->add_option("--set", bench.overrides, "override a preset key: --set sph.coefh=1.5 (repeatable)");
  bench_cmd->add_option("--steps", bench.steps, "number of timed steps")->check(CLI::Range(1, 1000000));
  bench_cmd->add_option("--threads", bench.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 4096));
  bench_cmd->add_flag("--json", bench.json, "print one JSON object");
  bench_cmd->add_option("--after", bench.after_s,
                        "simulate this many seconds untimed first, so a preset is timed with its waves developed")
      ->check(CLI::Range(0.0, 1000.0));
  bench_cmd->add_flag("--render", bench.render, "milliseconds per rendered frame (1280 x 720) of each style");
  bench_cmd->add_flag("--scaling", bench.scaling,
                      "cost per particle-step of the still-water flume from 10^4 to 10^6 particles");

  flumelab::ValidateOptions validate;
  auto* validate_cmd = app.add_subcommand("validate", "run the validation cases against theory and experiment");
  validate_cmd->add_flag("--full", validate.full, "half the presets' dp (slow)");
  validate_cmd->add_option("--set", validate.overrides, "override a key in every case's preset (repeatable)");
  validate_cmd->add_option("--method", validate.method,
                           "flumelab: the validated settings (default); paper: the paper's exact configuration "
                           "(CSPM in both equations, alpha = 0.01, full Riemann dissipation)")
      ->check(CLI::IsMember({"flumelab", "paper"}));
  validate_cmd->add_flag("--json", validate.json, "print a JSON array");
  validate_cmd->add_flag("--quiet", validate.quiet, "no progress lines");
  validate_cmd->add_option("--threads", validate.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  validate_cmd->add_option("--out", validate.work_directory, "directory for the wave cases' run directories");
  validate_cmd->add_option("--case", validate.cases, "run only these cases (repeatable; default: all)")
      ->check(CLI::IsMember({"hydrostatic", "dam-break", "plate", "slot-drain", "progressive-wave", "standing-wave",
                             "standing-wave-40", "sloshing", "sloshing-40", "wall-pressure"}));
  validate_cmd->add_flag("--reuse", validate.reuse,
                         "measure finished wave-case runs already in --out whose preset.toml matches, without rerunning");

  flumelab::ExportOptions export_options;
  auto* export_cmd = app.add_subcommand("export", "write a run's run.h5 tables in other formats");
  export_cmd->add_option("run_dir", export_options.run_directory, "run directory")->required();
  export_cmd->add_flag("--csv", export_options.csv, "probe tables as RUN_DIR/probes/*.csv and RUN_DIR/energy.csv");
  export_cmd->add_option("--h5", export_options.h5, "one self-contained HDF5 file (snapshots and checkpoint copied in)");
  export_cmd->add_flag("--quiet", export_options.quiet, "do not list the files written");

  flumelab::AnalyzeOptions analyze;
  auto* analyze_cmd = app.add_subcommand("analyze", "reflection analysis (H_I, H_R, K_r) of a finished run");
  analyze_cmd->add_option("run_dir", analyze.run_directory, "run directory")->required();
  analyze_cmd->add_flag("--json", analyze.json, "print one JSON object");
  analyze_cmd->add_option("--windows", analyze.periods_per_window,
                          "also separate the waves in consecutive windows of N periods over the whole record "
                          "(with the paddle's own estimate of the returning wave): whether K_r is steady")
      ->check(CLI::Range(2, 1000));

  flumelab::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "run every case of a sweep file (presets/sweeps/), resumable");
  sweep_cmd->add_option("file", sweep.file, "sweep file (TOML: [sweep] base = PRESET, [[axis]] key = ..., values = [...])")
      ->required();
  auto* sweep_out = sweep_cmd->add_option("--out", sweep.out, "sweep directory: cases/ and results.csv");
  sweep_cmd->add_flag("--list", sweep.list, "print the grid with B/L, d/L, H/L and the design model's K_r; run nothing")
      ->excludes(sweep_out);
  sweep_cmd->add_option("--dp", sweep.dp, "particle spacing of every case (m)")->check(finite_number(false));
  sweep_cmd->add_option("--duration", sweep.duration, "simulated time of every case (s)")->check(finite_number(true));
  sweep_cmd->add_option("--set", sweep.overrides, "override a preset key in every case (repeatable)");
  sweep_cmd->add_option("--limit", sweep.limit, "run only the first N cases of the grid")->check(CLI::Range(1, 100000));
  sweep_cmd->add_option("--jobs", sweep.jobs, "cases at once (default 1)")->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--threads", sweep.threads, "OpenMP threads per case (default: cores / jobs; 1 per MPI rank)")
      ->check(CLI::Range(1, 1024));
  sweep_cmd->add_option("--reuse-from", sweep.reuse,
                        "another sweep's directory: a case that finished there with the same preset is taken over "
                        "(hard-linked), not run again (repeatable)");
  sweep_cmd->add_flag("--vtu", sweep.vtu, "also write every case's VTU snapshots");
  sweep_cmd->add_flag("--quiet", sweep.quiet, "no progress lines");

  flumelab::PlotSweepOptions plot_sweep;
  auto* plot_sweep_cmd = app.add_subcommand("plot-sweep", "the paper's figures 7-9 from a sweep directory (PNG)");
  plot_sweep_cmd->add_option("dir", plot_sweep.directory, "sweep directory (with results.csv and cases/)")->required();
  plot_sweep_cmd->add_option("--width", plot_sweep.width, "chart width in pixels")->check(CLI::Range(320, 8192));
  plot_sweep_cmd->add_option("--height", plot_sweep.height, "chart height in pixels")->check(CLI::Range(240, 8192));

  flumelab::RenderOptions render;
  auto* render_cmd = app.add_subcommand("render", "render frames of a finished run from its VTU snapshots");
  render_cmd->add_option("run_dir", render.run_directory, "run directory (with run.pvd and vtu/)")->required();
  std::vector<std::string> render_styles = flumelab::frame_style_words();
  render_styles.push_back("all");
  render_cmd->add_option("--style", render.style, flumelab::frame_style_list(", ") + " or all")
      ->check(CLI::IsMember(render_styles));
  render_cmd->add_option("--width", render.width, "picture width in pixels (default: the preset's picture.width_px)")
      ->check(CLI::Range(64, 8192));
  render_cmd->add_option("--height", render.height, "picture height in pixels (default: the preset's picture.height_px)")
      ->check(CLI::Range(64, 8192));
  render_cmd->add_option("--colormap", render.colormap,
                         "viridis, jet, coolwarm or greys (default: the preset's picture.colormap)");
  render_cmd->add_flag("--smooth", render.smooth,
                       "draw the SPH-interpolated pressure field on a grid (default: the preset's picture.pressure_field)");
  render_cmd->add_flag("--mp4", render.mp4, "assemble the frames into RUN_DIR/frames/<style>.mp4 with ffmpeg");
  render_cmd->add_option("--fps", render.fps, "video frames per second (default: real time)")
      ->check(CLI::Range(0.0, 240.0));

  flumelab::FiguresOptions figures;
  auto* figures_cmd =
      app.add_subcommand("figures", "the paper's figure 10 (fields) and figures 11-12 (velocity lines) of a run");
  figures_cmd->add_option("run_dir", figures.run_directory, "run directory (with preset.toml, run.pvd and probes/)")
      ->required();
  figures_cmd->add_option("--times", figures.times, "figure times in s (default: the preset's picture.figure_times_s)")
      ->delimiter(',');
  figures_cmd->add_option("--width", figures.panel_width, "width of each field picture in pixels")
      ->check(CLI::Range(64, 8192));
  figures_cmd->add_option("--height", figures.panel_height, "height of each field picture in pixels")
      ->check(CLI::Range(64, 8192));
  figures_cmd->add_flag("--quiet", figures.quiet, "no list of files and water levels");

  flumelab::GeometryOptions geometry;
  auto* geometry_cmd = app.add_subcommand("geometry", "the structure as built: porosity, slots, faces; picture and VTU");
  geometry_cmd->add_option("preset", geometry.preset, "preset file (TOML)")->required();
  geometry_cmd->add_option("--out", geometry.out, "directory for geometry.png and boundary.vtu");
  geometry_cmd->add_option("--set", geometry.overrides, "override a preset key (repeatable)");
  geometry_cmd->add_flag("--json", geometry.json, "print one JSON object");
  geometry_cmd->add_option("--width", geometry.width, "picture width in pixels")->check(CLI::Range(64, 8192));
  geometry_cmd->add_option("--height", geometry.height, "picture height in pixels")->check(CLI::Range(64, 8192));

  flumelab::PlotOptions plot;
  auto* plot_cmd = app.add_subcommand("plot", "charts of a run's probe series against linear theory");
  plot_cmd->add_option("run_dir", plot.run_directory, "run directory (with probes/)")->required();
  plot_cmd->add_option("--width", plot.width, "chart width in pixels")->check(CLI::Range(64, 8192));
  plot_cmd->add_option("--height", plot.height, "chart height in pixels")->check(CLI::Range(64, 8192));

  auto* gui_cmd = app.add_subcommand(
      "gui", "the Dear ImGui front end: watch and steer a flume live (flumelab gui --help for its options)");
  gui_cmd->prefix_command();
  gui_cmd->set_help_flag();  // --help goes on to flumelab-gui
  gui_cmd->allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (*run_cmd) {
      run.duration_given = run_duration->count() > 0;
      run.dp_given = run_dp->count() > 0;
      run.checkpoint_every_given = run_checkpoint->count() > 0;
      run.threads_given = run_threads->count() > 0;
      (void)run_out;
      return flumelab::run_command(run);
    }
    if (*bench_cmd) return flumelab::bench_command(bench);
    if (*validate_cmd) return flumelab::validate_command(validate);
    if (*analyze_cmd) return flumelab::analyze_command(analyze);
    if (*export_cmd) return flumelab::export_command(export_options);
    if (*plot_sweep_cmd) return flumelab::plot_sweep_command(plot_sweep);
    if (*figures_cmd) return flumelab::figures_command(figures);
    if (*sweep_cmd) {
      if (sweep.out.empty() && !sweep.list) {
        std::cerr << "flumelab sweep: --out DIR is required (or --list to see the grid)\n";
        return 2;
      }
      return flumelab::sweep_command(sweep);
    }
    if (*render_cmd) return flumelab::render_command(render);
    if (*plot_cmd) return flumelab::plot_command(plot);
    if (*geometry_cmd) return flumelab::geometry_command(geometry);
    if (*gui_cmd) return flumelab::gui_command(gui_cmd->remaining());
  } catch (const std::exception& e) {
    std::cerr << "flumelab: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
