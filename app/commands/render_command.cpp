// `flumelab render RUN_DIR`: re-renders RUN_DIR/frames/ from the saved VTU snapshots (run.pvd),
// optionally assembling each style into an H.264 video with ffmpeg.
#include "app/commands/commands.hpp"
#include "app/commands/frame_output.hpp"
#include "app/case/preset_file.hpp"

#include "render/colormaps.hpp"
#include "render/vtu_writer.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

extern char** environ;

namespace flumelab {

namespace fs = std::filesystem;

namespace {

// Full path of an executable found on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string remaining = path;
  std::size_t start = 0;
  while (start <= remaining.size()) {
    const std::size_t end = std::min(remaining.find(':', start), remaining.size());
    const std::string folder = end > start ? remaining.substr(start, end - start) : std::string(".");
    const fs::path candidate = fs::path(folder) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return {};
}

// Runs a program with arguments (no shell); returns its exit status, or -1 if it could not start.
int run_program(const std::string& program, const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Frames per second of real time: one snapshot per output interval, clamped to 1..60.
double real_time_fps(const std::vector<RunSnapshot>& snapshots) {
  if (snapshots.size() < 2) return 10.0;
  const double interval = (snapshots.back().time - snapshots.front().time) / (snapshots.size() - 1);
  if (!(interval > 0.0)) return 25.0;
  return std::clamp(1.0 / interval, 1.0, 60.0);
}

}  // namespace

int render_command(const RenderOptions& options) {
  const fs::path run_directory(options.run_directory);
  if (!fs::is_directory(run_directory)) {
    std::cerr << "flumelab render: bad input: " << options.run_directory << " is not a run directory\n";
    return 2;
  }
  std::vector<FrameStyle> styles;
  if (options.style == "all") {
    styles = all_frame_styles();
  } else {
    FrameStyle style;
    if (!parse_frame_style(options.style, &style)) {
      std::cerr << "flumelab render: bad input: --style " << options.style << " (" << frame_style_list(", ") << " or all)\n";
      return 2;
    }
    styles = {style};
  }
  const auto names = Colormap::names();
  if (!options.colormap.empty() && std::find(names.begin(), names.end(), options.colormap) == names.end()) {
    std::cerr << "flumelab render: bad input: --colormap " << options.colormap << " (one of:";
    for (const auto& n : names) std::cerr << " " << n;
    std::cerr << ")\n";
    return 2;
  }
  std::vector<RunSnapshot> snapshots;
  try {
    snapshots = run_snapshots(run_directory.string());
  } catch (const std::exception& e) {
    std::cerr << "flumelab render: " << e.what() << "\n";
    return 1;
  }
  if (snapshots.empty()) {
    std::cerr << "flumelab render: bad input: no snapshots in " << options.run_directory
              << " (none in run.h5, no run.pvd or vtu/particles_*.vtu)\n";
    return 2;
  }
  const std::string ffmpeg = options.mp4 ? find_on_path("ffmpeg") : std::string();

  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<FrameOutput> frames;
  try {
    FrameOutputOptions frame_options;
    frame_options.styles = styles;
    // The run's own colour ranges: the preset as run decides them as it did during the run.
    const fs::path preset = run_directory / "preset.toml";
    if (fs::is_regular_file(preset)) {
      try {
        frame_options.frame = case_frame_options(load_preset(preset.string()), frame_options.frame);
      } catch (const PresetError& e) {
        std::cerr << "flumelab render: warning: " << preset.string() << " not read (default colour ranges): "
                  << e.what() << "\n";
      }
    }
    // Command-line settings override the preset's [picture] section.
    if (options.width > 0) frame_options.frame.width = options.width;
    if (options.height > 0) frame_options.frame.height = options.height;
    if (!options.colormap.empty()) frame_options.frame.colormap = options.colormap;
    if (options.smooth) frame_options.frame.smooth_pressure = true;
    frames = std::make_unique<FrameOutput>(run_directory.string(), "", std::nan(""), frame_options);
    for (std::size_t k = 0; k < snapshots.size(); ++k) {
      const FieldSnapshot snapshot = read_run_snapshot(snapshots[k].path);
      frames->write_frames(snapshot.view(), static_cast<int>(k));
    }
    frames->finish();
  } catch (const std::exception& e) {
    std::cerr << "flumelab render: " << e.what() << "\n";
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double pictures = static_cast<double>(snapshots.size() * styles.size());
  std::fprintf(stderr,
               "rendered %zu snapshots x %zu styles into %s in %.1f s (%.1f ms per picture, reading included; "
               "PNG encoding %.1f ms per picture on its own thread)\n",
               snapshots.size(), styles.size(), frames->directory().c_str(), seconds, 1000.0 * seconds / pictures,
               frames->encode_milliseconds() / pictures);

  if (!options.mp4) return 0;
  if (ffmpeg.empty()) {
    std::cerr << "flumelab render: ffmpeg not found: apt-get install ffmpeg\n"
              << "(the frames are in " << frames->directory() << "; run again with --mp4 once ffmpeg is installed)\n";
    return 2;
  }
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.6g", options.fps > 0.0 ? options.fps : real_time_fps(snapshots));
  for (FrameStyle style : styles) {
    const std::string name = frame_style_name(style);
    const std::string pattern = (fs::path(frames->directory()) / (name + "_%05d.png")).string();
    const std::string video = (fs::path(frames->directory()) / (name + ".mp4")).string();
    // Even dimensions for yuv420p; H.264 through libx264.
    const int status = run_program(ffmpeg, {"-y", "-loglevel", "error", "-framerate", fps, "-start_number", "0", "-i",
                                            pattern, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264",
                                            "-pix_fmt", "yuv420p", video});
    if (status != 0) {
      std::cerr << "flumelab render: ffmpeg failed (exit " << status << ") making " << video << "\n";
      return 1;
    }
    std::fprintf(stderr, "video: %s (%s frames/s)\n", video.c_str(), fps);
  }
  return 0;
}

}  // namespace flumelab
