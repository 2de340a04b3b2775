// PNG files encoded on a thread of their own, so that drawing the next picture (or the run's next
// time steps) need not wait for zlib.
#pragma once

#include "render/rgb_image.hpp"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flumelab {

// One worker thread and a fixed number of picture buffers. write() copies the picture (about
// 1 ms for 1280 x 720) and returns; it waits only while every buffer is still being encoded.
// A failed file (unwritable directory, full disk) is reported by the next write() or by
// finish() as std::runtime_error naming the file; later pictures are not written after it.
class BackgroundPngWriter {
 public:
  explicit BackgroundPngWriter(std::size_t buffers = 2);
  ~BackgroundPngWriter();  // waits for the files in progress (errors are dropped; call finish())
  BackgroundPngWriter(const BackgroundPngWriter&) = delete;
  BackgroundPngWriter& operator=(const BackgroundPngWriter&) = delete;

  void write(const RgbaBuffer& picture, const std::string& path);
  // Waits until every file handed over is written; rethrows the first failure.
  void finish();

  std::size_t files_written() const;
  double encode_milliseconds() const;  // time the worker spent encoding and writing

 private:
  struct Job {
    std::vector<std::uint8_t> pixels;
    int width = 0;
    int height = 0;
    std::string path;
  };
  void work();
  void rethrow_failure_locked();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;        // handed over, not yet encoded
  std::vector<Job> free_;        // buffers to reuse
  std::size_t buffers_ = 0;
  std::size_t busy_ = 0;         // jobs in the queue or being encoded
  std::size_t written_ = 0;
  double encode_ms_ = 0.0;
  std::exception_ptr failure_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace flumelab
