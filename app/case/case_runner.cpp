// One case into a run directory, new or resumed from its checkpoint.
#include "app/case/case_runner.hpp"

#include "app/case/checkpoint_file.hpp"
#include "app/case/energy_series.hpp"
#include "app/case/parameters.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/quoted_text.hpp"
#include "app/case/run_file.hpp"
#include "app/case/thread_count_file.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace flumelab {

namespace fs = std::filesystem;

int apply_thread_count(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Writes the whole state every `interval` simulated seconds, at the end and when the run is
// interrupted; run.h5 is flushed first, so the probe rows up to the checkpoint are on disk with it.
class Checkpointer : public RunObserver {
 public:
  // `earlier_wall_s`: the wall time of the run's earlier parts (0 for a new run, negative: unknown).
  Checkpointer(std::string path, RunFileWriter& run_file, std::string preset_text, double interval, double start_time,
               int start_output, double earlier_wall_s)
      : path_(std::move(path)), run_file_(run_file), preset_text_(std::move(preset_text)), interval_(interval),
        last_output_(start_output), earlier_wall_s_(earlier_wall_s), start_(std::chrono::steady_clock::now()) {
    next_ = interval_ > 0.0 ? (std::floor(start_time / interval_ + 1e-9) + 1.0) * interval_ : 0.0;
  }
  void on_output(const Simulation& simulation, int output_index) override {
    last_output_ = output_index;
    if (interval_ > 0.0 && simulation.time() >= next_ - 1e-9 * interval_) {
      write(simulation);
      while (next_ <= simulation.time() + 1e-9 * interval_) next_ += interval_;
    }
  }
  void on_finish(const Simulation& simulation) override {
    if (!written_at_end(simulation)) write(simulation);
  }
  void on_interrupt(const Simulation& simulation, int last_output) override {
    last_output_ = last_output;
    write(simulation);
  }
  int count() const { return count_; }
  double milliseconds() const { return milliseconds_; }
  std::uintmax_t bytes() const { return bytes_; }

 private:
  bool written_at_end(const Simulation& simulation) const { return count_ > 0 && last_steps_ == simulation.step_count(); }
  void write(const Simulation& simulation) {
    const auto start = std::chrono::steady_clock::now();
    run_file_.link_checkpoint();
    run_file_.flush(true);
    const double wall = earlier_wall_s_ < 0.0 ? -1.0 : earlier_wall_s_ + seconds_since(start_);
    bytes_ = write_checkpoint(path_, simulation,
                              {simulation.time(), simulation.step_count(), last_output_, preset_text_, wall});
    milliseconds_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++count_;
    last_steps_ = simulation.step_count();
  }
  std::string path_;
  RunFileWriter& run_file_;
  std::string preset_text_;
  double interval_;
  double next_ = 0.0;
  int last_output_ = 0;
  int count_ = 0;
  long long last_steps_ = -1;
  double milliseconds_ = 0.0;
  std::uintmax_t bytes_ = 0;
  double earlier_wall_s_;
  std::chrono::steady_clock::time_point start_;
};

// Keeps the header and the first `rows` rows of a CSV series (written aside, renamed): the rows of
// a killed run after its checkpoint, or a half-written last line, go.
void keep_csv_rows(const std::string& path, std::size_t rows) {
  if (!fs::is_regular_file(path)) return;
  std::ifstream in(path);
  std::ostringstream kept;
  std::string line;
  std::size_t count = 0;
  if (std::getline(in, line)) kept << line << '\n';
  while (count < rows && std::getline(in, line)) {
    if (in.eof()) break;  // a line without its newline was cut by the kill
    kept << line << '\n';
    ++count;
  }
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << kept.str();
    out.flush();
    if (!out) throw std::runtime_error(temporary + ": cannot be written (a full disk?)");
  }
  commit_file(temporary, path);
}

// Snapshot files of a killed run after the checkpoint (the resumed run writes its own).
void remove_snapshots_after(const std::string& run_directory, int last_snapshot) {
  const fs::path folder = fs::path(run_directory) / "snapshots";
  std::error_code error;
  if (!fs::is_directory(folder, error)) return;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() == ".tmp" || (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem[0])) &&
                                              std::stoi(stem) > last_snapshot))
      fs::remove(entry.path(), error);
  }
}

