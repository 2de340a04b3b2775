// Field pictures through the real OSMesa pipeline: hydrostatic colours, scalar bar, velocity and panels.
#include "render/colormaps.hpp"
#include "render/field_renderer.hpp"
#include "render/tests/synthetic_fields.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace flumelab;

namespace {

std::string output_path(const std::string& name) {
  std::filesystem::create_directories(FLUMELAB_RENDER_TEST_OUTPUT);
  return std::string(FLUMELAB_RENDER_TEST_OUTPUT) + "/" + name;
}

RgbPixel to_pixel(const RgbColour& c) {
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255.0 * v)); };
  return {byte(c.red), byte(c.green), byte(c.blue)};
}

RgbColour to_colour(const RgbPixel& p) { return {p.red / 255.0, p.green / 255.0, p.blue / 255.0}; }

// Image pixel under a flume point.
RgbPixel pixel_at(const RgbImage& image, const PanelLayout& panel, double x, double z) {
  const auto position = panel.to_pixel(x, z);
  return image.at(static_cast<int>(std::floor(position[0])), static_cast<int>(std::floor(position[1])));
}

std::size_t dark_pixels_in(const RgbImage& image, const PixelRectangle& box) {
  std::size_t count = 0;
  for (int row = static_cast<int>(box.top); row < static_cast<int>(box.top + box.height); ++row) {
    for (int column = static_cast<int>(box.left); column < static_cast<int>(box.left + box.width); ++column) {
      const RgbPixel p = image.at(column, row);
      if (p.red < 90 && p.green < 90 && p.blue < 90) ++count;
    }
  }
  return count;
}

// Fractions of the colour map found in a rectangle: lowest and highest, with the rows where they are.
struct BarScan {
  std::size_t matches = 0;
  double lowest = 1.0, highest = 0.0;
  int lowest_row = -1, highest_row = -1;
};

BarScan scan_colour_map(const RgbImage& image, const PixelRectangle& box, const Colormap& map) {
  BarScan scan;
  for (int row = static_cast<int>(box.top); row < static_cast<int>(box.top + box.height); ++row) {
    for (int column = static_cast<int>(box.left); column < static_cast<int>(box.left + box.width); ++column) {
      double distance = 1.0;
      const double fraction = map.nearest_fraction(to_colour(image.at(column, row)), &distance);
      if (distance > 2.5 / 255.0) continue;
      ++scan.matches;
      if (fraction < scan.lowest) scan.lowest = fraction, scan.lowest_row = row;
      if (fraction > scan.highest) scan.highest = fraction, scan.highest_row = row;
    }
  }
  return scan;
}

FrameOptions hydrostatic_options() {
  FrameOptions options;
  options.pressure_range = {RangeMode::fixed, 0.0, test_fields::water_density * test_fields::gravity * 1.0 / 1000.0};
  options.speed_range = {RangeMode::fixed, 0.0, 1.0};
  return options;
}

}  // namespace

