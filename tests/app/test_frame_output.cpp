// The visual lab: VTU snapshots and rendered frames of a real run (run_case with VtuOutput and
// FrameOutput), `flumelab render` (frames again from vtu/, --mp4 with and without ffmpeg) and
// `flumelab plot` (probe charts with the linear standing-wave theory). Runs with DISPLAY unset.
#include "app/case/case_runner.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/frame_output.hpp"
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"

#include "render/chart_plot.hpp"
#include "render/colormaps.hpp"
#include "render/field_renderer.hpp"
#include "render/rgb_image.hpp"
#include "render/vtu_writer.hpp"

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace flumelab;
namespace fs = std::filesystem;

namespace {

struct CommandResult {
  int code;
  std::string output;
};

// Runs the flumelab executable with DISPLAY unset; `environment` is put in front (e.g. "PATH=/x").
CommandResult run_flumelab(const std::string& arguments, const std::string& environment = "") {
  static int calls = 0;  // one log per call and process: ctest may run these test cases in parallel
  const fs::path log = fs::temp_directory_path() / ("flumelab_frames_test_" + std::to_string(::getpid()) + "_" +
                                                    std::to_string(++calls) + ".log");
  const std::string command = "env -u DISPLAY " + environment + " " + std::string(FLUMELAB_EXECUTABLE) + " " +
                              arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flumelab_frames_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// One OpenMP thread while a tiny case runs in this process (restored afterwards).
struct OneThread {
  int before = apply_thread_count(0);
  OneThread() { apply_thread_count(1); }
  ~OneThread() { apply_thread_count(before); }
};

// The hydrostatic tank at dp = 0.05 m for 0.04 s: outputs at 0, 0.02 and 0.04 s.
CaseConfig tiny_hydrostatic() {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.sph.dp_m = 0.05;
  config.time.duration_s = 0.04;
  return config;
}

CaseRunResult run_tiny(const CaseConfig& config, const fs::path& directory, RunOutputs* outputs = nullptr) {
  OneThread one_thread;
  return run_case(config, directory.string(), true, true, 1, outputs);
}

RgbColour to_colour(const RgbPixel& p) { return {p.red / 255.0, p.green / 255.0, p.blue / 255.0}; }

RgbPixel to_pixel(const RgbColour& c) {
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255.0 * v)); };
  return {byte(c.red), byte(c.green), byte(c.blue)};
}

