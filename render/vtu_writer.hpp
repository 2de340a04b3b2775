// Particle output for ParaView: one .vtu per output step (binary appended, zlib) and the .pvd collection.
#pragma once

#include "render/field_snapshot.hpp"

#include <string>
#include <vector>

namespace flumelab {

// Writes one step as an unstructured grid of vertex cells, points (x, z, 0) in metres (the
// flume's z becomes VTK's y), with point arrays pressure (Pa), velocity (m/s, 3 components:
// u_x, u_z, 0), speed (m/s), density (kg/m^3) and kind (uint8), those present in the view;
// field data TimeValue (s), particle_spacing, smoothing_length, still_water_level and title.
// Binary appended data, zlib compressed. Pressure, density and kind are handed to VTK without
// copies. Throws std::runtime_error if the file cannot be written.
void write_vtu(const FieldView& view, const std::string& path);

// Reads a file written by write_vtu back (for tests and post-processing).
FieldSnapshot read_vtu(const std::string& path);

struct PvdEntry {
  double time = 0.0;  // s
  std::string file;   // relative to the .pvd file's folder
};

// Writes a ParaView collection listing the entries in order.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);
// Reads the DataSet entries of a .pvd file (timestep and file attributes).
std::vector<PvdEntry> read_pvd(const std::string& path);

// A run's output series: <directory>/<base>_000000.vtu, ... and <directory>/<base>.pvd. The
// collection is kept valid after every step: each new entry is written over the closing tags,
// which are then written again, so a step costs O(1) however long the run.
// A .pvd collection grown one DataSet at a time: each append rewrites only the closing tags,
// so the file is valid after every step and the cost per step does not grow.
class PvdAppender {
 public:
  explicit PvdAppender(std::string path);
  void append(const PvdEntry& entry);
  // Rewrites the collection with exactly these entries (a resumed series).
  void reset(const std::vector<PvdEntry>& entries);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long long closing_offset_ = -1;  // where the collection's closing tags start
};

class VtuSeriesWriter {
 public:
  explicit VtuSeriesWriter(std::string directory, std::string base_name = "particles");

  // Writes the step's .vtu file, adds it to the collection and returns the .vtu path.
  std::string write_step(const FieldView& view);

  const std::vector<PvdEntry>& entries() const { return entries_; }
  std::string collection_path() const;
  // Continues a series whose first steps are `entries` (their files are kept; the next step's
  // number follows them).
  void resume(const std::vector<PvdEntry>& entries);

 private:
  std::string directory_;
  std::string base_name_;
  std::vector<PvdEntry> entries_;
  PvdAppender collection_;
};

}  // namespace flumelab
