// Control of a running time loop from another thread (a GUI, a signal watcher): pause, single
// steps, resume and stop, all taking effect between two steps.
#pragma once
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace flumelab {

class RunControl {
 public:
  void pause() {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = true;
  }
  void resume() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      paused_ = false;
    }
    changed_.notify_all();
  }
  // While paused: let exactly one more step run, then pause again.
  void step_once() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++single_steps_;
    }
    changed_.notify_all();
  }
  void request_stop() {
    stop_.store(true);
    changed_.notify_all();
  }
  bool stop_requested() const { return stop_.load(); }
  bool paused() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return paused_;
  }
  // True once the runner has finished its step and waits, paused, before the next one: what it
  // reported of that step is then final (a pause asked for during a step takes effect after it).
  bool holding() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return holding_;
  }

  // The runner, between two steps: returns false when the run is to stop; while paused it blocks
  // until resumed, stopped, or given a single step.
  bool before_step() {
    std::unique_lock<std::mutex> lock(mutex_);
    holding_ = true;
    changed_.wait(lock, [this] { return stop_.load() || !paused_ || single_steps_ > 0; });
    holding_ = false;
    if (stop_.load()) return false;
    if (paused_) --single_steps_;
    return true;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool paused_ = false;
  int single_steps_ = 0;
  bool holding_ = false;
  std::atomic<bool> stop_{false};
};

}  // namespace flumelab
