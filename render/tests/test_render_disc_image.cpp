// CPU disc painting (DiscImage) and the background PNG writer: exact pixel coverage, laying
// discs under a frame, files identical to synchronous writes, failures reported.
#include "render/background_png_writer.hpp"
#include "render/disc_image.hpp"
#include "render/frame_layout.hpp"
#include "render/rgb_image.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

using namespace flumelab;

namespace {

std::string output_path(const std::string& name) {
  std::filesystem::create_directories(FLUMELAB_RENDER_TEST_OUTPUT);
  return std::string(FLUMELAB_RENDER_TEST_OUTPUT) + "/" + name;
}

// One panel showing the 2 m x 1 m window [0, 2] x [0, 1].
PanelLayout test_layout() {
  return make_frame_layout(640, 400, 1, FramingWindow{0.0, 2.0, 0.0, 1.0}).panels[0];
}

}  // namespace

TEST_CASE("a painted disc covers exactly the pixels whose centres lie within its radius", "[render][discs]") {
  const PanelLayout layout = test_layout();
  DiscImage image;
  const DiscImage::Colour white = {255, 255, 255}, red = {255, 0, 0};
  image.begin(layout, white);
  REQUIRE(image.width() >= static_cast<int>(layout.plot.width));
  REQUIRE(image.height() >= static_cast<int>(layout.plot.height));
  const double x = 0.737, z = 0.412, radius = 0.0313;  // m; a few pixels, off the pixel grid
  image.paint(x, z, radius, red);

  const int left = static_cast<int>(std::floor(layout.plot.left));
  const int top = static_cast<int>(std::floor(layout.plot.top));
  std::size_t inside = 0, wrong = 0;
  for (int row = 0; row < image.height(); ++row) {
    for (int column = 0; column < image.width(); ++column) {
      const auto centre = layout.to_world(left + column + 0.5, top + row + 0.5);
      const bool expected = std::hypot(centre[0] - x, centre[1] - z) <= radius;
      const bool painted = image.at(column, row) == red;
      inside += painted;
      wrong += painted != expected;
    }
  }
  const double area_pixels = M_PI * std::pow(radius * layout.pixels_per_metre, 2);
  std::printf("[discs] disc of %.2f px radius: %zu pixels painted, pi r^2 = %.1f, %zu misplaced\n",
              radius * layout.pixels_per_metre, inside, area_pixels, wrong);
  CHECK(wrong == 0);
  CHECK(std::abs(double(inside) - area_pixels) < 2.0 * M_PI * radius * layout.pixels_per_metre);  // one perimeter

  // A disc across the window's edge is cut there, not wrapped or written outside the image.
  image.paint(0.0, 0.5, 0.05, red);
  image.paint(2.0, 1.0, 0.05, red);
  CHECK(image.at(0, image.height() / 2) == red);
  CHECK(image.at(image.width() - 1, 0) == red);
}

TEST_CASE("discs laid under a frame fill only the pixels left in the background colour", "[render][discs]") {
  const PanelLayout layout = make_frame_layout(320, 200, 1, FramingWindow{0.0, 2.0, 0.0, 1.0}).panels[0];
  DiscImage image;
  const DiscImage::Colour white = {255, 255, 255}, blue = {0, 0, 255};
  image.begin(layout, white);
  image.paint(1.0, 0.5, 0.4, blue);
  const int width = 320, height = 200;
  std::vector<std::uint8_t> frame(4 * width * height, 255);
  // A "line" drawn by VTK through the disc's centre (screen row of z = 0.5), in black.
  const auto centre = layout.to_pixel(1.0, 0.5);
  const int line_row = static_cast<int>(std::floor(centre[1]));
  for (int column = 0; column < width; ++column) {
    std::uint8_t* pixel = &frame[4 * (static_cast<std::size_t>(height - 1 - line_row) * width + column)];
    pixel[0] = pixel[1] = pixel[2] = 0;
  }
  image.lay_under(frame.data(), width, height);
  const RgbImage picture = to_rgb_image(RgbaBuffer{frame.data(), width, height});
  const int centre_column = static_cast<int>(std::floor(centre[0]));
  CHECK(colour_distance(picture.at(centre_column, line_row), {0, 0, 0}) == 0);            // the line stays on top
  CHECK(colour_distance(picture.at(centre_column, line_row + 3), {0, 0, 255}) == 0);      // disc under it
  CHECK(colour_distance(picture.at(2, 2), {255, 255, 255}) == 0);                         // outside the plot
}

TEST_CASE("the background PNG writer writes the same files as write_png and reports failures", "[render][png]") {
  const int width = 97, height = 41;  // odd sizes: no row padding assumptions
  std::vector<std::uint8_t> rgba(4 * width * height);
  for (std::size_t k = 0; k < rgba.size(); ++k) rgba[k] = static_cast<std::uint8_t>((k * 37) % 251);
  const RgbaBuffer buffer{rgba.data(), width, height};
  const RgbImage expected = to_rgb_image(buffer);
  {
    BackgroundPngWriter writer(2);
    for (int k = 0; k < 5; ++k) writer.write(buffer, output_path("background_" + std::to_string(k) + ".png"));
    writer.finish();
    CHECK(writer.files_written() == 5);
  }
  for (int k = 0; k < 5; ++k) {
    const RgbImage read = read_png(output_path("background_" + std::to_string(k) + ".png"));
    CHECK(read.width == width);
    CHECK(read.pixels == expected.pixels);
  }
  write_png(expected, output_path("synchronous.png"));
  CHECK(read_png(output_path("synchronous.png")).pixels == expected.pixels);

  BackgroundPngWriter failing(1);
  const std::string bad = output_path("no_such_directory/frame.png");
  failing.write(buffer, bad);
  try {
    failing.finish();
    FAIL("finish() did not report the unwritable file");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(bad) != std::string::npos);
  }
  CHECK_THROWS_AS(failing.write(buffer, output_path("after_failure.png")), std::runtime_error);
  CHECK_FALSE(std::filesystem::exists(output_path("after_failure.png")));
}