TEST_CASE("pressure frame of a hydrostatic tank shows the colour map's colours where expected", "[render][pressure]") {
  const FieldSnapshot tank = test_fields::hydrostatic_tank();
  const FrameOptions options = hydrostatic_options();
  FieldRenderer renderer(options);
  const RgbImage image = renderer.render(tank.view(), FrameStyle::pressure);
  write_png(image, output_path("hydrostatic_pressure.png"));

  REQUIRE(image.width == 1280);
  REQUIRE(image.height == 720);
  REQUIRE(image.count_pixels_unlike_corner() > image.pixels.size() / 3 / 4);  // not blank
  REQUIRE(renderer.layout().panels.size() == 1);
  const PanelLayout& panel = renderer.layout().panels[0];
  const Colormap map(options.colormap);
  const double top = options.pressure_range.maximum;

  SECTION("pixels over particles have the colour of p = rho g (d - z)") {
    const double dx = tank.particle_spacing;
    for (const auto& [i, k] : std::vector<std::pair<int, int>>{{40, 5}, {100, 20}, {200, 50}, {300, 80}, {350, 95}}) {
      const double x = (i + 0.5) * dx, z = (k + 0.5) * dx;
      const double p_kpa = test_fields::water_density * test_fields::gravity * (1.0 - z) / 1000.0;
      const RgbPixel expected = to_pixel(map.colour(p_kpa, 0.0, top));
      const RgbPixel actual = pixel_at(image, panel, x, z);
      INFO("x = " << x << ", z = " << z << ", p = " << p_kpa << " kPa: rgb " << int(actual.red) << " "
                  << int(actual.green) << " " << int(actual.blue) << " expected " << int(expected.red) << " "
                  << int(expected.green) << " " << int(expected.blue));
      CHECK(colour_distance(actual, expected) <= 3);
    }
  }

  SECTION("pressure read back from the picture increases downward") {
    const double x = 200.5 * tank.particle_spacing;
    double previous = -1.0;
    int increases = 0;
    for (double z = 0.985; z > 0.0; z -= 0.05) {
      const double fraction = map.nearest_fraction(to_colour(pixel_at(image, panel, x, z)));
      CHECK(fraction >= previous - 1e-9);
      if (fraction > previous + 1e-9) ++increases;
      previous = fraction;
    }
    CHECK(increases >= 15);
    CHECK(previous > 0.95);
  }

  SECTION("the scalar bar is drawn with low values at the bottom, high at the top") {
    const BarScan scan = scan_colour_map(image, panel.scalar_bar, map);
    CHECK(scan.matches > 2000);
    CHECK(scan.lowest < 0.03);
    CHECK(scan.highest > 0.97);
    CHECK(scan.highest_row < scan.lowest_row);
    CHECK(dark_pixels_in(image, panel.scalar_bar) > 100);  // labels and title
  }

  SECTION("walls are grey, the still-water line is drawn, time label and title are written") {
    const RgbPixel bed = pixel_at(image, panel, 200.5 * tank.particle_spacing, -1.5 * tank.particle_spacing);
    CHECK(colour_distance(bed, {140, 140, 140}) <= 2);
    const auto line = panel.to_pixel(2.0, tank.still_water_level);
    int line_pixels = 0;
    for (int row = static_cast<int>(line[1]) - 3; row <= static_cast<int>(line[1]) + 3; ++row) {
      if (colour_distance(image.at(static_cast<int>(line[0]), row), {13, 51, 191}) <= 3) ++line_pixels;
    }
    CHECK(line_pixels >= 1);
    CHECK(dark_pixels_in(image, panel.heading) > 50);
    CHECK(dark_pixels_in(image, renderer.layout().title_band) > 100);
  }
}

TEST_CASE("fixed colour ranges default to the hydrostatic scale and stay fixed, automatic ranges follow", "[render]") {
  FieldSnapshot tank = test_fields::hydrostatic_tank(1.0, 1.0, 0.02);
  FieldRenderer fixed;
  fixed.render(tank.view(), FrameStyle::side_by_side);
  // depth 1 - 0.01 m: rho g d = 9.71 kPa -> 10; fastest particle 0.503 m/s: 1.2 x 0.503 -> 0.65 m/s.
  CHECK(fixed.pressure_range()[0] == 0.0);
  CHECK(fixed.pressure_range()[1] == Approx(10.0));
  CHECK(fixed.speed_range()[1] == Approx(0.65));
  CHECK(fixed.reference_speed() == Approx(0.5));
  FieldSnapshot still = tank;
  still.velocity.clear();
  FieldRenderer at_rest;
  at_rest.render(still.view(), FrameStyle::velocity);
  CHECK(at_rest.speed_range()[1] == Approx(0.35));  // 0.1 sqrt(g d) = 0.312 -> 0.35
  for (double& p : tank.pressure) p *= 3.0;
  fixed.render(tank.view(), FrameStyle::pressure);
  CHECK(fixed.pressure_range()[1] == Approx(10.0));

  FrameOptions automatic;
  automatic.pressure_range.mode = RangeMode::automatic;
  automatic.speed_range.mode = RangeMode::automatic;
  FieldRenderer following(automatic);
  following.render(tank.view(), FrameStyle::pressure);
  CHECK(following.pressure_range()[1] == Approx(3.0 * 9.81 * 0.99).epsilon(1e-6));
  CHECK(following.pressure_range()[0] == Approx(3.0 * 9.81 * 0.01).epsilon(1e-6));
  CHECK(round_up_nicely(9.71) == Approx(10.0));
  CHECK(round_up_nicely(0.31) == Approx(0.35));
  CHECK(round_down_nicely(1.56) == Approx(1.0));
  CHECK(round_down_nicely(0.6) == Approx(0.5));
}

