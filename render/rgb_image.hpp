// 8-bit RGB pictures in memory (rows top to bottom) and their PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flumelab {

struct RgbPixel {
  std::uint8_t red = 0;
  std::uint8_t green = 0;
  std::uint8_t blue = 0;
};

// A picture as it appears on screen: row 0 is the top row, 3 bytes (R, G, B) per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  bool empty() const { return width <= 0 || height <= 0; }
  RgbPixel at(int column, int row) const;
  // Number of pixels that differ from the colour of the top-left pixel.
  std::size_t count_pixels_unlike_corner() const;
};

// A picture as OpenGL leaves it in memory: row 0 is the bottom row, 4 bytes (R, G, B, A) per
// pixel. Points into a buffer it does not own.
struct RgbaBuffer {
  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;

  bool empty() const { return pixels == nullptr || width <= 0 || height <= 0; }
};

// Writes the picture as a PNG file; throws std::runtime_error on failure.
void write_png(const RgbImage& image, const std::string& path);
// The same for a bottom-up RGBA buffer (alpha dropped, rows written top first), without a copy.
void write_png(const RgbaBuffer& buffer, const std::string& path);

// The RGB picture (top row first) of a bottom-up RGBA buffer.
RgbImage to_rgb_image(const RgbaBuffer& buffer);

// Reads an 8-bit RGB or RGBA PNG file (alpha dropped); throws std::runtime_error on failure.
RgbImage read_png(const std::string& path);

// Pictures laid out in rows (rows[r][c] at row r, column c), `gap` pixels of `background` between
// them and around; each row as high as its tallest picture, each column as wide as its widest,
// smaller pictures centred in their cell. Empty input gives an empty picture.
RgbImage tile_images(const std::vector<std::vector<RgbImage>>& rows, int gap = 8, RgbPixel background = {255, 255, 255});

// Largest per-channel difference between two colours (0..255).
int colour_distance(const RgbPixel& a, const RgbPixel& b);

}  // namespace flumelab
