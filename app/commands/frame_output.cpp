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

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

std::string case_title(const CaseConfig& config) {
  std::string title = config.case_info.name + ":";
  if (config.wavemaker.type != WavemakerType::none) {
    title += " T = " + format_value(config.wavemaker.period_s) + " s, H = " + format_value(config.wavemaker.height_m) +
             " m,";
  }
  title += " d = " + format_value(config.water.depth_m) + " m";
  return title;
}

FrameOptions case_frame_options(const CaseConfig& config, FrameOptions options) {
  if (!options.framing && config.picture.framing == PictureFraming::structure) {
    // The window ends one boundary thickness past the tank's end and takes the full height.
    const double dp = config.sph.dp_m;
    const double wall = (boundary_layer_count(config.sph) + 1) * dp;
    FramingWindow window;
    window.x_max = config.tank.length_m + wall;
    window.x_min = std::max(-wall, config.tank.length_m - config.picture.window_length_m);
    window.z_min = -wall;
    window.z_max = std::max(config.tank.height_m,
                            config.structure.type == StructureType::none ? 0.0 : config.structure.height_m);
    options.framing = window;
  }
  if (config.picture.pressure_field == PressureField::smooth) options.smooth_pressure = true;
  options.width = config.picture.width_px;
  options.height = config.picture.height_px;
  options.colormap = config.picture.colormap;
  if (config.picture.colour_range == ColourRangeMode::automatic) {
    options.pressure_range.mode = RangeMode::automatic;
    options.speed_range.mode = RangeMode::automatic;
    options.wave_pressure_range.mode = RangeMode::automatic;
  }
  ColourRange& wave_range = options.wave_pressure_range;
  if (wave_range.mode == RangeMode::fixed && std::isnan(wave_range.maximum)) {
    // +-rho g H: the wave pressure at still water under a crest of height H at a wall (a standing
    // wave's antinode); more where the waves run up or slam.
    double top = config.picture.wave_pressure_max_kpa;
    if (!(top > 0.0) && config.wavemaker.type != WavemakerType::none && config.wavemaker.height_m > 0.0)
      top = round_up_nicely(config.physics.rest_density_kg_m3 * config.physics.gravity_m_s2 * config.wavemaker.height_m /
                            1000.0);
    if (top > 0.0) {
      wave_range.minimum = -top;
      wave_range.maximum = top;
    }
  }
  ColourRange& speed = options.speed_range;
  if (speed.mode != RangeMode::fixed || !std::isnan(speed.maximum)) return options;
  if (config.picture.speed_max_m_s > 0.0) {
    speed.minimum = 0.0;
    speed.maximum = config.picture.speed_max_m_s;
    return options;
  }
  if (config.wavemaker.type == WavemakerType::none) {
    // A collapsing column (dam break): the free-fall speed of its height, sqrt(2 g d).
    if (config.water.column_width_m > 0.0) {
      speed.minimum = 0.0;
      speed.maximum = round_up_nicely(std::sqrt(2.0 * config.physics.gravity_m_s2 * config.water.depth_m));
    }
    return options;
  }
  try {
    const LinearWave wave = make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m,
                                             config.water.depth_m, config.physics.gravity_m_s2);
    speed.minimum = 0.0;
    speed.maximum = round_up_nicely(wave.height * wave.angular_frequency / std::tanh(wave.kd()));
  } catch (const std::invalid_argument&) {
    // No wave to scale by: the renderer's default range.
  }
  return options;
}

double still_water_line(const CaseConfig& config) {
  return config.water.column_width_m > 0.0 ? std::nan("") : config.water.depth_m;
}

FieldView simulation_view(const Simulation& simulation, const std::string& title, double still_water_level) {
  const ParticleFields& fields = simulation.particles();
  FieldView view;
  view.time = simulation.time();
  view.count = fields.size();
  view.position = fields.position.data();
  view.velocity = fields.velocity.data();
  view.pressure = fields.pressure.data();
  view.density = fields.density.data();
  view.kind = kind_bytes(fields.kind.data());
  view.particle_spacing = simulation.particle_spacing();
  view.smoothing_length = simulation.smoothing_length();
  view.still_water_level = still_water_level;
  view.title = title;
  return view;
}

const char* frame_style_name(FrameStyle style) {
  switch (style) {
    case FrameStyle::pressure: return "pressure";
    case FrameStyle::velocity: return "velocity";
    case FrameStyle::side_by_side: return "panel";
    case FrameStyle::wave_pressure: return "wave_pressure";
  }
  return "frame";
}

bool parse_frame_style(const std::string& name, FrameStyle* style) {
  if (name == "pressure") *style = FrameStyle::pressure;
  else if (name == "velocity") *style = FrameStyle::velocity;
  else if (name == "panel" || name == "side-by-side") *style = FrameStyle::side_by_side;
  else if (name == "wave-pressure" || name == "wave_pressure") *style = FrameStyle::wave_pressure;
  else return false;
  return true;
}

std::string frame_file_name(FrameStyle style, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%05d.png", frame_style_name(style), index);
  return name;
}

const std::vector<FrameStyle>& all_frame_styles() {
  static const std::vector<FrameStyle> styles = {FrameStyle::pressure, FrameStyle::velocity, FrameStyle::side_by_side,
                                                 FrameStyle::wave_pressure};
  return styles;
}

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
