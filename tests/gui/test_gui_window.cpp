// `flumelab gui` in a virtual display (xvfb-run): the window shows the field and the panels, the
// Save actions write a PNG, a .vtu and a preset `flumelab run` accepts; without a display it exits 2.
#include "app/case/preset_file.hpp"
#include "app/command_line_helpers.hpp"

#include "render/rgb_image.hpp"
#include "render/vtu_writer.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace flumelab;

namespace {

struct RegionStatistics {
  std::size_t pixels = 0;
  std::size_t distinct_colours = 0;
  double dark_fraction = 0.0;      // text and lines
  double coloured_fraction = 0.0;  // saturated pixels (field colours, buttons)
};

RegionStatistics region(const RgbImage& image, int x0, int y0, int x1, int y1) {
  RegionStatistics s;
  std::set<int> colours;
  std::size_t dark = 0, coloured = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const RgbPixel p = image.at(x, y);
      ++s.pixels;
      colours.insert((p.red << 16) | (p.green << 8) | p.blue);
      const int high = std::max({p.red, p.green, p.blue}), low = std::min({p.red, p.green, p.blue});
      dark += high < 90;
      coloured += high - low > 60;
    }
  s.distinct_colours = colours.size();
  s.dark_fraction = s.pixels ? static_cast<double>(dark) / s.pixels : 0.0;
  s.coloured_fraction = s.pixels ? static_cast<double>(coloured) / s.pixels : 0.0;
  return s;
}

// The window under a virtual display. Under AddressSanitizer the window process is not checked for
// leaks: Mesa's DRI driver is unloaded when the display closes, before LeakSanitizer reports, so
// its one-time allocations show up from "<unknown module>" and no suppression can name them. The
// GUI's own run (LiveSimulation) is leak-checked in test_live_simulation.cpp, in process.
const std::string virtual_display =
    "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" xvfb-run -a -s '-screen 0 1600x900x24'";

}  // namespace

