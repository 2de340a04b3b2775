// The time loop of a run with outputs at fixed simulated-time intervals.
#include "engine/sph/runner.hpp"

#include <chrono>
#include <cmath>

namespace flumelab {

Runner::Runner(Simulation& simulation, Real duration, Real output_interval, double progress_interval_seconds)
    : simulation_(simulation), duration_(duration), output_interval_(output_interval),
      progress_interval_(progress_interval_seconds) {}

RunSummary Runner::run() {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_report = start;
  const long long first_step = simulation_.step_count();
  const Real first_time = simulation_.time();
  // Outputs fall on whole multiples of the interval (also after a resume, from any step).
  const Real tolerance = 1e-9 * output_interval_;
  int index = static_cast<int>(std::floor((first_time + tolerance) / output_interval_));
  if (first_time <= tolerance && simulation_.step_count() == 0)
    for (auto* o : observers_) o->on_output(simulation_, 0);
  RunSummary summary;
  auto progress = [&](bool force) {
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_report).count();
    if (!force && since < progress_interval_) return;
    last_report = now;
    ProgressInfo info;
    info.time = simulation_.time();
    info.duration = duration_;
    info.steps = simulation_.step_count();
    info.dt = simulation_.last_dt();
    info.wall_seconds = std::chrono::duration<double>(now - start).count();
    const long long done = info.steps - first_step;
    info.steps_per_second = info.wall_seconds > 0.0 ? done / info.wall_seconds : 0.0;
    const Real simulated = info.time - first_time;
    info.eta_seconds = simulated > 0.0 ? info.wall_seconds * (duration_ - info.time) / simulated : 0.0;
    for (auto* o : observers_) o->on_progress(info);
  };
  while (simulation_.time() < duration_ - tolerance) {
    if (control_ && !control_->before_step()) {
      summary.interrupted = true;
      break;
    }
    const Real next_output = std::min(duration_, (index + 1) * output_interval_);
    simulation_.step(next_output);
    if (simulation_.time() >= next_output - tolerance) {
      ++index;
      simulation_.refresh_derived_state();
      for (auto* o : observers_) o->on_output(simulation_, index);
      ++summary.outputs;
    }
    for (auto* o : observers_) o->on_step(simulation_);
    progress(false);
  }
  progress(true);
  summary.last_output = index;
  if (summary.interrupted) {
    for (auto* o : observers_) o->on_interrupt(simulation_, index);
    summary.steps = simulation_.step_count() - first_step;
    summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    summary.simulated_seconds = simulation_.time() - first_time;
    return summary;
  }
  for (auto* o : observers_) o->on_finish(simulation_);
  summary.steps = simulation_.step_count() - first_step;
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  summary.simulated_seconds = simulation_.time() - first_time;
  return summary;
}

}  // namespace flumelab
