// The GUI's case on a worker thread: FlumeCase, Runner and RunControl, with copies for the interface.
#include "app/gui/live_simulation.hpp"

#include "app/case/case_runner.hpp"
#include "app/case/checkpoint_file.hpp"
#include "app/case/run_file.hpp"
#include "app/case/flume_case.hpp"
#include "app/case/preset_file.hpp"
#include "app/visual/case_pictures.hpp"

#include "engine/sph/runner.hpp"

#include <chrono>
#include <exception>

namespace flumelab {

const char* live_phase_name(LivePhase phase) {
  switch (phase) {
    case LivePhase::building: return "building";
    case LivePhase::running: return "running";
    case LivePhase::paused: return "paused";
    case LivePhase::finished: return "finished";
    case LivePhase::stopped: return "stopped";
    case LivePhase::failed: return "failed";
  }
  return "?";
}

// On the worker: takes the probe rows (as a probe sink), the progress and the particle copies.
class LiveSimulation::Tap : public RunObserver, public ProbeSeriesSink {
 public:
  Tap(LiveSimulation& owner, const std::string& title, double still_water_level)
      : owner_(owner), title_(title), still_water_level_(still_water_level) {}

  void begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) override {
    {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      for (const auto& table : owner_.tables_)
        if (table.first == kind) return;  // prefilled from the run this one continues
    }
    ProbeSeries series;
    series.names.push_back("time_s");
    for (const ProbeColumn& column : columns) series.names.push_back(column.name);
    series.columns.resize(series.names.size());
    std::lock_guard<std::mutex> lock(owner_.mutex_);
    owner_.tables_.emplace_back(kind, std::move(series));
  }

  void write_row(const std::string& kind, double time, const std::vector<double>& values) override {
    std::lock_guard<std::mutex> lock(owner_.mutex_);
    for (auto& [name, series] : owner_.tables_) {
      if (name != kind) continue;
      series.columns[0].push_back(time);
      for (std::size_t k = 0; k < values.size() && k + 1 < series.columns.size(); ++k)
        series.columns[k + 1].push_back(values[k]);
    }
  }

  void on_progress(const ProgressInfo& progress) override {
    const double wall = progress.wall_seconds;
    if (wall - last_wall_ >= 0.5 || last_wall_ < 0.0) {
      if (last_wall_ >= 0.0 && wall > last_wall_) {
        rate_steps_ = (progress.steps - last_steps_) / (wall - last_wall_);
        rate_simulated_ = (progress.time - last_time_) / (wall - last_wall_);
      } else {
        rate_steps_ = progress.steps_per_second;
      }
      last_wall_ = wall;
      last_steps_ = progress.steps;
      last_time_ = progress.time;
    }
    std::lock_guard<std::mutex> lock(owner_.mutex_);
    owner_.status_.time = progress.time;
    owner_.status_.steps = progress.steps;
    owner_.status_.last_dt = progress.dt;
    owner_.status_.steps_per_second = rate_steps_;
    owner_.status_.eta_seconds =
        rate_simulated_ > 0.0 ? (progress.duration - progress.time) / rate_simulated_ : progress.eta_seconds;
  }

  void on_step(const Simulation& simulation) override {
    const auto now = std::chrono::steady_clock::now();
    const bool single = owner_.control_.paused();
    if (!single && std::chrono::duration<double>(now - last_copy_).count() < owner_.snapshot_interval_s) return;
    copy(simulation);
    std::lock_guard<std::mutex> lock(owner_.mutex_);
    owner_.status_.time = simulation.time();
    owner_.status_.steps = simulation.step_count();
    owner_.status_.last_dt = simulation.last_dt();
  }

  void copy(const Simulation& simulation) {
    last_copy_ = std::chrono::steady_clock::now();
    auto snapshot = std::make_shared<const FieldSnapshot>(simulation_snapshot(simulation, title_, still_water_level_));
    std::lock_guard<std::mutex> lock(owner_.mutex_);
    owner_.snapshot_ = std::move(snapshot);
    ++owner_.generation_;
  }

 private:
  LiveSimulation& owner_;
  std::string title_;
  double still_water_level_;
  std::chrono::steady_clock::time_point last_copy_{};
  double last_wall_ = -1.0, last_time_ = 0.0, rate_steps_ = 0.0, rate_simulated_ = 0.0;
  long long last_steps_ = 0;
};

