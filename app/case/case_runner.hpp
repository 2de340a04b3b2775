// Runs one case into a run directory: the preset as run, energy and probe series (CSV and
// run.h5), snapshots in run.h5, checkpoints, summary and status; resumes a run from its
// checkpoint to the same bits. Visual outputs (VTU, frames) plug in through RunOutputs, so this
// layer needs no renderer.
#pragma once
#include "app/case/case_config.hpp"
#include "app/case/flume_case.hpp"
#include "app/case/run_directory.hpp"

#include "engine/sph/runner.hpp"

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

namespace flumelab {

// Where a resumed run continues: the checkpoint's time and its last output and snapshot.
struct ResumePoint {
  double time = 0.0;
  int last_output = 0;
  int last_snapshot = 0;
  double wall_seconds = -1.0;  // the run's wall time before the checkpoint (negative: unknown)
};

// Further outputs of a run, made once its case is built.
class RunOutputs {
 public:
  virtual ~RunOutputs() = default;
  // Creates the outputs for this case and adds them to the runner as observers; `resume` (null for
  // a new run) says which of the directory's earlier outputs to keep.
  virtual void attach(const FlumeCase& flume, const RunDirectory& directory, Runner& runner,
                      const ResumePoint* resume) = 0;
  // Extra members of summary.json, each written as `, "key": value`.
  virtual void write_summary(std::ostream& json) const = 0;
};

struct CaseRunOptions {
  bool quiet = false;
  bool overwrite = false;
  int threads = 1;                          // in use (apply_thread_count), for the summary
  double checkpoint_interval_s = -1.0;      // < 0: the preset's time.checkpoint_interval_s
  RunControl* control = nullptr;            // pause, step, stop from another thread (a signal, a GUI)
  std::string threads_file;                 // non-empty: the thread count is read again from it at every output
  RunOutputs* outputs = nullptr;
};

struct CaseRunResult {
  RunSummary summary;
  std::size_t particles = 0, fluid = 0, boundary = 0;
  double last_dt = 0.0;
  bool interrupted = false;
  double end_time = 0.0;               // s: where the simulation stopped
  int checkpoints = 0;
  double checkpoint_ms = 0.0;          // all checkpoints together
  std::uintmax_t checkpoint_bytes = 0;  // of the last one
  double run_file_ms = 0.0, snapshot_ms = 0.0;
  std::uintmax_t snapshot_bytes = 0;
};

// A new run. Throws PresetError (exit 2) when RUN_DIR holds a run and !overwrite or holds files that
// are not a run's, SimulationFailure (exit 1) when a guard trips (status.json then says "failed").
CaseRunResult run_case(const CaseConfig& config, const std::string& run_directory, const CaseRunOptions& options);
CaseRunResult run_case(const CaseConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads, RunOutputs* outputs = nullptr);

// The config of RUN_DIR's checkpoint (the preset as run) with its duration set to `duration_s`
// (< 0: the run's own). Throws PresetError when there is no run or checkpoint.
CaseConfig resume_config(const std::string& run_directory, double duration_s);
// Continues RUN_DIR from its checkpoint to config's duration: the probe series, snapshots and final
// state are bitwise those of an uninterrupted run.
CaseRunResult resume_case(const CaseConfig& config, const std::string& run_directory, const CaseRunOptions& options);

// Applies a thread count (0 keeps the OpenMP default) and returns the count in use.
int apply_thread_count(int threads);

}  // namespace flumelab
