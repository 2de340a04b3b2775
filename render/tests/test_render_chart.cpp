// Time-series charts through vtkChartXY and the OSMesa window: size, content, series colours, PNG round trip.
#include "render/chart_plot.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace flumelab;

namespace {

std::size_t pixels_near(const RgbImage& image, const RgbColour& colour, int tolerance) {
  const RgbPixel target{static_cast<std::uint8_t>(std::lround(255 * colour.red)),
                        static_cast<std::uint8_t>(std::lround(255 * colour.green)),
                        static_cast<std::uint8_t>(std::lround(255 * colour.blue))};
  std::size_t count = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (colour_distance(image.at(column, row), target) <= tolerance) ++count;
    }
  }
  return count;
}

}  // namespace

TEST_CASE("time-series chart with two named series, axis titles, legend and title", "[render][chart]") {
  ChartSeries sph;
  sph.name = "SPH";
  ChartSeries theory;
  theory.name = "theory";
  theory.style = SeriesStyle::dashed_line;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.025 * k;
    sph.x.push_back(t);
    sph.y.push_back(0.05 * std::sin(2.0 * M_PI * t / 2.0) + 0.002 * std::sin(17.0 * t));
    theory.x.push_back(t);
    theory.y.push_back(0.05 * std::sin(2.0 * M_PI * t / 2.0));
  }
  ChartOptions options;
  options.title = "Surface elevation at x = 5 m";
  options.y_title = "eta (m)";
  const std::string directory = FLUMELAB_RENDER_TEST_OUTPUT;
  std::filesystem::create_directories(directory);
  const std::string path = directory + "/chart_elevation.png";
  const RgbImage image = render_chart({sph, theory}, options);
  write_png(image, path);

  REQUIRE(image.width == 1280);
  REQUIRE(image.height == 720);
  CHECK(image.count_pixels_unlike_corner() > 5000);
  CHECK(pixels_near(image, chart_palette_colour(0), 10) > 800);  // SPH line (and legend sample)
  CHECK(pixels_near(image, chart_palette_colour(1), 10) > 300);  // dashed theory line
  std::size_t dark = 0;  // title, axis titles, labels, legend text
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      const RgbPixel p = image.at(column, row);
      if (p.red < 60 && p.green < 60 && p.blue < 60) ++dark;
    }
  }
  CHECK(dark > 1000);

  const RgbImage back = read_png(path);
  CHECK(back.width == image.width);
  CHECK(back.height == image.height);
  CHECK(back.pixels == image.pixels);
}

TEST_CASE("chart options: fixed ranges, points style and input checks", "[render][chart]") {
  ChartSeries points;
  points.name = "gauge";
  points.x = {0.0, 1.0, 2.0, 3.0};
  points.y = {0.0, 1.0, 4.0, 9.0};
  points.style = SeriesStyle::points;
  points.colour = RgbColour{0.8, 0.1, 0.1};
  ChartOptions options;
  options.width = 640;
  options.height = 480;
  options.x_range = std::array<double, 2>{0.0, 4.0};
  options.y_range = std::array<double, 2>{0.0, 10.0};
  const RgbImage image = render_chart({points}, options);
  CHECK(image.width == 640);
  CHECK(image.height == 480);
  CHECK(pixels_near(image, *points.colour, 12) > 40);
  ChartSeries broken;
  broken.x = {0.0, 1.0};
  broken.y = {0.0};
  CHECK_THROWS_AS(render_chart({broken}, options), std::invalid_argument);
}

TEST_CASE("the legend leaves room: a point in the top right corner stays visible", "[render][chart]") {
  // Figure 8's chart (stop 33's sweep, the same data and markers as plot-sweep) hid its largest
  // pressure under the legend. A fitted y axis now has headroom above the data: the top-right
  // point shows as many of its pixels as the same point drawn below the others (0.2 kPa).
  auto marker_pixels = [](double last_y) {
    ChartSeries high;
    high.name = "p_swl max, T = 1";
    high.x = {0.052, 0.065, 0.078};
    high.y = {0.430, 0.505, last_y};
    high.style = SeriesStyle::points;
    high.line_width = 8.0;
    high.colour = RgbColour{0.8, 0.1, 0.1};
    ChartSeries low;
    low.name = "p_swl min, T = 1";
    low.x = high.x;
    low.y = {-0.021, -0.069, -0.028};
    low.style = SeriesStyle::points;
    low.line_width = 5.0;
    ChartOptions options;
    options.title = "Figure 8: wave pressure at the still-water level against H_over_L";
    options.x_title = "H_over_L";
    options.y_title = "p (kPa)";
    return pixels_near(render_chart({high, low}, options), *high.colour, 12);
  };
  const std::size_t corner = marker_pixels(0.671), middle = marker_pixels(0.2);
  std::printf("legend headroom: red marker pixels with the last point at the top %zu, below the others %zu\n", corner,
              middle);
  CHECK(corner > 0.9 * middle);
}

TEST_CASE("the legend leaves room for six entries: figure 8's top-right point stays visible", "[render][chart]") {
  // Stop 34's full figure 8 (three periods, maxima and minima: six legend entries) hid the
  // T = 1.0 s, H = 0.12 m maximum again under the taller legend; the headroom now grows with the
  // legend's entries. The red point at the top right shows as many pixels as drawn low.
  auto marker_pixels = [](double last_y) {
    std::vector<ChartSeries> series;
    const double maxima[3][3] = {{0.430, 0.505, last_y}, {0.369, 0.473, 0.513}, {0.347, 0.382, 0.462}};
    const double minima[3][3] = {{-0.021, -0.069, -0.028}, {-0.024, -0.056, -0.053}, {-0.127, -0.097, -0.091}};
    const double x[3][3] = {{0.052, 0.065, 0.078}, {0.038, 0.047, 0.057}, {0.030, 0.037, 0.044}};
    // Maxima first (the T = 1.0 s one red, as drawn large), then the minima in colours far from it.
    for (int k = 0; k < 6; ++k) {
      const bool maximum = k < 3;
      const int period = k % 3;
      ChartSeries s;
      s.name = std::string(maximum ? "p_swl max" : "p_swl min") + ", T = " + std::to_string(1.0 + 0.2 * period).substr(0, 3);
      s.x.assign(x[period], x[period] + 3);
      s.y.assign(maximum ? maxima[period] : minima[period], (maximum ? maxima[period] : minima[period]) + 3);
      s.style = SeriesStyle::points;
      s.line_width = maximum ? 8.0 : 5.0;
      if (k == 0) s.colour = RgbColour{0.8, 0.1, 0.1};
      if (!maximum) s.colour = RgbColour{0.2, 0.2, 0.2 + 0.3 * period};
      series.push_back(s);
    }
    ChartOptions options;
    options.title = "Figure 8: wave pressure at the still-water level against H_over_L";
    options.x_title = "H_over_L";
    options.y_title = "p (kPa)";
    return pixels_near(render_chart(series, options), RgbColour{0.8, 0.1, 0.1}, 12);
  };
  const std::size_t corner = marker_pixels(0.671), middle = marker_pixels(0.2);
  std::printf("legend headroom, six entries: red marker pixels with the last point at the top %zu, below the others %zu\n",
              corner, middle);
  CHECK(corner > 0.9 * middle);
}
