// `flumelab export RUN_DIR --csv`: the probe and energy tables of run.h5 as the CSV files of
// RUN_DIR/probes/ and RUN_DIR/energy.csv (the format earlier versions wrote during the run).
// `--h5 FILE`: run.h5 with the snapshots and the checkpoint it links copied in, one file to share.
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
  if (!options.csv && options.h5.empty()) {
    std::cerr << "flumelab export: bad input: say what to export: --csv, --h5 FILE\n";
    return 2;
  }
  if (!options.h5.empty() && fs::exists(options.h5)) {
    std::cerr << "flumelab export: bad input: " << options.h5 << " exists; give a new file name\n";
    return 2;
  }
  try {
    if (options.csv)
      for (const std::string& file : export_probe_csv(options.run_directory))
        if (!options.quiet) std::cout << file << "\n";
    if (!options.h5.empty()) {
      const std::uintmax_t bytes = export_packed_h5(options.run_directory, options.h5);
      if (!options.quiet) std::cout << options.h5 << " (" << bytes / 1000000.0 << " MB, one file)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "flumelab export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace flumelab
