// Running the flumelab executable from the app tests: exit code and output of one call, files read
// back, scratch directories.
#pragma once
#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace flumelab::testing {

struct Result {
  int code;
  std::string output;
};

// `prefix` goes before the executable (environment assignments, a launcher such as mpirun).
inline Result run(const std::string& arguments, const std::string& prefix = "") {
  // One log per call and process: ctest runs these test cases in parallel, and a shared log let
  // one case read another's output.
  static int calls = 0;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("flumelab_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".log");
  const std::string command =
      prefix + " " + std::string(FLUMELAB_EXECUTABLE) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::filesystem::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// The tiny perforated caisson of the CLI tests (seconds per run).
inline const std::string tiny_preset = std::string(FLUMELAB_SOURCE_DIR) + "/tests/data/tiny-perforated-caisson.toml";

inline std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("flumelab_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace flumelab::testing