TEST_CASE("velocity frame: arrows coloured by speed, reference arrow, scalar bar", "[render][velocity]") {
  const FieldSnapshot tank = test_fields::hydrostatic_tank(4.0, 1.0, 0.01, 0.5);
  const FrameOptions options = hydrostatic_options();
  FieldRenderer renderer(options);
  const RgbImage image = renderer.render(tank.view(), FrameStyle::velocity);
  write_png(image, output_path("hydrostatic_velocity.png"));
  REQUIRE(image.width == 1280);
  REQUIRE(image.height == 720);
  REQUIRE(image.count_pixels_unlike_corner() > 10000);
  const PanelLayout& panel = renderer.layout().panels.at(0);
  const Colormap map(options.colormap);
  // Speeds lie in 0.3 .. 0.5 m/s: arrow colours between fractions 0.3 and 0.5 of [0, 1] m/s.
  const BarScan arrows = scan_colour_map(image, panel.plot, map);
  CHECK(arrows.matches > 500);
  CHECK(arrows.lowest > 0.25);
  CHECK(arrows.highest < 0.55);
  CHECK(renderer.reference_speed() == Approx(1.0));
  CHECK(dark_pixels_in(image, panel.reference_arrow) > 30);
  const BarScan bar = scan_colour_map(image, panel.scalar_bar, map);
  CHECK(bar.lowest < 0.03);
  CHECK(bar.highest > 0.97);
}

TEST_CASE("side-by-side frame has both panels with their scalar bars", "[render]") {
  const FieldSnapshot tank = test_fields::hydrostatic_tank(4.0, 1.0, 0.02);
  FrameOptions options = hydrostatic_options();
  options.colormap = "coolwarm";
  FieldRenderer renderer(options);
  const RgbImage image = renderer.render(tank.view(), FrameStyle::side_by_side);
  write_png(image, output_path("hydrostatic_both.png"));
  REQUIRE(renderer.layout().panels.size() == 2);
  const Colormap map("coolwarm");
  for (const PanelLayout& panel : renderer.layout().panels) {
    const BarScan bar = scan_colour_map(image, panel.scalar_bar, map);
    CHECK(bar.matches > 500);
    CHECK(bar.highest_row < bar.lowest_row);
  }
  const PanelLayout& left = renderer.layout().panels[0];
  const double z = 0.51;
  const RgbPixel expected = to_pixel(map.colour(9.81 * (1.0 - z), 0.0, 9.81));
  CHECK(colour_distance(pixel_at(image, left, 2.01, z), expected) <= 3);
}

TEST_CASE("smooth pressure field interpolated with the Wendland kernel, masked outside the water", "[render]") {
  const FieldSnapshot tank = test_fields::hydrostatic_tank(4.0, 1.0, 0.01);
  FrameOptions options = hydrostatic_options();
  options.smooth_pressure = true;
  FieldRenderer renderer(options);
  const RgbImage image = renderer.render(tank.view(), FrameStyle::pressure);
  write_png(image, output_path("hydrostatic_smooth.png"));
  const PanelLayout& panel = renderer.layout().panels.at(0);
  const Colormap map(options.colormap);
  for (double z : {0.2, 0.5, 0.8}) {
    const RgbPixel expected = to_pixel(map.colour(9.81 * (1.0 - z), 0.0, 9.81));
    CHECK(colour_distance(pixel_at(image, panel, 2.0, z), expected) <= 6);
  }
  // Above the water, between the side walls: background.
  CHECK(colour_distance(pixel_at(image, panel, 2.0, 1.1), {255, 255, 255}) == 0);
}