TEST_CASE("flumelab gui in a virtual display shows the field and the panels and saves frame, state and preset", "[gui]") {
  const auto dir = testing::scratch("gui_window");
  const std::string screenshot = (dir / "window.png").string();
  const std::string png = (dir / "field.png").string(), vtu = (dir / "state.vtu").string();
  const std::string preset = (dir / "saved.toml").string();
  const auto result = testing::run(
      "gui " + testing::tiny_preset + " --threads 1 --frames 20 --wait-for 2.4 --out " + (dir / "out").string() +
          " --screenshot " + screenshot + " --save-png " + png + " --save-vtu " + vtu + " --save-preset " + preset,
      virtual_display);
  INFO(result.output);
  REQUIRE(result.code == 0);
  CHECK(result.output.find("frames after the field showed") != std::string::npos);
  // The running K_r at the end of the run is the one `flumelab analyze` finds in the same run
  // made headless (the live run is the same bits; both read the preset's analysis window).
  const auto headless = testing::run("run " + testing::tiny_preset + " --out " + (dir / "headless").string() +
                                     " --threads 1 --quiet --no-vtu");
  REQUIRE(headless.code == 0);
  const auto analysis = testing::run("analyze " + (dir / "headless").string());
  REQUIRE(analysis.code == 0);
  const auto k_r = [](const std::string& text, const std::string& after) {
    const std::size_t at = text.find("K_r = ", text.find(after));
    return at == std::string::npos ? std::string("none") : text.substr(at, 11);
  };
  INFO(analysis.output);
  CHECK(k_r(result.output, "flumelab gui: K_r") == k_r(analysis.output, "Goda & Suzuki"));

  const RgbImage window = read_png(screenshot);
  REQUIRE(window.width == 1600);
  REQUIRE(window.height == 900);
  // The controls (left, 430 pixels wide): text and the buttons' colour.
  const RegionStatistics controls = region(window, 10, 10, 430, 600);
  // The field (right of the controls, under the field selector, above the two charts).
  const RegionStatistics field = region(window, 460, 60, 1590, 420);
  // The charts at the bottom: their lines.
  const RegionStatistics charts = region(window, 500, 520, 1590, 890);
  INFO("controls: " << controls.distinct_colours << " colours, " << 100 * controls.dark_fraction << " % dark, "
                    << 100 * controls.coloured_fraction << " % coloured");
  INFO("field: " << field.distinct_colours << " colours, " << 100 * field.coloured_fraction << " % coloured");
  INFO("charts: " << charts.distinct_colours << " colours, " << 100 * charts.coloured_fraction << " % coloured");
  CHECK(controls.dark_fraction > 0.01);       // text
  CHECK(controls.coloured_fraction > 0.005);  // buttons
  CHECK(field.distinct_colours > 50);         // a colour map over the water, not a blank area
  CHECK(field.coloured_fraction > 0.10);
  CHECK(charts.coloured_fraction > 0.001);    // the gauges' lines

  // Save: the field picture as drawn, the state, and the parameters as a preset.
  const RgbImage field_png = read_png(png);
  CHECK(field_png.width > 800);
  CHECK(field_png.count_pixels_unlike_corner() > static_cast<std::size_t>(field_png.width) * field_png.height / 10);
  const FieldSnapshot state = read_vtu(vtu);
  CHECK(state.size() > 1000);
  CHECK(state.time == Approx(2.4));
  CHECK(write_preset(load_preset(preset)) == write_preset(load_preset(testing::tiny_preset)));
  const auto rerun = testing::run("run " + preset + " --out " + (dir / "rerun").string() +
                                  " --duration 0.02 --threads 1 --quiet --no-vtu");
  INFO(rerun.output);
  CHECK(rerun.code == 0);
  // The GUI does not overwrite a file.
  const auto again = testing::run("gui " + testing::tiny_preset + " --frames 1 --screenshot " + screenshot,
                                  virtual_display);
  CHECK(again.code == 2);
  CHECK(again.output.find("exists") != std::string::npos);
}

TEST_CASE("flumelab gui without a display exits 2 and names the headless commands", "[gui]") {
  const auto result = testing::run("gui " + testing::tiny_preset, "env -u DISPLAY -u WAYLAND_DISPLAY");
  INFO(result.output);
  CHECK(result.code == 2);
  CHECK(result.output.find("no display") != std::string::npos);
  CHECK(result.output.find("flumelab run PRESET --render") != std::string::npos);
  CHECK(result.output.find("xvfb-run") != std::string::npos);
}

TEST_CASE("flumelab gui answers real key presses: Space pauses, S steps once each, Ctrl+Q closes", "[gui]") {
  const auto dir = testing::scratch("gui_keys");
  const std::string log = (dir / "gui.log").string();
  const auto result = testing::run(
      "gui " + testing::tiny_preset + " --threads 1 --idle-fps 60 --out " + (dir / "out").string(),
      "GUI_LOG=" + log + " " + virtual_display + " " + std::string(FLUMELAB_SOURCE_DIR) + "/tests/gui/press_keys.sh");
  const std::string text = testing::read(log);
  INFO(result.output << text);
  REQUIRE(result.code == 0);
  // "paused at t = ... s, step N", three "one step" lines, then "closed at ..., step N + 3, paused".
  const std::size_t paused = text.find("paused at t = ");
  REQUIRE(paused != std::string::npos);
  const long long step = std::stoll(text.substr(text.find("step ", paused) + 5));
  std::size_t steps = 0;
  for (std::size_t at = text.find("one step"); at != std::string::npos; at = text.find("one step", at + 1)) ++steps;
  CHECK(steps == 3);
  const std::size_t closed = text.find("closed at t = ");
  REQUIRE(closed != std::string::npos);
  CHECK(std::stoll(text.substr(text.find("step ", closed) + 5)) == step + 3);
  CHECK(text.find("paused", closed) != std::string::npos);
}
