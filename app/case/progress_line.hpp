// Progress lines on stderr: rewritten in place on a terminal, one full line every 30 s in a log file.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace flumelab {

class ProgressLine {
 public:
  // `terminal_interval_s`: how often a terminal line is rewritten; a log file gets a line per
  // `log_interval_s` so that a long run's log stays readable.
  explicit ProgressLine(std::FILE* stream = stderr, double terminal_interval_s = 0.0, double log_interval_s = 30.0);
  // Whether a line is due now (the first call always is).
  bool due();
  void print(const std::string& text);
  // Ends the rewritten line on a terminal (once; nothing in a log file).
  void finish();
  bool terminal() const { return terminal_; }

 private:
  std::FILE* stream_;
  bool terminal_;
  double interval_s_;
  bool printed_ = false;
  bool open_ = false;  // a terminal line waits for its end
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace flumelab