TEST_CASE("frame time for 40 000 particles at 1280x720", "[render][timing]") {
  const FieldSnapshot tank = test_fields::hydrostatic_tank(4.0, 1.0, 0.01);
  REQUIRE(tank.size() > 40000);
  for (FrameStyle style : {FrameStyle::pressure, FrameStyle::velocity, FrameStyle::side_by_side}) {
    FieldRenderer renderer(hydrostatic_options());
    const auto start = std::chrono::steady_clock::now();
    renderer.render(tank.view(), style);
    const auto first = std::chrono::steady_clock::now();
    const int frames = 5;
    for (int k = 0; k < frames; ++k) renderer.render(tank.view(), style);
    const auto end = std::chrono::steady_clock::now();
    const double first_ms = std::chrono::duration<double, std::milli>(first - start).count();
    const double frame_ms = std::chrono::duration<double, std::milli>(end - first).count() / frames;
    const char* name = style == FrameStyle::pressure ? "pressure" : style == FrameStyle::velocity ? "velocity" : "both";
    std::printf("[render timing] %zu particles, 1280x720, %-8s: first frame %.0f ms, then %.1f ms/frame\n",
                tank.size(), name, first_ms, frame_ms);
    CHECK(frame_ms > 0.0);
  }
  {
    // PNG encoding of a real frame, alone (in a run it happens on BackgroundPngWriter's thread).
    FieldRenderer renderer(hydrostatic_options());
    const RgbImage frame = renderer.render(tank.view(), FrameStyle::side_by_side);
    const std::string path = output_path("timing_panel.png");
    const auto start = std::chrono::steady_clock::now();
    const int files = 10;
    for (int k = 0; k < files; ++k) write_png(frame, path);
    const double png_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / files;
    std::printf("[render timing] PNG of a 1280x720 panel frame: %.1f ms, %.0f KB\n", png_ms,
                std::filesystem::file_size(path) / 1024.0);
    CHECK(read_png(path).pixels == frame.pixels);
  }
  FrameOptions smooth = hydrostatic_options();
  smooth.smooth_pressure = true;
  FieldRenderer renderer(smooth);
  renderer.render(tank.view(), FrameStyle::pressure);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 3; ++k) renderer.render(tank.view(), FrameStyle::pressure);
  const double smooth_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 3;
  std::printf("[render timing] %zu particles, 1280x720, pressure with the SPH-interpolated field: %.1f ms/frame\n",
              tank.size(), smooth_ms);
}

TEST_CASE("wave-pressure frame colours p - rho g (SWL - z) with the diverging map, zero in the middle", "[render][pressure]") {
  // A still tank plus a linear wave's dynamic pressure rho g a cosh(kz)/cosh(kd) cos(kx) (a = 0.05 m,
  // L = 2 m): the total pressure is 98 % hydrostatic, the wave pressure is that term alone.
  FieldSnapshot tank = test_fields::hydrostatic_tank();
  const double rho = test_fields::water_density, g = test_fields::gravity, depth = 1.0, a = 0.05;
  const double k = 2.0 * M_PI / 2.0;
  const auto dynamic = [&](double x, double z) { return rho * g * a * std::cosh(k * z) / std::cosh(k * depth) * std::cos(k * x); };
  for (std::size_t i = 0; i < tank.size(); ++i)
    if (tank.kind[i] == particle_kind::fluid) tank.pressure[i] += dynamic(tank.position[i].x(), tank.position[i].y());

  SECTION("the pure function: exact to rounding, the pressure itself above still water and without a level") {
    const FieldView view = tank.view();
    double worst = 0.0;
    for (std::size_t i = 0; i < tank.size(); ++i) {
      if (tank.kind[i] != particle_kind::fluid) continue;
      const double expected = dynamic(tank.position[i].x(), tank.position[i].y());
      worst = std::max(worst, std::abs(wave_pressure(view, i, rho, g) - expected));
    }
    INFO("largest difference " << worst << " Pa");
    CHECK(worst < 1e-9);
    FieldSnapshot high = tank;
    high.position[0].y() = depth + 0.1;
    CHECK(wave_pressure(high.view(), 0, rho, g) == high.pressure[0]);
    high.still_water_level = std::nan("");
    CHECK(wave_pressure(high.view(), 5, rho, g) == high.pressure[5]);
  }

  SECTION("pixels over particles have the coolwarm colour of the wave pressure") {
    FrameOptions options = hydrostatic_options();
    const double top = 0.5;  // kPa; the wave term reaches rho g a = 0.49 kPa at the surface
    options.wave_pressure_range = {RangeMode::fixed, -top, top};
    FieldRenderer renderer(options);
    const RgbImage image = renderer.render(tank.view(), FrameStyle::wave_pressure);
    write_png(image, output_path("wave_pressure.png"));
    REQUIRE(renderer.layout().panels.size() == 1);
    CHECK(renderer.wave_pressure_range()[0] == -top);
    CHECK(renderer.wave_pressure_range()[1] == top);
    const PanelLayout& panel = renderer.layout().panels[0];
    const Colormap map("coolwarm");
    const double dx = tank.particle_spacing;
    int checked = 0;
    for (const auto& [i, j] : std::vector<std::pair<int, int>>{{10, 95}, {50, 90}, {100, 95}, {150, 60}, {200, 97}, {330, 80}}) {
      const double x = (i + 0.5) * dx, z = (j + 0.5) * dx;
      const double wave_kpa = dynamic(x, z) / 1000.0;
      const RgbPixel expected = to_pixel(map.colour(wave_kpa, -top, top));
      const RgbPixel actual = pixel_at(image, panel, x, z);
      INFO("x = " << x << ", z = " << z << ", wave pressure " << wave_kpa << " kPa: rgb " << int(actual.red) << " "
                  << int(actual.green) << " " << int(actual.blue) << " expected " << int(expected.red) << " "
                  << int(expected.green) << " " << int(expected.blue));
      CHECK(colour_distance(actual, expected) <= 3);
      ++checked;
    }
    CHECK(checked == 6);
    // Under the crest (x = 0) warm, under the trough (x = 1 m) cool: red above blue and the reverse.
    const RgbPixel crest = pixel_at(image, panel, 0.105, 0.955), trough = pixel_at(image, panel, 1.005, 0.955);
    CHECK(crest.red > crest.blue + 60);
    CHECK(trough.blue > trough.red + 60);
  }

  SECTION("the default fixed range is symmetric: +-0.1 rho g depth rounded up") {
    FieldRenderer renderer(hydrostatic_options());
    renderer.render(tank.view(), FrameStyle::wave_pressure);
    CHECK(renderer.wave_pressure_range()[0] == Approx(-1.0));
    CHECK(renderer.wave_pressure_range()[1] == Approx(1.0));
  }
}

