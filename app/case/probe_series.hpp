// Probe time series of a run: one CSV per probe kind in RUN_DIR/probes/, written through the
// ProbeSeriesSink interface so other formats (HDF5) can take its place.
#pragma once
#include "app/case/flume_case.hpp"
#include "app/case/probe_tables.hpp"
#include "engine/sph/runner.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace flumelab {

// Where probe rows go: one table per probe kind.
class ProbeSeriesSink {
 public:
  virtual ~ProbeSeriesSink() = default;
  virtual void begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) = 0;
  virtual void write_row(const std::string& kind, double time, const std::vector<double>& values) = 0;
};

// probes/<kind>.csv with a header row "time_s,G1_eta_m,..." (names carry the units).
// `append`: a resumed run adds rows to the files as they are (no header).
class CsvProbeSink : public ProbeSeriesSink {
 public:
  explicit CsvProbeSink(std::string directory, bool append = false);
  void begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) override;
  void write_row(const std::string& kind, double time, const std::vector<double>& values) override;

 private:
  std::string directory_;
  bool append_ = false;
  std::vector<std::pair<std::string, std::unique_ptr<std::ofstream>>> files_;
};

// Every row to several sinks (the CSV files and run.h5).
class TeeProbeSink : public ProbeSeriesSink {
 public:
  explicit TeeProbeSink(std::vector<ProbeSeriesSink*> sinks) : sinks_(std::move(sinks)) {}
  void begin_table(const std::string& kind, const std::vector<ProbeColumn>& columns) override {
    for (auto* s : sinks_) s->begin_table(kind, columns);
  }
  void write_row(const std::string& kind, double time, const std::vector<double>& values) override {
    for (auto* s : sinks_) s->write_row(kind, time, values);
  }

 private:
  std::vector<ProbeSeriesSink*> sinks_;
};

// Samples every probe table of the case at each output, and the paddle's record.
class ProbeRecorder : public RunObserver {
 public:
  ProbeRecorder(const FlumeCase& flume, ProbeSeriesSink& sink);
  void on_output(const Simulation& simulation, int output_index) override;

 private:
  std::vector<ProbeTable> tables_;
  const PistonWavemaker* paddle_ = nullptr;   // probes/wavemaker.csv: the piston's record
  ProbeSeriesSink& sink_;
};

// A CSV table read back (for analysis): header names and columns of numbers.
struct ProbeSeries {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;   // columns[0] is time
  const std::vector<double>* column(const std::string& name) const;
};
ProbeSeries read_probe_csv(const std::string& path);

}  // namespace flumelab