std::size_t pixels_near(const RgbImage& image, const RgbPixel& colour, int tolerance) {
  std::size_t count = 0;
  for (int row = 0; row < image.height; ++row)
    for (int column = 0; column < image.width; ++column)
      if (colour_distance(image.at(column, row), colour) <= tolerance) ++count;
  return count;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("A run with VTU and frames writes snapshots, run.pvd, boundary.vtu and pictures", "[frames]") {
  const fs::path dir = scratch("run");
  const CaseConfig config = tiny_hydrostatic();
  VisualOutputOptions visual;
  visual.vtu = true;
  visual.frames = true;
  VisualOutputs outputs(visual);
  const CaseRunResult result = run_tiny(config, dir, &outputs);
  REQUIRE(result.summary.outputs == 2);
  REQUIRE(outputs.vtu()->steps() == 3);
  REQUIRE(outputs.frames()->frames() == 3);
  // The time the run waited for its frames is part of the run's own wall time.
  CHECK(outputs.frames()->milliseconds() < 1000.0 * result.summary.wall_seconds);

  // run.pvd lists the three steps, relative to RUN_DIR, with increasing times.
  const std::vector<PvdEntry> steps = read_pvd((dir / "run.pvd").string());
  REQUIRE(steps.size() == 3);
  CHECK(steps[0].time == 0.0);
  CHECK(steps[2].time == Approx(0.04).margin(1e-9));
  for (std::size_t k = 0; k < steps.size(); ++k) {
    INFO(steps[k].file);
    CHECK(steps[k].file.rfind("vtu/particles_", 0) == 0);
    CHECK(fs::is_regular_file(dir / steps[k].file));
    if (k > 0) CHECK(steps[k].time > steps[k - 1].time);
  }
  CHECK(read_pvd((dir / "vtu" / "particles.pvd").string()).size() == 3);

  // A step reads back with every particle and the five point arrays.
  const FieldSnapshot middle = read_vtu((dir / steps[1].file).string());
  REQUIRE(middle.size() == result.particles);
  CHECK(middle.pressure.size() == result.particles);
  CHECK(middle.velocity.size() == result.particles);
  CHECK(middle.density.size() == result.particles);
  REQUIRE(middle.kind.size() == result.particles);
  CHECK(static_cast<std::size_t>(std::count(middle.kind.begin(), middle.kind.end(), particle_kind::fluid)) ==
        result.fluid);
  CHECK(middle.time == Approx(0.02).margin(1e-9));
  CHECK(middle.still_water_level == Approx(config.water.depth_m));
  CHECK(middle.particle_spacing == Approx(0.05));
  CHECK(middle.title == "hydrostatic: d = 0.4 m");
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir / steps[1].file).string().c_str());
    reader->Update();
    vtkPointData* data = reader->GetOutput()->GetPointData();
    std::set<std::string> names;
    for (int k = 0; k < data->GetNumberOfArrays(); ++k) names.insert(data->GetArrayName(k));
    CHECK(names == std::set<std::string>{"pressure", "velocity", "speed", "density", "kind"});
    REQUIRE(data->GetArray("velocity"));
    CHECK(data->GetArray("velocity")->GetNumberOfComponents() == 3);
  }
  // The walls on their own, once.
  const FieldSnapshot boundary = read_vtu((dir / "vtu" / "boundary.vtu").string());
  CHECK(boundary.size() == result.boundary);
  CHECK(std::none_of(boundary.kind.begin(), boundary.kind.end(),
                     [](std::uint8_t k) { return k == particle_kind::fluid; }));
  CHECK(text_of(dir / "summary.json").find("\"frame_ms\"") != std::string::npos);

  // Three pictures per output, full size, not blank.
  for (int index = 0; index < 3; ++index) {
    for (FrameStyle style : all_frame_styles()) {
      const fs::path path = dir / "frames" / frame_file_name(style, index);
      INFO(path.string());
      REQUIRE(fs::is_regular_file(path));
      const RgbImage image = read_png(path.string());
      CHECK(image.width == 1280);
      CHECK(image.height == 720);
      CHECK(image.count_pixels_unlike_corner() > 20000);
    }
  }
  CHECK(fs::is_regular_file(dir / "frames" / "panel_00002.png"));
  CHECK(!fs::exists(dir / "frames" / "pressure_00003.png"));

  SECTION("the last pressure frame shows each fluid particle's pressure, increasing downward") {
    // The run's renderer froze its framing and colour range on the first output; a renderer given
    // the first snapshot has the same layout and range.
    const FieldSnapshot first = read_vtu((dir / steps[0].file).string());
    FieldRenderer reference;
    reference.render(first.view(), FrameStyle::pressure);
    const PanelLayout panel = reference.layout().panels.at(0);
    const auto range = reference.pressure_range();
    CHECK(range[0] == 0.0);
    CHECK(range[1] == Approx(4.0));  // rho g (0.4 - 0.025) = 3.68 kPa, rounded up
    const Colormap map("viridis");

    const FieldSnapshot last = read_vtu((dir / steps[2].file).string());
    const RgbImage image = read_png((dir / "frames" / "pressure_00002.png").string());
    // The fluid column nearest the middle of the tank, from the surface down.
    std::size_t middle_particle = 0;
    double best = INFINITY;
    for (std::size_t i = 0; i < last.size(); ++i) {
      if (last.kind[i] != particle_kind::fluid) continue;
      const double distance = std::abs(last.position[i].x() - 0.5 * config.tank.length_m);
      if (distance < best) best = distance, middle_particle = i;
    }
    const double x_column = last.position[middle_particle].x();
    std::vector<std::size_t> column;
    for (std::size_t i = 0; i < last.size(); ++i)
      if (last.kind[i] == particle_kind::fluid && std::abs(last.position[i].x() - x_column) < 0.25 * 0.05)
        column.push_back(i);
    std::sort(column.begin(), column.end(),
              [&](std::size_t a, std::size_t b) { return last.position[a].y() > last.position[b].y(); });
    REQUIRE(column.size() >= 7);

    double previous = -1.0;
    for (std::size_t i : column) {
      const auto at = panel.to_pixel(last.position[i].x(), last.position[i].y());
      const RgbPixel pixel = image.at(static_cast<int>(std::floor(at[0])), static_cast<int>(std::floor(at[1])));
      double distance = 1.0;
      const double fraction = map.nearest_fraction(to_colour(pixel), &distance);
      const double p_kpa = last.pressure[i] / 1000.0;
      const RgbPixel expected = to_pixel(map.colour(p_kpa, range[0], range[1]));
      INFO("z = " << last.position[i].y() << " m, p = " << p_kpa << " kPa, fraction " << fraction << ", rgb "
                  << int(pixel.red) << " " << int(pixel.green) << " " << int(pixel.blue));
      CHECK(distance <= 3.0 / 255.0);              // a colour of the map, not background or a wall
      CHECK(colour_distance(pixel, expected) <= 3);  // the colour of this particle's pressure
      CHECK(fraction > previous + 0.05);            // one spacing deeper: 0.49 kPa more, 0.12 of the range
      previous = fraction;
    }
    CHECK(previous > 0.8);
  }
}

