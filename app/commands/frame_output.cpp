// Visual outputs of a run: VTU series with run.pvd and boundary.vtu, rendered PNG frames.
#include "app/commands/frame_output.hpp"

#include "app/case/hdf5_file.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/run_file.hpp"

#include "app/case/flume_layout.hpp"
#include "engine/waves/linear_wave_theory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace flumelab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace


// ---- VTU -----------------------------------------------------------------------------------------

void write_boundary_vtu(const FieldView& view, const std::string& path) {
  FieldSnapshot boundary;
  boundary.time = view.time;
  boundary.particle_spacing = view.particle_spacing;
  boundary.smoothing_length = view.smoothing_length;
  boundary.still_water_level = view.still_water_level;
  boundary.title = view.title;
  for (std::size_t i = 0; i < view.count; ++i) {
    if (view.kind_of(i) == particle_kind::fluid) continue;
    boundary.position.push_back(view.position[i]);
    if (view.velocity) boundary.velocity.push_back(view.velocity[i]);
    if (view.pressure) boundary.pressure.push_back(view.pressure[i]);
    if (view.density) boundary.density.push_back(view.density[i]);
    boundary.kind.push_back(view.kind_of(i));
  }
  write_vtu(boundary.view(), path);
}

VtuOutput::VtuOutput(const std::string& run_directory, std::string title, double still_water_level, int stride)
    : run_directory_(run_directory),
      title_(std::move(title)),
      still_water_level_(still_water_level),
      series_((fs::path(run_directory) / "vtu").string()),
      run_collection_((fs::path(run_directory) / "run.pvd").string()),
      stride_(std::max(1, stride)) {}

void VtuOutput::on_output(const Simulation& simulation, int output_index) {
  if (output_index % stride_ != 0) return;
  const auto start = Clock::now();
  const FieldView view = simulation_view(simulation, title_, still_water_level_);
  if (!boundary_written_) {
    write_boundary_vtu(view, (fs::path(run_directory_) / "vtu" / "boundary.vtu").string());
    boundary_written_ = true;
  }
  series_.write_step(view);
  const PvdEntry& step = series_.entries().back();
  run_collection_.append({step.time, "vtu/" + step.file});
  milliseconds_ += elapsed_ms(start);
}

FieldSnapshot read_run_snapshot(const std::string& path) {
  if (fs::path(path).extension() != ".h5") return read_vtu(path);
  const Hdf5File file = Hdf5File::open(path);
  FieldSnapshot snapshot;
  snapshot.time = file.number_attribute("/", "time_s");
  const std::size_t n = file.info("/position").dimensions.at(0);
  auto vectors = [&](const char* name, std::vector<Eigen::Vector2d>& out) {
    const Hdf5DatasetInfo info = file.info(name);
    if (info.dimensions != std::vector<std::uint64_t>{n, 2})
      throw std::runtime_error(path + ": " + name + ": not " + std::to_string(n) + " x 2 values");
    out.resize(n);
    file.read(name, Hdf5Element::float64, out.data());
  };
  auto scalars = [&](const char* name, Hdf5Element element, auto& out) {
    if (file.info(name).elements() != n) throw std::runtime_error(path + ": " + name + ": not " + std::to_string(n) + " values");
    out.resize(n);
    file.read(name, element, out.data());
  };
  vectors("/position", snapshot.position);
  vectors("/velocity", snapshot.velocity);
  scalars("/pressure", Hdf5Element::float64, snapshot.pressure);
  scalars("/density", Hdf5Element::float64, snapshot.density);
  scalars("/kind", Hdf5Element::uint8, snapshot.kind);
  snapshot.particle_spacing = file.number_attribute("/", "particle_spacing_m");
  snapshot.smoothing_length = file.number_attribute("/", "smoothing_length_m");
  // Title and still-water line as the run drew them: from the run's preset.
  const fs::path preset = fs::path(path).parent_path().parent_path() / "preset.toml";
  if (fs::is_regular_file(preset)) {
    try {
      const CaseConfig config = load_preset(preset.string());
      snapshot.title = case_title(config);
      snapshot.still_water_level = still_water_line(config);
    } catch (const PresetError&) {
    }
  }
  return snapshot;
}

void VtuOutput::resume(std::size_t snapshots) {
  const fs::path run(run_directory_);
  std::vector<PvdEntry> kept;
  if (fs::is_regular_file(run / "vtu" / "particles.pvd")) kept = read_pvd((run / "vtu" / "particles.pvd").string());
  if (kept.size() > snapshots) kept.resize(snapshots);
  series_.resume(kept);
  std::vector<PvdEntry> run_entries;
  for (const PvdEntry& e : kept) run_entries.push_back({e.time, "vtu/" + e.file});
  run_collection_.reset(run_entries);
  boundary_written_ = fs::is_regular_file(run / "vtu" / "boundary.vtu");
}

