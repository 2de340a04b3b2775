// The subcommands of the flumelab executable. Each returns the process exit code:
// 0 success, 1 a failed run (instability, I/O, failed validation), 2 bad input.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace flumelab {

struct RunOptions {
  std::string preset;
  std::string out;
  std::string resume;       // --resume RUN_DIR: continue that run from its checkpoint
  std::vector<std::string> overrides;   // --set KEY=VALUE, through the parameter table
  double duration = -1.0;   // with duration_given: time.duration_s (range-checked like the preset's)
  bool duration_given = false;
  double dp = -1.0;         // with dp_given: sph.dp_m
  bool dp_given = false;
  double checkpoint_every = 0.0;  // with checkpoint_every_given: time.checkpoint_interval_s
  bool checkpoint_every_given = false;
  int threads = 0;          // 0: OpenMP default (a given --threads must be >= 1)
  bool threads_given = false;
  std::string threads_file; // --threads-file FILE: the thread count read again from FILE at every output
  bool quiet = false;
  bool overwrite = false;
  bool no_vtu = false;      // VTU snapshots (vtu/, run.pvd) are written unless set
  bool render = false;      // also render frames/ (pressure, velocity, panel, wave_pressure PNGs) during the run
};
int run_command(const RunOptions& options);

// `flumelab render RUN_DIR`: frames/ again from the saved vtu/ snapshots; --mp4 through ffmpeg.
// Exit 0 ok, 1 I/O failure (or ffmpeg failed), 2 bad input (no run directory, no vtu, no ffmpeg).
struct RenderOptions {
  std::string run_directory;
  std::string style = "all";      // pressure | velocity | panel | all
  int width = 0;                  // 0: the preset's picture.width_px (default 1280)
  int height = 0;                 // 0: the preset's picture.height_px (default 720)
  std::string colormap;           // empty: the preset's picture.colormap (default viridis)
  bool smooth = false;            // SPH-interpolated pressure field (else the preset's picture.pressure_field)
  bool mp4 = false;
  double fps = 0.0;               // frames per second of the video; 0: real time (clamped to 1..60)
};
int render_command(const RenderOptions& options);

// `flumelab figures RUN_DIR`: RUN_DIR/figures/ with the paper's figure 10 (total pressure, wave
// pressure and velocity around the structure, a row per figure time: figure10.png and each panel
// alone) and figures 11-12 (u and w against height on each velocity line: velocity_<probe>.png and
// .csv). Exit 0 ok, 1 I/O failure, 2 bad input (no preset.toml, no figure times, a time that is not
// a snapshot).
struct FiguresOptions {
  std::string run_directory;
  std::vector<double> times;      // empty: the preset's picture.figure_times_s
  int panel_width = 960;          // pixels of each field picture
  int panel_height = 640;
  int chart_width = 640;          // pixels of each velocity chart
  int chart_height = 720;
  bool quiet = false;             // no list of files and water levels
};
int figures_command(const FiguresOptions& options);

// `flumelab plot RUN_DIR`: plots/ with every probe's time series and the linear theory where it applies.
struct PlotOptions {
  std::string run_directory;
  int width = 1280;
  int height = 720;
  bool quiet = false;   // no list of written files on standard output
  // The fully nonlinear maximum wave pressure (height above the bed m, Pa) when the caller has it
  // already (validate); heights not listed are computed (a tuned tank, about 40 s).
  std::vector<std::pair<double, double>> nonlinear_wall_pressure;
};
int plot_command(const PlotOptions& options);

struct BenchOptions {
  double dp = -1.0;         // < 0: 0.01 m for the still-water flume, the preset's dp_m for a preset
  std::string preset;       // empty: the built-in still-water flume
  std::vector<std::string> overrides;   // --set KEY=VALUE
  int steps = 200;
  int threads = 0;
  bool json = false;
  bool scaling = false;     // the still-water flume from 10^4 to 10^6 particles
  double after_s = 0.0;     // simulated seconds run (untimed) before the timed steps
  bool render = false;      // time the frame renderer instead of the step
};
int bench_command(const BenchOptions& options);

