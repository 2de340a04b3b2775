// Run directories: layout, preset as run, status file, and refusing to harm the user's files.
#include "app/case/run_directory.hpp"

#include "app/case/preset_file.hpp"
#include "app/case/quoted_text.hpp"

#include <filesystem>
#include <fstream>

namespace flumelab {

namespace fs = std::filesystem;

std::string read_run_file(const std::string& run_directory, const std::string& relative) {
  std::ifstream in(fs::path(run_directory) / relative);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool run_finished(const std::string& run_directory) {
  return read_run_file(run_directory, "status.json").find("\"finished\"") != std::string::npos;
}

bool is_run_directory(const std::string& run_directory) {
  return read_run_file(run_directory, "status.json").rfind("{\"status\": ", 0) == 0;
}

const std::vector<std::string>& run_output_names() {
  static const std::vector<std::string> names = {
      "status.json", "preset.toml", "summary.json", "energy.csv", "probes",     "vtu",          "frames",
      "plots",       "figures",     "run.pvd",      "run.h5",     "run.h5.tmp", "run.xdmf",      "run.xdmf.tmp",
      "snapshots",   "checkpoint.h5", "checkpoint.h5.tmp"};
  return names;
}

namespace {

// Up to three of the names in a folder, for a message.
std::string some_entries(const fs::path& folder) {
  std::string listed;
  int shown = 0, total = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    ++total;
    if (shown < 3) {
      listed += (shown ? ", " : "") + entry.path().filename().string();
      ++shown;
    }
  }
  if (total > shown) listed += ", ... (" + std::to_string(total) + " entries)";
  return listed;
}

}  // namespace

RunDirectory::RunDirectory(std::string path, bool overwrite) : path_(std::move(path)) {
  const fs::path folder(path_);
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    throw PresetError(path_ + ": is a file, not a folder; choose another --out");
  if (fs::is_directory(folder, error) && !fs::is_empty(folder, error)) {
    if (!is_run_directory(path_))
      throw PresetError(path_ + ": this folder is not empty and holds no flumelab run (" + some_entries(folder) +
                        "); flumelab writes runs only into new or empty folders, so nothing of yours is replaced: "
                        "choose another --out");
    if (!overwrite) {
      const bool finished = run_finished(path_);
      throw PresetError(path_ + ": this directory already holds a " + std::string(finished ? "finished" : "previous") +
                        " run; choose another --out, pass --overwrite to replace it, or `flumelab run --resume " +
                        path_ + "` to continue it");
    }
    // Replace the run completely: its outputs go, anything else stays.
    for (const std::string& name : run_output_names()) {
      fs::remove_all(folder / name, error);
      if (error) throw PresetError(path_ + "/" + name + ": cannot remove the earlier run's output: " + error.message());
    }
  }
  fs::create_directories(folder, error);
  if (error) throw PresetError(path_ + ": cannot create the run directory: " + error.message());
}

RunDirectory RunDirectory::existing(std::string path) {
  if (!is_run_directory(path)) throw PresetError(path + ": holds no flumelab run (no status.json) to resume");
  if (!fs::is_regular_file(fs::path(path) / "checkpoint.h5"))
    throw PresetError(path + ": the run has no checkpoint (checkpoint.h5) to resume from; it stopped before its "
                      "first checkpoint (time.checkpoint_interval_s): run it again with --overwrite");
  RunDirectory directory;
  directory.path_ = std::move(path);
  return directory;
}

void RunDirectory::make_subdirectory(const std::string& relative) const {
  fs::create_directories(fs::path(path_) / relative);
}

void RunDirectory::write_preset(const CaseConfig& config) const {
  const std::string path = file("preset.toml");
  std::ofstream out(path);
  out << flumelab::write_preset(config);
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
}

void RunDirectory::write_status(const std::string& status, const std::string& message) const {
  const std::string path = file("status.json");
  std::ofstream out(path);
  out << "{\"status\": " << quoted_string(status) << ", \"message\": " << quoted_string(message) << "}\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written (a full disk?)");
}

}  // namespace flumelab