TEST_CASE("speed frame colours each fluid particle by |u| with the speed range and colour map", "[render][speed]") {
  // The synthetic tank's velocity: u = 0.5 (0.6 + 0.4 sin(pi x / L)), w = 0.05 cos(pi z / d).
  const FieldSnapshot tank = test_fields::hydrostatic_tank();
  FrameOptions options = hydrostatic_options();  // speed 0 .. 1 m/s, viridis
  FieldRenderer renderer(options);
  const RgbImage image = renderer.render(tank.view(), FrameStyle::speed);
  write_png(image, output_path("speed.png"));
  REQUIRE(renderer.layout().panels.size() == 1);
  CHECK(renderer.speed_range()[0] == 0.0);
  CHECK(renderer.speed_range()[1] == 1.0);
  const PanelLayout& panel = renderer.layout().panels[0];
  const Colormap map("viridis");
  const double dx = tank.particle_spacing, length = 4.0, depth = 1.0;
  int checked = 0;
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{10, 50}, {100, 20}, {200, 80}, {300, 5}, {390, 95}}) {
    const double x = (i + 0.5) * dx, z = (j + 0.5) * dx;
    const double u = 0.5 * (0.6 + 0.4 * std::sin(M_PI * x / length)), w = 0.05 * std::cos(M_PI * z / depth);
    const double speed = std::hypot(u, w);
    const RgbPixel expected = to_pixel(map.colour(speed, 0.0, 1.0));
    const RgbPixel actual = pixel_at(image, panel, x, z);
    INFO("x = " << x << ", z = " << z << ", |u| = " << speed << " m/s: rgb " << int(actual.red) << " "
                << int(actual.green) << " " << int(actual.blue) << " expected " << int(expected.red) << " "
                << int(expected.green) << " " << int(expected.blue));
    CHECK(colour_distance(actual, expected) <= 3);
    ++checked;
  }
  CHECK(checked == 5);
}

TEST_CASE("tile_images lays pictures out in rows and columns with gaps", "[render]") {
  auto filled = [](int width, int height, std::uint8_t value) {
    RgbImage image;
    image.width = width;
    image.height = height;
    image.pixels.assign(static_cast<std::size_t>(width) * height * 3, value);
    return image;
  };
  const RgbImage out = tile_images({{filled(10, 6, 10), filled(4, 4, 20)}, {filled(8, 8, 30)}}, 2, {255, 255, 255});
  REQUIRE(out.width == 2 + 10 + 2 + 4 + 2);
  REQUIRE(out.height == 2 + 6 + 2 + 8 + 2);
  CHECK(out.at(0, 0).red == 255);
  CHECK(out.at(2, 2).red == 10);        // first picture's corner
  CHECK(out.at(11, 7).red == 10);       // its last pixel
  CHECK(out.at(12, 7).red == 255);      // the gap
  CHECK(out.at(14, 3).red == 20);       // second picture, centred in its 6-high cell (rows 3..6)
  CHECK(out.at(14, 2).red == 255);
  CHECK(out.at(3, 10).red == 30);       // second row, centred in the 10-wide column (columns 3..10)
  CHECK(out.at(2, 10).red == 255);
  CHECK(out.at(15, 12).red == 255);     // no picture in row 2, column 2
  CHECK(tile_images({}).empty());
}
