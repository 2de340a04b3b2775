// `flumelab export RUN_DIR --csv`: the probe and energy tables of run.h5 as the CSV files of
// RUN_DIR/probes/ and RUN_DIR/energy.csv (the format earlier versions wrote during the run).
#include "app/case/run_file.hpp"
#include "app/commands/commands.hpp"

#include <filesystem>
#include <iostream>

namespace flumelab {

int export_command(const ExportOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(fs::path(options.run_directory) / "run.h5")) {
    std::cerr << "flumelab export: bad input: " << options.run_directory
              << " holds no run.h5 (a flumelab run directory of version 0.1 or later)\n";
    return 2;
  }
  if (!options.csv) {
    std::cerr << "flumelab export: bad input: say what to export: --csv\n";
    return 2;
  }
  try {
    for (const std::string& file : export_probe_csv(options.run_directory))
      if (!options.quiet) std::cout << file << "\n";
  } catch (const std::exception& e) {
    std::cerr << "flumelab export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace flumelab
