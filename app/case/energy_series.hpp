// Observers of a run: the energy budget as a CSV time series, and the progress line.
#pragma once
#include "app/case/flume_case.hpp"
#include "app/case/progress_line.hpp"
#include "app/case/run_file.hpp"

#include "engine/sph/runner.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace flumelab {

// energy.csv: time and every term of the energy budget, one row per output, and two invariants:
// the water's area under the free surface (every water body, between its walls and the paddle) and
// the particles' volume sum m/rho; then the density filter's and the shifting's energy jumps.
// `append`: a resumed run adds rows to the file as it is (no header). With a run file the rows also
// go to its /energy table.
class EnergySeriesWriter : public RunObserver {
 public:
  EnergySeriesWriter(const std::string& path, const FlumeCase& flume, bool append = false,
                     RunFileWriter* run_file = nullptr);
  void on_output(const Simulation& simulation, int output_index) override;

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<std::size_t> columns_;  // which of the known columns this file has, in its order
  const FlumeCase& flume_;
  RunFileWriter* run_file_ = nullptr;
};

// The names of energy.csv's columns after time_s, in the order a new file has them.
const std::vector<std::string>& energy_column_names();

// Which of those columns (their indices) an energy.csv with this header line holds, in its order:
// a resumed run appends rows to its file as it is, so that a run begun by an earlier version, with
// fewer columns, goes on with its own table. A header that does not begin with time_s (an empty
// file) gets every column; a column this version does not know is an error naming `path`.
std::vector<std::size_t> energy_column_selection(const std::string& header, const std::string& path);

// The water's area under the free surface (m^2 per metre of width): every water body between its
// walls, the open flume from the paddle's present position.
double case_water_area(const FlumeCase& flume);

// One line on stderr, rewritten in place: simulated time / total, steps/s, ETA, dt.
class ProgressPrinter : public RunObserver {
 public:
  void on_progress(const ProgressInfo& progress) override;
  void on_finish(const Simulation& simulation) override;
  // Ends a terminal's progress line before an error message (nothing in a log file).
  void end_line() { line_.finish(); }

 private:
  ProgressLine line_;
};

}  // namespace flumelab
