// A thread count that another process may change while a case runs: a sweep gives a running case
// the cores its finished neighbours free. The count is read again at every output; the results do
// not depend on it (every particle's sums run in a fixed order on one thread).
#pragma once
#include "engine/sph/runner.hpp"

#include <string>

namespace flumelab {

// Reads the whole number in `path` at every output and applies it with omp_set_num_threads when it
// changed (a missing, unreadable or out-of-range file keeps the count in use). Each change is
// printed to stderr with the simulated time, so a case's log shows when it widened.
class ThreadCountFile : public RunObserver {
 public:
  ThreadCountFile(std::string path, int threads_in_use);
  void on_output(const Simulation& simulation, int output_index) override;
  int threads() const { return threads_; }
  int changes() const { return changes_; }

  // Writes `threads` to `path` aside and renames it over, so a reader never sees half a number.
  // Returns false if it cannot be written.
  static bool write(const std::string& path, int threads);
  // The count in `path`, or 0 when there is none in 1..4096.
  static int read(const std::string& path);

 private:
  std::string path_;
  int threads_;
  int changes_ = 0;
};

}  // namespace flumelab