TEST_CASE("flumelab render re-renders frames from vtu/ and assembles videos with ffmpeg", "[frames]") {
  const fs::path dir = scratch("render");
  const fs::path run_dir = dir / "run";
  VisualOutputOptions visual;
  visual.vtu = true;
  VisualOutputs outputs(visual);
  run_tiny(tiny_hydrostatic(), run_dir, &outputs);
  REQUIRE(outputs.vtu()->steps() == 3);
  REQUIRE(!fs::exists(run_dir / "frames"));

  const CommandResult pressure = run_flumelab("render " + run_dir.string() + " --style pressure --width 480 --height 270");
  INFO(pressure.output);
  REQUIRE(pressure.code == 0);
  for (int index = 0; index < 3; ++index) {
    const fs::path path = run_dir / "frames" / frame_file_name(FrameStyle::pressure, index);
    REQUIRE(fs::is_regular_file(path));
    const RgbImage image = read_png(path.string());
    CHECK(image.width == 480);
    CHECK(image.height == 270);
    CHECK(image.count_pixels_unlike_corner() > 5000);
  }
  CHECK(!fs::exists(run_dir / "frames" / "velocity_00000.png"));

  SECTION("--mp4 without ffmpeg on PATH keeps the frames and exits 2") {
    const CommandResult r =
        run_flumelab("render " + run_dir.string() + " --style panel --colormap coolwarm --mp4 --width 320 --height 180",
                     "PATH=" + (dir / "empty-path").string());
    INFO(r.output);
    CHECK(r.code == 2);
    CHECK(r.output.find("ffmpeg not found: apt-get install ffmpeg") != std::string::npos);
    for (int index = 0; index < 3; ++index)
      CHECK(fs::is_regular_file(run_dir / "frames" / frame_file_name(FrameStyle::side_by_side, index)));
    CHECK(!fs::exists(run_dir / "frames" / "panel.mp4"));
  }

  SECTION("--mp4 calls ffmpeg for H.264 in yuv420p") {
    // A stand-in ffmpeg that records its arguments and writes its last argument (the video).
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    {
      std::ofstream script(bin / "ffmpeg");
      script << "#!/bin/sh\necho \"$@\" > \"" << (bin / "arguments.txt").string()
             << "\"\nfor a; do last=$a; done\necho video > \"$last\"\n";
    }
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const CommandResult r = run_flumelab("render " + run_dir.string() + " --style velocity --mp4 --width 320 --height 180",
                                         "PATH=" + bin.string() + ":/usr/bin:/bin");
    INFO(r.output);
    CHECK(r.code == 0);
    CHECK(fs::is_regular_file(run_dir / "frames" / "velocity.mp4"));
    const std::string arguments = text_of(bin / "arguments.txt");
    CHECK(arguments.find("libx264") != std::string::npos);
    CHECK(arguments.find("yuv420p") != std::string::npos);
    CHECK(arguments.find("velocity_%05d.png") != std::string::npos);
    CHECK(arguments.find("-framerate 50") != std::string::npos);  // real time: outputs every 0.02 s
  }

  SECTION("bad input exits 2") {
    CHECK(run_flumelab("render " + (dir / "missing").string()).code == 2);
    fs::create_directories(dir / "no-vtu");
    CHECK(run_flumelab("render " + (dir / "no-vtu").string()).code == 2);
    CHECK(run_flumelab("render " + run_dir.string() + " --colormap rainbow").code == 2);
    CHECK(run_flumelab("render " + run_dir.string() + " --style sideways").code == 2);
  }
}

