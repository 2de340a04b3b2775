// Progress lines on stderr: rewritten in place on a terminal, one full line every 30 s in a log file.
#include "app/case/progress_line.hpp"

#include <unistd.h>

namespace flumelab {

ProgressLine::ProgressLine(std::FILE* stream, double terminal_interval_s, double log_interval_s)
    : stream_(stream), terminal_(isatty(fileno(stream)) != 0),
      interval_s_(terminal_ ? terminal_interval_s : log_interval_s) {}

bool ProgressLine::due() {
  const auto now = std::chrono::steady_clock::now();
  if (printed_ && std::chrono::duration<double>(now - last_).count() < interval_s_) return false;
  last_ = now;
  printed_ = true;
  return true;
}

void ProgressLine::print(const std::string& text) {
  if (terminal_) {
    std::fprintf(stream_, "\r%s   ", text.c_str());
    open_ = true;
  } else {
    std::fprintf(stream_, "%s\n", text.c_str());
  }
  std::fflush(stream_);
}

void ProgressLine::finish() {
  if (open_) std::fprintf(stream_, "\n");
  open_ = false;
}

}  // namespace flumelab