struct ValidateOptions {
  bool full = false;
  // "flumelab": the validated settings (the presets as shipped); "paper": the paper's exact
  // configuration (CSPM in both equations, Monaghan alpha = 0.01, no particle shifting).
  std::string method = "flumelab";
  std::vector<std::string> overrides;   // --set KEY=VALUE applied to every case's preset
  // Cases to run: "hydrostatic", "dam-break", "progressive-wave", "standing-wave", "wall-pressure";
  // empty runs them all.
  std::vector<std::string> cases;
  // Measure a finished wave-case run already in its run directory when its preset.toml is exactly
  // the preset the validation would run, instead of running it again.
  bool reuse = false;
  std::string work_directory = "runs/validate";  // run directories of the wave cases
  bool json = false;
  bool quiet = false;
  int threads = 0;
};
int validate_command(const ValidateOptions& options);

struct AnalyzeOptions {
  std::string run_directory;
  bool json = false;
  int periods_per_window = 0;  // --windows N: the time-resolved separation (0: off)
};
int analyze_command(const AnalyzeOptions& options);

// `flumelab export RUN_DIR --csv`: run.h5's tables as RUN_DIR/probes/*.csv and energy.csv;
// `--h5 FILE`: the run as one self-contained HDF5 file.
// Exit 0 ok, 1 I/O failure, 2 bad input (no run.h5, nothing asked for).
struct ExportOptions {
  std::string run_directory;
  bool csv = false;
  std::string h5;   // --h5 FILE: one self-contained HDF5 file (snapshots and checkpoint copied in)
  bool quiet = false;
};
int export_command(const ExportOptions& options);

// `flumelab geometry PRESET`: the built structure as a picture (PNG) and boundary.vtu in --out, and
// per wall the requested and realised porosity, slot count and slot height (--json: one object).
struct GeometryOptions {
  std::string preset;
  std::string out;                       // empty: no files, only the table
  std::vector<std::string> overrides;    // --set KEY=VALUE
  bool json = false;
  int width = 1280;
  int height = 720;
};
int geometry_command(const GeometryOptions& options);

// `flumelab sweep FILE --out DIR`: every case of a sweep file's grid as a run in DIR/cases/,
// `jobs` at a time (or one per MPI rank under mpirun), finished cases skipped, failed ones recorded;
// DIR/results.csv one row per case. Exit 0 all finished, 1 a case failed or interrupted, 2 bad input.
struct SweepOptions {
  std::string file;
  std::string out;
  double dp = -1.0;                      // > 0: every case's sph.dp_m
  double duration = -1.0;                // >= 0: every case's time.duration_s
  std::vector<std::string> overrides;    // --set KEY=VALUE for every case (after the axes)
  int limit = 0;                         // > 0: only the first N cases
  int jobs = 1;                          // cases at once (child processes)
  int threads = 0;                       // per case (0: cores / jobs; 1 under MPI)
  std::vector<std::string> reuse;        // --reuse-from DIR: other sweeps' finished cases taken where the preset is the same
  bool vtu = false;                      // VTU snapshots for every case (off: probes only)
  bool list = false;                     // print the grid (and the design model's K_r), run nothing
  bool quiet = false;
};
int sweep_command(const SweepOptions& options);

// `flumelab plot-sweep DIR`: DIR/plots/ with the paper's figure 7 (still-water-level pressure
// against time, one curve per case), figure 8 (its extremes against H/L and d/L) and figure 9 (K_r
// against B/L and d/L, the design model's curve beside it), each where the sweep varies the axis.
struct PlotSweepOptions {
  std::string directory;
  int width = 1280;
  int height = 720;
};
int plot_sweep_command(const PlotSweepOptions& options);

// `flumelab gui ARGS`: replaces this process by flumelab-gui ARGS (exit 2 when the build has none).
int gui_command(const std::vector<std::string>& arguments);

}  // namespace flumelab
