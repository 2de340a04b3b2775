// A run directory: the preset as run, outputs, and a status file that protects finished runs and
// the user's own files.
#pragma once
#include "app/case/case_config.hpp"

#include <string>
#include <vector>

namespace flumelab {

// The text of RUN_DIR/relative ("" when it is missing).
std::string read_run_file(const std::string& run_directory, const std::string& relative);
// Whether RUN_DIR/status.json says "finished".
bool run_finished(const std::string& run_directory);
// Whether RUN_DIR holds a flumelab run (a status.json that flumelab wrote).
bool is_run_directory(const std::string& run_directory);
// The names a run writes at the top of its directory (files and folders).
const std::vector<std::string>& run_output_names();

class RunDirectory {
 public:
  // Prepares `path` for a new run. Refuses (PresetError, exit 2): a folder that holds anything and
  // is not a run (the user's files), and a run unless `overwrite`; with it, every output of the
  // earlier run is removed first (files that are not a run's are left alone).
  RunDirectory(std::string path, bool overwrite);
  // An existing run to resume (PresetError when `path` holds no run with a checkpoint).
  static RunDirectory existing(std::string path);

  const std::string& path() const { return path_; }
  std::string file(const std::string& relative) const { return path_ + "/" + relative; }
  void make_subdirectory(const std::string& relative) const;

  void write_preset(const CaseConfig& config) const;
  // status: "running", "finished", "failed" or "interrupted"; message: a line of detail.
  void write_status(const std::string& status, const std::string& message) const;

 private:
  RunDirectory() = default;
  std::string path_;
};

}  // namespace flumelab