std::vector<RunSnapshot> run_snapshots(const std::string& run_directory) {
  const fs::path run(run_directory);
  std::vector<RunSnapshot> snapshots;
  // run.h5's snapshots where it has them (runs of this version), else the VTU series.
  if (fs::is_regular_file(run / "run.h5")) {
    char name[32];
    for (const RunSnapshotEntry& entry : RunReader(run_directory).snapshots()) {
      std::snprintf(name, sizeof name, "%05d.h5", entry.index);
      snapshots.push_back({entry.time, (run / "snapshots" / name).string()});
    }
    if (!snapshots.empty()) return snapshots;
  }
  for (const fs::path& collection : {run / "run.pvd", run / "vtu" / "particles.pvd"}) {
    if (!fs::is_regular_file(collection)) continue;
    for (const PvdEntry& entry : read_pvd(collection.string()))
      snapshots.push_back({entry.time, (collection.parent_path() / entry.file).string()});
    if (!snapshots.empty()) return snapshots;
  }
  const fs::path folder = run / "vtu";
  if (fs::is_directory(folder)) {
    const std::regex step(R"(particles_\d+\.vtu)");
    for (const auto& file : fs::directory_iterator(folder))
      if (std::regex_match(file.path().filename().string(), step)) snapshots.push_back({0.0, file.path().string()});
    std::sort(snapshots.begin(), snapshots.end(),
              [](const RunSnapshot& a, const RunSnapshot& b) { return a.path < b.path; });
  }
  return snapshots;
}

// ---- frames --------------------------------------------------------------------------------------

FrameOutput::FrameOutput(const std::string& run_directory, std::string title, double still_water_level,
                         const FrameOutputOptions& options)
    : directory_((fs::path(run_directory) / "frames").string()),
      title_(std::move(title)),
      still_water_level_(still_water_level),
      styles_(options.styles),
      stride_(std::max(1, options.stride)),
      renderer_(options.frame) {
  fs::create_directories(directory_);
}

void FrameOutput::write_frames(const FieldView& view, int index) {
  const auto start = Clock::now();
  for (FrameStyle style : styles_) {
    writer_.write(renderer_.render_in_place(view, style), (fs::path(directory_) / frame_file_name(style, index)).string());
  }
  ++frames_;
  milliseconds_ += elapsed_ms(start);
}

void FrameOutput::finish() {
  const auto start = Clock::now();
  writer_.finish();
  milliseconds_ += elapsed_ms(start);
}

void FrameOutput::on_output(const Simulation& simulation, int output_index) {
  if (output_index % stride_ != 0) return;
  write_frames(simulation_view(simulation, title_, still_water_level_), output_index / stride_);
}

void FrameOutput::on_finish(const Simulation&) { finish(); }

// ---- the visual outputs of a run ----------------------------------------------------------------

void VisualOutputs::attach(const FlumeCase& flume, const RunDirectory& directory, Runner& runner,
                           const ResumePoint* resume) {
  const CaseConfig& config = flume.config();
  const std::string title = case_title(config);
  const double still_water = still_water_line(config);
  if (options_.vtu) {
    vtu_ = std::make_unique<VtuOutput>(directory.path(), title, still_water, snapshot_stride(config.time));
    if (resume) vtu_->resume(static_cast<std::size_t>(resume->last_snapshot) + 1);
    runner.add_observer(*vtu_);
  }
  if (options_.frames) {
    FrameOutputOptions frame_options = options_.frame_options;
    frame_options.frame = case_frame_options(config, frame_options.frame);
    frame_options.stride = snapshot_stride(config.time);
    frames_ = std::make_unique<FrameOutput>(directory.path(), title, still_water, frame_options);
    runner.add_observer(*frames_);
  }
}

void VisualOutputs::write_summary(std::ostream& json) const {
  if (vtu_) json << ", \"vtu_steps\": " << vtu_->steps() << ", \"vtu_ms\": " << vtu_->milliseconds();
  if (frames_)
    json << ", \"frame_outputs\": " << frames_->frames() << ", \"frame_ms\": " << frames_->milliseconds()
         << ", \"frame_png_ms\": " << frames_->encode_milliseconds()
         << ", \"frame_styles\": " << options_.frame_options.styles.size();
}

}  // namespace flumelab
