// A thread count read again at every output (a sweep widens its last running cases).
#include "app/case/thread_count_file.hpp"

#include "engine/sph/simulation.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace flumelab {

ThreadCountFile::ThreadCountFile(std::string path, int threads_in_use)
    : path_(std::move(path)), threads_(threads_in_use) {}

void ThreadCountFile::on_output(const Simulation& simulation, int /*output_index*/) {
  const int wanted = read(path_);
  if (wanted <= 0 || wanted == threads_) return;
  omp_set_num_threads(wanted);
  std::fprintf(stderr, "threads: %d -> %d at t = %.3f s (step %lld; from %s)\n", threads_, wanted, simulation.time(),
               simulation.step_count(), path_.c_str());
  threads_ = wanted;
  ++changes_;
}

bool ThreadCountFile::write(const std::string& path, int threads) {
  const std::string part = path + ".part";
  {
    std::ofstream file(part);
    file << threads << "\n";
    file.flush();
    if (!file) return false;
  }
  std::error_code error;
  std::filesystem::rename(part, path, error);
  return !error;
}

int ThreadCountFile::read(const std::string& path) {
  std::ifstream file(path);
  long count = 0;
  if (!(file >> count) || count < 1 || count > 4096) return 0;
  return static_cast<int>(count);
}

}  // namespace flumelab
