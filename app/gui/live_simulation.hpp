// A case run on a worker thread for the GUI: built, stepped, paused and stopped from the interface
// thread, with copies of the particles and the probe series it can read at any moment.
#pragma once
#include "app/case/case_config.hpp"
#include "app/case/probe_series.hpp"

#include "engine/sph/run_control.hpp"

#include "render/field_snapshot.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flumelab {

enum class LivePhase { building, running, paused, finished, stopped, failed };
const char* live_phase_name(LivePhase phase);

struct LiveStatus {
  LivePhase phase = LivePhase::building;
  double time = 0.0;             // s simulated
  double duration = 0.0;         // s, the preset's time.duration_s
  long long steps = 0;
  double last_dt = 0.0;          // s
  double steps_per_second = 0.0; // over the last second or so of wall time
  double eta_seconds = 0.0;      // at that rate, to the duration
  std::size_t particles = 0, fluid = 0;
  std::string message;           // why it failed, or what it is building
};

// Starts building the case at once on its own thread; the run starts paused when `start_paused`.
// Every method may be called from any thread. The destructor stops the run between two steps and
// waits for the worker.
class LiveSimulation {
 public:
  LiveSimulation(const CaseConfig& config, int threads, bool start_paused = false);
  // From a run's checkpoint ("" for t = 0: the constructor above) (RUN_DIR/checkpoint.h5, the case its preset as run, `config` being
  // resume_config(RUN_DIR)): the state as it was saved, the probe tables prefilled with the run's
  // series up to the checkpoint's time. The run directory is only read.
  LiveSimulation(const CaseConfig& config, const std::string& run_directory, int threads, bool start_paused = false);
  ~LiveSimulation();
  LiveSimulation(const LiveSimulation&) = delete;
  LiveSimulation& operator=(const LiveSimulation&) = delete;

  const CaseConfig& config() const { return config_; }
  void pause() { control_.pause(); }
  void resume() { control_.resume(); }
  void step_once() { control_.step_once(); }   // while paused: one step, and a new snapshot
  void stop() { control_.request_stop(); }
  bool paused() const { return control_.paused(); }

  LiveStatus status() const;
  // The newest copy of the particles (a snapshot is taken after a step at most every
  // `snapshot_interval_s` of wall time, and after every single step), or null before the first.
  // `generation` grows with every new copy.
  std::shared_ptr<const FieldSnapshot> snapshot(std::uint64_t* generation = nullptr) const;
  // A copy of one probe table as recorded so far ("wave_gauges", "pressure", "velocity",
  // "wavemaker"), names with units as in probes/<kind>.csv; empty when the case has none.
  ProbeSeries probe_series(const std::string& kind) const;
  std::vector<std::string> probe_kinds() const;
  // Blocks until the run has finished, stopped or failed.
  void wait();

  // Wall time between two copies of the particles while the run goes on.
  static constexpr double snapshot_interval_s = 0.05;

 private:
  class Tap;
  void work(int threads);
  void prefill_probe_tables(double time);

  CaseConfig config_;
  std::string run_directory_;  // the run whose checkpoint the state starts from ("" for t = 0)
  RunControl control_;
  mutable std::mutex mutex_;
  LiveStatus status_;
  std::shared_ptr<const FieldSnapshot> snapshot_;
  std::uint64_t generation_ = 0;
  std::vector<std::pair<std::string, ProbeSeries>> tables_;
  std::thread worker_;
};

}  // namespace flumelab