void write_summary_json(const RunDirectory& directory, const CaseConfig& config, const Simulation& simulation,
                        const PistonWavemaker* paddle, const CaseRunResult& result, int threads,
                        const ResumePoint* resume, RunOutputs* outputs) {
  const bool resumed = resume != nullptr;
  const auto& faces = simulation.solid_faces();
  const std::string path = directory.file("summary.json");
  std::ofstream out(path);
  out << "{\"particles\": " << result.particles << ", \"fluid\": " << result.fluid << ", \"boundary\": " << result.boundary
      << ", \"steps\": " << result.summary.steps << ", \"sim_s\": " << result.summary.simulated_seconds
      << ", \"wall_s\": " << result.summary.wall_seconds << ", \"outputs\": " << result.summary.outputs
      << ", \"threads\": " << threads << ", \"scheme\": \"" << choice_name("sph.scheme", config)
      << "\", \"last_dt\": " << result.last_dt << ", \"resumed\": " << (resumed ? "true" : "false")
      << ", \"total_steps\": " << simulation.step_count() << ", \"end_time_s\": " << simulation.time();
  // The whole run's wall time, its earlier parts included (left out where a resumed checkpoint
  // did not record them).
  if (!resumed || resume->wall_seconds >= 0.0)
    out << ", \"total_wall_s\": " << (resumed ? resume->wall_seconds : 0.0) + result.summary.wall_seconds;
  out
      << ", \"checkpoints\": " << result.checkpoints << ", \"checkpoint_ms\": " << result.checkpoint_ms
      << ", \"checkpoint_bytes\": " << result.checkpoint_bytes << ", \"run_h5_ms\": " << result.run_file_ms
      << ", \"h5_snapshot_ms\": " << result.snapshot_ms << ", \"h5_snapshot_bytes\": " << result.snapshot_bytes;
  // How often fluid was found behind a solid face and put back (0 in a sound run).
  if (!faces.empty()) {
    out << ", \"particles_returned\": {";
    for (std::size_t f = 0; f < faces.size(); ++f)
      out << (f ? ", " : "") << quoted_string(faces[f].name) << ": " << simulation.face_returns()[f];
    out << "}";
  }
  // The absorber's calibrated transfer: the paddle's real wave at its gauge against the target's
  // (design frequency; phase positive when the wave arrives late).
  if (paddle && paddle->calibrated())
    out << ", \"paddle_transfer\": {\"amplitude\": " << std::abs(paddle->transfer())
        << ", \"phase_deg\": " << std::arg(paddle->transfer()) * 180.0 / M_PI << "}";
  if (outputs) outputs->write_summary(out);
  out << "}\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
}

// The failure goes into status.json where the disk still takes it; the failure itself is what the
// caller reports.
void write_failure_status(const RunDirectory& directory, const std::string& message) {
  try {
    directory.write_status("failed", message);
  } catch (const std::exception&) {
  }
}