TEST_CASE("flumelab run writes VTU by default, --no-vtu leaves it out, --render adds frames", "[frames]") {
  const fs::path dir = scratch("cli_run");
  const std::string preset = preset_directory() + "/hydrostatic.toml";
  const std::string args = " --dp 0.05 --duration 0.02 --threads 1 --quiet";
  REQUIRE(run_flumelab("run " + preset + " --out " + (dir / "default").string() + args).code == 0);
  CHECK(read_pvd((dir / "default" / "run.pvd").string()).size() == 2);
  CHECK(fs::is_regular_file(dir / "default" / "vtu" / "boundary.vtu"));
  CHECK(!fs::exists(dir / "default" / "frames"));
  REQUIRE(run_flumelab("run " + preset + " --out " + (dir / "plain").string() + args + " --no-vtu").code == 0);
  CHECK(!fs::exists(dir / "plain" / "vtu"));
  CHECK(!fs::exists(dir / "plain" / "run.pvd"));
  REQUIRE(run_flumelab("run " + preset + " --out " + (dir / "frames").string() + args + " --render --no-vtu").code == 0);
  CHECK(fs::is_regular_file(dir / "frames" / "frames" / "panel_00001.png"));
  CHECK(!fs::exists(dir / "frames" / "vtu"));
  // An overwritten run does not keep the earlier run's snapshots.
  REQUIRE(run_flumelab("run " + preset + " --out " + (dir / "default").string() + args + " --overwrite --no-vtu").code == 0);
  CHECK(!fs::exists(dir / "default" / "vtu"));
  CHECK(!fs::exists(dir / "default" / "run.pvd"));
}

TEST_CASE("flumelab plot charts every probe against standing-wave theory, linear and fully nonlinear", "[frames][slow]") {
  const fs::path dir = scratch("plot");
  CaseConfig config = load_preset(preset_directory() + "/validation-wall-pressure.toml");
  config.sph.dp_m = 0.05;
  config.time.duration_s = 0.2;
  run_tiny(config, dir / "wall");
  REQUIRE(fs::is_regular_file(dir / "wall" / "probes" / "pressure.csv"));

  const CommandResult r = run_flumelab("plot " + (dir / "wall").string() + " --width 800 --height 450");
  INFO(r.output);
  REQUIRE(r.code == 0);
  int gauges = 0, pressures = 0;
  const RgbPixel sph = to_pixel(chart_palette_colour(0));
  const RgbPixel theory = to_pixel(chart_palette_colour(1));
  const RgbPixel nonlinear = to_pixel(chart_palette_colour(2));
  for (const ProbeSpec& probe : config.probes) {
    const bool pressure = probe.kind == ProbeKind::pressure;
    if (probe.kind != ProbeKind::wave_gauge && !pressure) continue;
    const fs::path path = dir / "wall" / "plots" / ((pressure ? "pressure_" : "wave_gauge_") + probe.name + ".png");
    INFO(path.string());
    REQUIRE(fs::is_regular_file(path));
    const RgbImage chart = read_png(path.string());
    CHECK(chart.width == 800);
    CHECK(chart.height == 450);
    CHECK(pixels_near(chart, sph, 40) > 100);     // the SPH series
    CHECK(pixels_near(chart, theory, 40) > 100);  // the dashed theory lines (envelope or maximum)
    // Pressure charts also carry the fully nonlinear maximum (engine/nonlinear_standing_wave).
    if (pressure) CHECK(pixels_near(chart, nonlinear, 40) > 100);
    (pressure ? pressures : gauges)++;
  }
  CHECK(gauges >= 2);
  CHECK(pressures >= 3);

  SECTION("a run without probes or without a directory is bad input") {
    const fs::path still = dir / "still";
    run_tiny(tiny_hydrostatic(), still);
    CHECK(run_flumelab("plot " + still.string()).code == 2);
    CHECK(run_flumelab("plot " + (dir / "missing").string()).code == 2);
  }
}

