// Tier 1: progress lines rewrite themselves on a terminal and stay one line each in a log file.
#include "app/case/progress_line.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <string>

using namespace flumelab;

namespace {

std::string read_all(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text.push_back(static_cast<char>(c));
  return text;
}

}  // namespace

TEST_CASE("A progress line in a log file is one full line per interval, never a carriage return", "[progress]") {
  std::FILE* log = std::tmpfile();
  REQUIRE(log != nullptr);
  ProgressLine line(log, 0.0, 3600.0);
  CHECK(!line.terminal());
  REQUIRE(line.due());     // the first line is always due
  line.print("t = 1 s");
  CHECK(!line.due());      // then not before the log interval
  CHECK(!line.due());
  line.finish();           // nothing to end in a log
  const std::string text = read_all(log);
  CHECK(text == "t = 1 s\n");
  CHECK(text.find('\r') == std::string::npos);
  std::fclose(log);
}

TEST_CASE("A progress line on a terminal is rewritten in place and ended once", "[progress]") {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  REQUIRE(master >= 0);
  REQUIRE(grantpt(master) == 0);
  REQUIRE(unlockpt(master) == 0);
  const int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
  REQUIRE(slave >= 0);
  std::FILE* terminal = fdopen(slave, "w");
  REQUIRE(terminal != nullptr);
  ProgressLine line(terminal, 0.0, 3600.0);
  CHECK(line.terminal());
  REQUIRE(line.due());
  line.print("a");
  REQUIRE(line.due());  // a terminal interval of 0: always due
  line.print("b");
  line.finish();
  line.finish();  // a second end writes nothing
  std::fflush(terminal);
  char buffer[64] = {};
  const ssize_t n = read(master, buffer, sizeof buffer - 1);
  REQUIRE(n > 0);
  // The terminal turns "\n" into "\r\n" (onlcr).
  CHECK(std::string(buffer, static_cast<std::size_t>(n)) == "\ra   \rb   \r\n");
  std::fclose(terminal);
  close(master);
}
