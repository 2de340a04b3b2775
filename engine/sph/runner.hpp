// The one time loop: steps a simulation to its duration, hands every output time to observers
// (probes, writers, renderers) and reports progress (simulated time, steps/s, ETA).
#pragma once
#include "engine/sph/run_control.hpp"
#include "engine/sph/simulation.hpp"

#include <vector>

namespace flumelab {

struct ProgressInfo {
  Real time = 0.0;
  Real duration = 0.0;
  long long steps = 0;
  Real dt = 0.0;
  double wall_seconds = 0.0;
  double steps_per_second = 0.0;
  double eta_seconds = 0.0;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Called at t = 0 and at every output time, with derived state refreshed.
  virtual void on_output(const Simulation& /*simulation*/, int /*output_index*/) {}
  virtual void on_progress(const ProgressInfo& /*progress*/) {}
  // Called after every step (after on_output when the step ended on an output time), with the
  // state as the step left it (derived fields are refreshed only at outputs): for live views that
  // copy the particles now and then. Must not change the simulation.
  virtual void on_step(const Simulation& /*simulation*/) {}
  virtual void on_finish(const Simulation& /*simulation*/) {}
  // The run stopped between two steps because a stop was requested (a signal); `last_output` is the
  // index of the last output the observers saw.
  virtual void on_interrupt(const Simulation& /*simulation*/, int /*last_output*/) {}
};

struct RunSummary {
  long long steps = 0;
  int outputs = 0;
  double wall_seconds = 0.0;
  Real simulated_seconds = 0.0;
  bool interrupted = false;   // stopped on request before the duration
  int last_output = 0;        // index of the last output
};

class Runner {
 public:
  Runner(Simulation& simulation, Real duration, Real output_interval, double progress_interval_seconds = 1.0);
  void add_observer(RunObserver& observer) { observers_.push_back(&observer); }
  // Asked before every step: pause, single steps and stop from another thread; a stop ends the run
  // there (on_interrupt).
  void set_control(RunControl* control) { control_ = control; }
  // Runs to the duration, from the simulation's time (a restored one continues after the last
  // output at or before it; output 0 is only made at t = 0). Throws SimulationFailure when a guard
  // trips (after telling observers).
  RunSummary run();

 private:
  Simulation& simulation_;
  Real duration_;
  Real output_interval_;
  double progress_interval_;
  std::vector<RunObserver*> observers_;
  RunControl* control_ = nullptr;
};

}  // namespace flumelab