LiveSimulation::LiveSimulation(const CaseConfig& config, int threads, bool start_paused)
    : LiveSimulation(config, std::string(), threads, start_paused) {}

LiveSimulation::LiveSimulation(const CaseConfig& config, const std::string& run_directory, int threads,
                               bool start_paused)
    : config_(config), run_directory_(run_directory) {
  status_.duration = config.time.duration_s;
  status_.message = run_directory.empty() ? "building the case" : "loading the checkpoint of " + run_directory;
  if (start_paused) control_.pause();
  worker_ = std::thread([this, threads] { work(threads); });
}

LiveSimulation::~LiveSimulation() {
  control_.request_stop();
  if (worker_.joinable()) worker_.join();
}

void LiveSimulation::wait() {
  if (worker_.joinable()) worker_.join();
}

void LiveSimulation::work(int threads) {
  try {
    apply_thread_count(threads);
    check_config(config_, "the GUI's parameters");  // the problems a preset would report, all of them
    FlumeCase flume(config_);
    Simulation& simulation = flume.simulation();
    if (!run_directory_.empty()) {
      read_checkpoint(run_directory_ + "/checkpoint.h5", simulation);
      prefill_probe_tables(simulation.time());
    }
    Tap tap(*this, case_title(config_), still_water_line(config_));
    ProbeRecorder probes(flume, tap);
    Runner runner(simulation, config_.time.duration_s, config_.time.output_interval_s, 0.25);
    runner.set_control(&control_);
    runner.add_observer(probes);
    runner.add_observer(tap);
    tap.copy(simulation);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      status_.phase = LivePhase::running;
      status_.message.clear();
      status_.particles = simulation.particles().size();
      status_.fluid = simulation.fluid_count();
      status_.time = simulation.time();  // a checkpoint's time and steps
      status_.steps = simulation.step_count();
    }
    const RunSummary summary = runner.run();
    tap.copy(simulation);
    std::lock_guard<std::mutex> lock(mutex_);
    status_.phase = summary.interrupted ? LivePhase::stopped : LivePhase::finished;
    status_.time = simulation.time();
    status_.steps = simulation.step_count();
  } catch (const std::exception& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.phase = LivePhase::failed;
    status_.message = error.what();
  }
}

// The run's own series up to `time` (its last output at or before the checkpoint), so that the
// charts and the running K_r see the whole record; later rows come from this run.
void LiveSimulation::prefill_probe_tables(double time) {
  for (const char* kind : {"wave_gauges", "pressure", "velocity", "wavemaker"}) {
    if (!has_run_probes(run_directory_, kind)) continue;
    ProbeSeries series = read_run_probes(run_directory_, kind);
    if (series.columns.empty()) continue;
    const std::vector<double>& times = series.columns[0];
    std::size_t keep = 0;
    while (keep < times.size() && times[keep] <= time + 1e-9) ++keep;
    for (auto& column : series.columns) column.resize(std::min(column.size(), keep));
    std::lock_guard<std::mutex> lock(mutex_);
    tables_.emplace_back(kind, std::move(series));
  }
}

LiveStatus LiveSimulation::status() const {
  // Paused only once the worker holds between two steps, so the time and step shown are those it
  // stopped at (asked while a step runs, the pause takes effect after that step). Read before the
  // status: the worker wrote that step's status before it began to hold.
  const bool held = control_.holding() && control_.paused();
  std::lock_guard<std::mutex> lock(mutex_);
  LiveStatus status = status_;
  if (status.phase == LivePhase::running && held) status.phase = LivePhase::paused;
  return status;
}

std::shared_ptr<const FieldSnapshot> LiveSimulation::snapshot(std::uint64_t* generation) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (generation) *generation = generation_;
  return snapshot_;
}

ProbeSeries LiveSimulation::probe_series(const std::string& kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, series] : tables_)
    if (name == kind) return series;
  return {};
}

std::vector<std::string> LiveSimulation::probe_kinds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> kinds;
  for (const auto& table : tables_) kinds.push_back(table.first);
  return kinds;
}

}  // namespace flumelab
