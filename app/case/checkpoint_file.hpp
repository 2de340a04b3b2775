// Checkpoints: a simulation's whole state in RUN_DIR/checkpoint.h5 (group /checkpoint), written
// aside, flushed to disk and renamed over the previous one, so a kill at any moment leaves either
// the old or the new checkpoint whole. run.h5 links /checkpoint to it.
#pragma once
#include "app/case/hdf5_file.hpp"

#include "engine/sph/simulation.hpp"
#include "engine/sph/state_archive.hpp"

#include <cstdint>
#include <string>

namespace flumelab {

struct CheckpointInfo {
  double time = 0.0;           // s
  long long steps = 0;
  int output_index = 0;        // the last output written before the checkpoint
  std::string preset_text;     // the preset as run (resume rebuilds the case from it)
  // Wall seconds the run took to reach the checkpoint, over all its parts (resumes); negative
  // where unknown (a checkpoint written before the attribute existed).
  double wall_seconds = -1.0;
};

// Writes `path` (aside as path.tmp, fsync, rename, fsync of the folder). Returns the bytes written.
// Throws Hdf5Error or std::runtime_error naming the file.
std::uintmax_t write_checkpoint(const std::string& path, const Simulation& simulation, const CheckpointInfo& info);

// The checkpoint's description without its state (throws Hdf5Error when the file is not one).
CheckpointInfo read_checkpoint_info(const std::string& path);
// Loads the state into a simulation built from the same case (StateMismatch when it is another).
void read_checkpoint(const std::string& path, Simulation& simulation);

// The HDF5 element type of an engine state element (checkpoints and snapshots).
Hdf5Element hdf5_element(StateElement element);

// Makes a finished write durable: fsync of the file, then rename over `path` and fsync of its folder.
void commit_file(const std::string& temporary, const std::string& path);

}  // namespace flumelab