TEST_CASE("Frame titles and colour ranges come from the case parameters", "[frames]") {
  const CaseConfig still = tiny_hydrostatic();
  CHECK(case_title(still) == "hydrostatic: d = 0.4 m");
  CHECK(std::isnan(case_frame_options(still).speed_range.maximum));  // the renderer's default
  const CaseConfig wave = load_preset(preset_directory() + "/validation-standing-wave.toml");
  CHECK(case_title(wave) == "validation-standing-wave: T = 0.8 s, H = 0.08 m, d = 0.4 m");
  // Standing-wave surface speed H omega / tanh kd = 0.08 x 7.854 / tanh 2.546 = 0.636 m/s -> 0.65.
  const FrameOptions options = case_frame_options(wave);
  CHECK(options.speed_range.minimum == 0.0);
  CHECK(options.speed_range.maximum == Approx(0.65));
  CHECK(std::isnan(options.pressure_range.maximum));
  FrameOptions chosen;
  chosen.speed_range.maximum = 2.0;
  CHECK(case_frame_options(wave, chosen).speed_range.maximum == 2.0);  // a range given is kept
}

TEST_CASE("Picture settings from the preset: structure window, speed range, smooth pressure", "[frames]") {
  CaseConfig config = load_preset(preset_directory() + "/bench-flume.toml");
  REQUIRE(config.picture.framing == PictureFraming::structure);
  config.picture.window_length_m = 1.5;
  config.picture.pressure_field = PressureField::smooth;
  const FrameOptions options = case_frame_options(config);
  REQUIRE(options.framing.has_value());
  // The window ends past the tank's end wall (boundary layers) and starts window_length_m before it.
  CHECK(options.framing->x_min == Approx(config.tank.length_m - 1.5));
  CHECK(options.framing->x_max > config.tank.length_m);
  CHECK(options.framing->x_max < config.tank.length_m + 0.1);
  CHECK(options.framing->z_min < 0.0);
  CHECK(options.framing->z_max >= config.structure.height_m);
  CHECK(options.smooth_pressure);
  // Speed range of the linear standing wave, H omega / tanh(kd) = 0.67 m/s rounded up to 0.7.
  CHECK(options.speed_range.maximum == Approx(0.7));
  CHECK(options.width == 1280);
  CHECK(options.colormap == "viridis");
  CHECK(options.pressure_range.mode == RangeMode::fixed);
  config.picture.width_px = 640;
  config.picture.colormap = "jet";
  config.picture.colour_range = ColourRangeMode::automatic;
  const FrameOptions changed = case_frame_options(config);
  CHECK(changed.width == 640);
  CHECK(changed.colormap == "jet");
  CHECK(changed.pressure_range.mode == RangeMode::automatic);
  CHECK(changed.speed_range.mode == RangeMode::automatic);
  config.picture.colour_range = ColourRangeMode::fixed;
  config.picture.speed_max_m_s = 1.25;
  CHECK(case_frame_options(config).speed_range.maximum == Approx(1.25));
  CHECK(std::isnan(case_frame_options(config).pressure_range.maximum));  // the renderer's 0 .. rho g d
  config.picture.pressure_max_kpa = 3.0;
  CHECK(case_frame_options(config).pressure_range.minimum == 0.0);
  CHECK(case_frame_options(config).pressure_range.maximum == 3.0);
  // A dam break: sqrt(2 g d) of its column, and no framing window by default.
  CaseConfig dambreak = load_preset(preset_directory() + "/dambreak.toml");
  const FrameOptions dam = case_frame_options(dambreak);
  CHECK_FALSE(dam.framing.has_value());
  CHECK(dam.speed_range.maximum == Approx(round_up_nicely(std::sqrt(2.0 * 9.81 * dambreak.water.depth_m))));
}
