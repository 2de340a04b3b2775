// RUN_DIR/run.h5, the run's data in one HDF5 tree:
//   /meta                 preset as run, flumelab version and git revision, units, the case's
//                         linear-theory values, the structure's realised walls
//   /probes/<kind>        time (s) and values (rows x columns) with column names and units
//   /energy               the energy budget's series, as a probe table
//   /snapshots/<index>    positions and particle fields of every snapshot (compressed), each in
//                         RUN_DIR/snapshots/<index>.h5 and linked here (HDF5 external links)
//   /analysis             K_r, H_I and pressure extremes once `analyze` has run
//   /checkpoint           the whole state (RUN_DIR/checkpoint.h5, linked here)
// run.h5 is written aside and renamed into place at every flush, so after a kill at any moment it
// is the whole file of the last flush; the snapshots and the checkpoint are written the same way.
// RUN_DIR/run.xdmf describes the snapshots for ParaView's XDMF reader.
#pragma once
#include "app/case/flume_case.hpp"
#include "app/case/probe_series.hpp"

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace flumelab {

// The version and source revision this binary was built from.
std::string flumelab_version();
std::string flumelab_git_revision();

// One table of a run file: column names and units, and its rows.
struct RunTable {
  std::vector<std::string> columns;  // without time
  std::vector<std::string> units;
  std::vector<double> time;
  std::vector<std::vector<double>> rows;
};

struct RunSnapshotEntry {
  int index = 0;
  double time = 0.0;
  std::size_t particles = 0;
};

class RunFileWriter : public ProbeSeriesSink {
 public:
  // A new run file for `flume` in `run_directory` (nothing is written before the first flush).
  RunFileWriter(std::string run_directory, const FlumeCase& flume, std::string preset_text,
                double flush_interval_seconds = 2.0);

  // ProbeSeriesSink: /probes/<kind>.
  void begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) override;
  void write_row(const std::string& kind, double time, const std::vector<double>& values) override;
  // Any table by its path in the file ("/energy").
  void begin_series(const std::string& path, const std::vector<std::string>& columns, const std::vector<std::string>& units);
  void append(const std::string& path, double time, const std::vector<double>& values);

  // RUN_DIR/snapshots/<index>.h5 (aside, renamed) with every non-scratch field of the table.
  void write_snapshot(const Simulation& simulation, int index);
  // /checkpoint links to RUN_DIR/checkpoint.h5 from the next flush on.
  void link_checkpoint() { checkpoint_linked_ = true; }

  // Rewrites run.h5 (aside, fsync, rename) and run.xdmf when `force` or the flush interval has
  // passed. Returns whether it wrote.
  bool flush(bool force);

  // Resume: keeps the first `rows` rows of every table and the snapshots up to `last_snapshot`
  // from the run.h5 already in the directory (tables begun since keep their columns).
  void resume(std::size_t rows, int last_snapshot);

  double milliseconds_flushing() const { return flush_ms_; }
  double milliseconds_snapshots() const { return snapshot_ms_; }
  std::uintmax_t snapshot_bytes() const { return snapshot_bytes_; }
  const std::vector<RunSnapshotEntry>& snapshots() const { return snapshots_; }

 private:
  void write_file(const std::string& path) const;
  void write_xdmf(const std::string& path) const;
  std::string run_directory_;
  const FlumeCase& flume_;
  std::string preset_text_;
  double flush_interval_;
  std::vector<std::string> order_;            // tables in the order they began
  std::map<std::string, RunTable> tables_;
  std::vector<RunSnapshotEntry> snapshots_;
  bool checkpoint_linked_ = false;
  std::chrono::steady_clock::time_point last_flush_;
  bool flushed_once_ = false;
  double flush_ms_ = 0.0, snapshot_ms_ = 0.0;
  std::uintmax_t snapshot_bytes_ = 0;
};

// Writes each snapshot (every `stride`-th output) into the run file and flushes it now and then.
class RunFileOutput : public RunObserver {
 public:
  RunFileOutput(RunFileWriter& file, int stride) : file_(file), stride_(stride < 1 ? 1 : stride) {}
  void on_output(const Simulation& simulation, int output_index) override;
  void on_finish(const Simulation& simulation) override;

 private:
  RunFileWriter& file_;
  int stride_;
};

// Reading a run's data: run.h5 where it is, else the CSV files (runs of earlier versions).
class RunReader {
 public:
  explicit RunReader(std::string run_directory);
  bool has_run_file() const { return has_h5_; }
  // The probe table of a kind ("wave_gauges", "pressure", "velocity", "wavemaker") as ProbeSeries
  // (column 0 time_s); throws naming the file when it is missing.
  ProbeSeries probe_series(const std::string& kind) const;
  bool has_probe_table(const std::string& kind) const;
  std::string preset_text() const;
  std::vector<RunSnapshotEntry> snapshots() const;
  std::string path() const;

 private:
  std::string run_directory_;
  bool has_h5_ = false;
};

// The one way the commands read a run's series: RunReader's probe table of `kind` ("wave_gauges",
// "pressure", "velocity", "wavemaker", "energy"), from run.h5 where it is, else the CSV file.
ProbeSeries read_run_probes(const std::string& run_directory, const std::string& kind);
bool has_run_probes(const std::string& run_directory, const std::string& kind);

// One self-contained HDF5 file with everything run.h5 links (the snapshots and the checkpoint
// copied in): the run as a single file to share. Written aside and renamed; returns its bytes.
std::uintmax_t export_packed_h5(const std::string& run_directory, const std::string& path);

// RUN_DIR/probes/<kind>.csv for every probe table of run.h5 (and energy.csv). Returns the files.
std::vector<std::string> export_probe_csv(const std::string& run_directory);

}  // namespace flumelab

namespace flumelab {

struct ReflectionReport;

// Writes the report into RUN_DIR/run.h5 as /analysis (replacing an earlier one; the file is
// rewritten aside and renamed). Returns false when the run has no run.h5.
bool write_run_analysis(const std::string& run_directory, const ReflectionReport& report);

}  // namespace flumelab
