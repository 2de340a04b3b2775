// Particles drawn as flat discs into an RGB image on the CPU, laid under a finished VTK frame.
#pragma once

#include "render/colormaps.hpp"
#include "render/frame_layout.hpp"
#include "render/rgb_image.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace flumelab {

// A picture of a panel's plot area, one pixel per screen pixel (the plot area rounded out to
// whole pixels), on which particles are painted as discs: every pixel whose centre lies within
// the radius, as a hard-edged GPU splat covers. After VTK has drawn the frame, lay_under() copies
// the discs into the frame's pixels that VTK left in the background colour, so lines, arrows and
// text drawn by VTK stay on top (nothing else is drawn inside a plot area).
//
// It replaces per-particle splats of vtkPointGaussianMapper: their fragment shading in llvmpipe
// cost about 14 ms of a 1280 x 720 frame at 10^4 particles, and showing a CPU image as a VTK
// texture still cost about 5 ms (upload and textured quad); painting and laying under cost
// about 1 ms.
class DiscImage {
 public:
  using Colour = std::array<std::uint8_t, 3>;

  // Sizes the image to the layout's plot area and fills it with the background colour.
  void begin(const PanelLayout& layout, const Colour& background);
  // Paints a disc of the given radius (m) centred on the flume point (x, z).
  void paint(double x, double z, double radius, const Colour& colour);
  // Copies the discs into `frame` (bottom-up RGBA, the whole picture) wherever the frame shows
  // the background colour. The image must have been begun for this frame's layout.
  void lay_under(std::uint8_t* frame, int frame_width, int frame_height) const;

  int width() const { return width_; }
  int height() const { return height_; }
  // Colour of image pixel (column, row), row 0 at the top as on screen.
  Colour at(int column, int row) const;

  // 8-bit colour of a colour in 0..1, rounded as OpenGL rounds it.
  static Colour to_bytes(const RgbColour& colour);

 private:
  std::vector<std::uint8_t> pixels_;  // RGB, rows top to bottom
  int width_ = 0;
  int height_ = 0;
  int first_column_ = 0;  // screen column and row of image pixel (0, 0)
  int first_row_ = 0;
  Colour background_ = {255, 255, 255};
  PanelLayout layout_;
};

}  // namespace flumelab