CaseRunResult run_in_directory(const CaseConfig& config, const RunDirectory& directory, const CaseRunOptions& options,
                               const ResumePoint* resume) {
  directory.write_preset(config);
  directory.write_status("running", resume ? "resumed" : "");
  for (const auto& w : config_warnings(config))
    std::fprintf(stderr, "warning: key '%s': %s\n", w.key.c_str(), w.message.c_str());

  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const std::string checkpoint_path = directory.file("checkpoint.h5");
  if (resume) read_checkpoint(checkpoint_path, simulation);
  if (!options.quiet) {
    std::fprintf(stderr, "flumelab run %s: %zu particles (%zu fluid, %zu boundary), h = %.4g m, c0 = %.4g m/s, %d threads\n",
                 config.case_info.name.c_str(), simulation.particles().size(), simulation.fluid_count(),
                 simulation.boundary_count(), simulation.smoothing_length(), simulation.sound_speed(), options.threads);
    if (resume)
      std::fprintf(stderr, "resuming at t = %.4f s (step %lld) from %s, to %.4f s\n", simulation.time(),
                   simulation.step_count(), checkpoint_path.c_str(), config.time.duration_s);
  }

  const std::string preset_text = write_preset(config);
  RunFileWriter run_file(directory.path(), flume, preset_text);
  const int stride = snapshot_stride(config.time);
  if (resume) {
    const std::size_t rows = static_cast<std::size_t>(resume->last_output) + 1;
    run_file.resume(rows, resume->last_snapshot);
    keep_csv_rows(directory.file("energy.csv"), rows);
    std::error_code error;
    if (fs::is_directory(directory.file("probes"), error))
      for (const auto& entry : fs::directory_iterator(directory.file("probes"), error))
        if (entry.path().extension() == ".csv") keep_csv_rows(entry.path().string(), rows);
    remove_snapshots_after(directory.path(), resume->last_snapshot);
  }

  Runner runner(simulation, config.time.duration_s, config.time.output_interval_s);
  runner.set_control(options.control);
  EnergySeriesWriter energy(directory.file("energy.csv"), flume, resume != nullptr, &run_file);
  CsvProbeSink csv_sink(directory.file("probes"), resume != nullptr);
  TeeProbeSink probe_sink({&csv_sink, &run_file});
  ProbeRecorder probes(flume, probe_sink);
  RunFileOutput run_file_output(run_file, stride);
  const double interval =
      options.checkpoint_interval_s >= 0.0 ? options.checkpoint_interval_s : config.time.checkpoint_interval_s;
  Checkpointer checkpointer(checkpoint_path, run_file, preset_text, interval, simulation.time(),
                            resume ? resume->last_output : 0, resume ? resume->wall_seconds : 0.0);
  ProgressPrinter progress;
  ThreadCountFile thread_count(options.threads_file, options.threads);
  if (!options.threads_file.empty()) runner.add_observer(thread_count);
  runner.add_observer(energy);
  runner.add_observer(probes);
  try {
    if (options.outputs) options.outputs->attach(flume, directory, runner, resume);
  } catch (const std::exception& e) {  // no OSMesa context, unwritable directory
    write_failure_status(directory, e.what());
    throw;
  }
  runner.add_observer(run_file_output);
  runner.add_observer(checkpointer);  // last: the outputs of its time are written before it
  if (!options.quiet) runner.add_observer(progress);
  CaseRunResult result;
  try {
    result.summary = runner.run();
  } catch (const std::exception& e) {  // a guard tripped (SimulationFailure) or an output failed
    progress.end_line();
    try {
      run_file.flush(true);  // the probe rows up to the failure, for a look at what went wrong
    } catch (const std::exception&) {
    }
    write_failure_status(directory, e.what());
    throw;
  }
  result.particles = simulation.particles().size();
  result.fluid = simulation.fluid_count();
  result.boundary = simulation.boundary_count();
  result.last_dt = simulation.last_dt();
  result.end_time = simulation.time();
  result.checkpoints = checkpointer.count();
  result.checkpoint_ms = checkpointer.milliseconds();
  result.checkpoint_bytes = checkpointer.bytes();
  result.run_file_ms = run_file.milliseconds_flushing();
  result.snapshot_ms = run_file.milliseconds_snapshots();
  result.snapshot_bytes = run_file.snapshot_bytes();
  if (result.summary.interrupted) {
    result.interrupted = true;
    std::ostringstream message;
    message << "interrupted at t = " << simulation.time() << " s (step " << simulation.step_count()
            << "); continue with: flumelab run --resume " << directory.path();
    directory.write_status("interrupted", message.str());
    return result;
  }
  write_summary_json(directory, config, simulation, flume.wavemaker(), result, thread_count.threads(), resume,
                     options.outputs);
  directory.write_status("finished", "");
  const auto& faces = simulation.solid_faces();
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (simulation.face_returns()[f] > 0)
      std::fprintf(stderr, "note: %lld times a fluid particle was found among the %s's particles and put back in front "
                           "of it (summary.json: particles_returned)\n",
                   simulation.face_returns()[f], faces[f].name.c_str());
  return result;
}

}  // namespace

CaseRunResult run_case(const CaseConfig& config, const std::string& run_directory, const CaseRunOptions& options) {
  const RunDirectory directory(run_directory, options.overwrite);
  return run_in_directory(config, directory, options, nullptr);
}

CaseRunResult run_case(const CaseConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads, RunOutputs* outputs) {
  CaseRunOptions options;
  options.quiet = quiet;
  options.overwrite = overwrite;
  options.threads = threads;
  options.outputs = outputs;
  return run_case(config, run_directory, options);
}

CaseConfig resume_config(const std::string& run_directory, double duration_s) {
  RunDirectory::existing(run_directory);
  const std::string path = run_directory + "/checkpoint.h5";
  CheckpointInfo info;
  try {
    info = read_checkpoint_info(path);
  } catch (const std::exception& e) {
    throw PresetError(std::string(e.what()) + "; the run cannot be resumed from it");
  }
  CaseConfig config = parse_preset(info.preset_text, path + ":/checkpoint/preset_toml");
  if (duration_s >= 0.0) {
    if (duration_s < info.time)
      throw PresetError(path + ": --duration " + format_number(duration_s) + " s is before the checkpoint's time " +
                        format_number(info.time) + " s; give a duration at or after it");
    config.time.duration_s = duration_s;
    check_config(config, "--duration");
  }
  return config;
}

CaseRunResult resume_case(const CaseConfig& config, const std::string& run_directory, const CaseRunOptions& options) {
  const RunDirectory directory = RunDirectory::existing(run_directory);
  const CheckpointInfo info = read_checkpoint_info(directory.file("checkpoint.h5"));
  ResumePoint point;
  point.time = info.time;
  point.last_output = info.output_index;
  point.last_snapshot = info.output_index / snapshot_stride(config.time);
  point.wall_seconds = info.wall_seconds;
  return run_in_directory(config, directory, options, &point);
}

}  // namespace flumelab
