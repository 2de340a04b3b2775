// SIGINT and SIGTERM as a request to stop a run between two steps: the signals are blocked in every
// thread and one watcher thread waits for them (sigtimedwait) and asks the run's RunControl to
// stop, so no handler runs inside the solver and no global state is needed.
#pragma once
#include "engine/sph/run_control.hpp"

#include <atomic>
#include <thread>

namespace flumelab {

class StopSignals {
 public:
  // Blocks SIGINT and SIGTERM in this thread (and the threads it starts later: construct it before
  // OpenMP starts its threads) and starts the watcher.
  explicit StopSignals(RunControl& control);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  int signal_number() const { return signal_.load(); }

 private:
  RunControl& control_;
  std::atomic<bool> done_{false};
  std::atomic<int> signal_{0};
  std::thread watcher_;
};

}  // namespace flumelab
