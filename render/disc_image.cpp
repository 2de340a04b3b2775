// Particles painted as discs into an image on the CPU (a software splat) and laid under a VTK frame.
#include "render/disc_image.hpp"

#include <algorithm>
#include <cmath>

namespace flumelab {

DiscImage::Colour DiscImage::to_bytes(const RgbColour& colour) {
  auto byte = [](double value) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
  };
  return {byte(colour.red), byte(colour.green), byte(colour.blue)};
}

void DiscImage::begin(const PanelLayout& layout, const Colour& background) {
  layout_ = layout;
  background_ = background;
  const PixelRectangle& plot = layout.plot;
  const double left = std::floor(plot.left), right = std::ceil(plot.left + plot.width);
  const double top = std::floor(plot.top), bottom = std::ceil(plot.top + plot.height);
  first_column_ = static_cast<int>(left);
  first_row_ = static_cast<int>(top);
  width_ = std::max(1, static_cast<int>(right - left));
  height_ = std::max(1, static_cast<int>(bottom - top));
  const std::size_t count = static_cast<std::size_t>(width_) * height_;
  pixels_.resize(3 * count);
  if (background[0] == background[1] && background[1] == background[2]) {
    std::fill(pixels_.begin(), pixels_.end(), background[0]);
  } else {
    for (std::size_t k = 0; k < count; ++k) std::copy(background.begin(), background.end(), &pixels_[3 * k]);
  }
}

void DiscImage::paint(double x, double z, double radius, const Colour& colour) {
  const auto centre = layout_.to_pixel(x, z);
  const double column = centre[0] - first_column_;  // continuous; pixel k covers [k, k + 1)
  const double row = centre[1] - first_row_;
  const double r = radius * layout_.pixels_per_metre;
  const int row_first = std::max(0, static_cast<int>(std::ceil(row - r - 0.5)));
  const int row_last = std::min(height_ - 1, static_cast<int>(std::floor(row + r - 0.5)));
  for (int j = row_first; j <= row_last; ++j) {
    const double dy = j + 0.5 - row;
    const double reach_squared = r * r - dy * dy;
    if (reach_squared < 0.0) continue;
    const double reach = std::sqrt(reach_squared);
    const int first = std::max(0, static_cast<int>(std::ceil(column - reach - 0.5)));
    const int last = std::min(width_ - 1, static_cast<int>(std::floor(column + reach - 0.5)));
    std::uint8_t* pixel = pixels_.data() + 3 * (static_cast<std::size_t>(j) * width_ + first);
    for (int i = first; i <= last; ++i, pixel += 3) {
      pixel[0] = colour[0];
      pixel[1] = colour[1];
      pixel[2] = colour[2];
    }
  }
}

void DiscImage::lay_under(std::uint8_t* frame, int frame_width, int frame_height) const {
  const int column_first = std::max(0, first_column_);
  const int column_last = std::min(frame_width - 1, first_column_ + width_ - 1);
  const int row_first = std::max(0, first_row_);
  const int row_last = std::min(frame_height - 1, first_row_ + height_ - 1);
  for (int screen_row = row_first; screen_row <= row_last; ++screen_row) {
    std::uint8_t* target =
        frame + 4 * (static_cast<std::size_t>(frame_height - 1 - screen_row) * frame_width + column_first);
    const std::uint8_t* source =
        pixels_.data() + 3 * (static_cast<std::size_t>(screen_row - first_row_) * width_ + (column_first - first_column_));
    for (int column = column_first; column <= column_last; ++column, target += 4, source += 3) {
      if (target[0] == background_[0] && target[1] == background_[1] && target[2] == background_[2]) {
        target[0] = source[0];
        target[1] = source[1];
        target[2] = source[2];
      }
    }
  }
}

DiscImage::Colour DiscImage::at(int column, int row) const {
  const std::uint8_t* pixel = pixels_.data() + 3 * (static_cast<std::size_t>(row) * width_ + column);
  return {pixel[0], pixel[1], pixel[2]};
}

}  // namespace flumelab
