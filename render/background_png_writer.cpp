// PNG files encoded on a worker thread with pooled picture buffers.
#include "render/background_png_writer.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace flumelab {

BackgroundPngWriter::BackgroundPngWriter(std::size_t buffers)
    : buffers_(std::max<std::size_t>(buffers, 1)), worker_([this] { work(); }) {
  // The worker runs only on otherwise idle cores (SCHED_IDLE, Linux): while the simulation's
  // threads have both cores it waits, so encoding never slows the time steps; when every buffer
  // is taken, write() blocks the caller and the encoding gets the caller's core. Without this
  // the worker took CPU from the OpenMP threads, whose barriers then waited for the slowed one.
  sched_param parameters{};
  parameters.sched_priority = 0;
  pthread_setschedparam(worker_.native_handle(), SCHED_IDLE, &parameters);  // best effort
}

BackgroundPngWriter::~BackgroundPngWriter() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return busy_ == 0; });
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundPngWriter::rethrow_failure_locked() {
  if (failure_) std::rethrow_exception(failure_);
}

void BackgroundPngWriter::write(const RgbaBuffer& picture, const std::string& path) {
  if (picture.empty()) throw std::runtime_error("write_png: empty image for " + path);
  Job job;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return busy_ < buffers_ || failure_; });
    rethrow_failure_locked();
    if (!free_.empty()) {
      job = std::move(free_.back());
      free_.pop_back();
    }
    ++busy_;
  }
  const std::size_t bytes = 4 * static_cast<std::size_t>(picture.width) * picture.height;
  job.pixels.assign(picture.pixels, picture.pixels + bytes);
  job.width = picture.width;
  job.height = picture.height;
  job.path = path;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(job));
  }
  changed_.notify_all();
}

void BackgroundPngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return busy_ == 0; });
  rethrow_failure_locked();
}

std::size_t BackgroundPngWriter::files_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

double BackgroundPngWriter::encode_milliseconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return encode_ms_;
}

void BackgroundPngWriter::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr failure;
    bool skipped = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      skipped = static_cast<bool>(failure_);
    }
    if (!skipped) {
      try {
        write_png(RgbaBuffer{job.pixels.data(), job.width, job.height}, job.path);
      } catch (...) {
        failure = std::current_exception();
      }
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (failure && !failure_) failure_ = failure;
      if (!failure && !skipped) ++written_;
      encode_ms_ += ms;
      --busy_;
      free_.push_back(std::move(job));
    }
    changed_.notify_all();
  }
}

}  // namespace flumelab
