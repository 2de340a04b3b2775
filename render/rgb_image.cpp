// 8-bit RGB pictures in memory and their PNG files (written with libpng, read with vtkPNGReader).
#include "render/rgb_image.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace flumelab {

RgbPixel RgbImage::at(int column, int row) const {
  if (column < 0 || column >= width || row < 0 || row >= height) {
    throw std::out_of_range("RgbImage::at: pixel (" + std::to_string(column) + ", " + std::to_string(row) +
                            ") outside a " + std::to_string(width) + "x" + std::to_string(height) + " image");
  }
  const std::size_t offset = 3 * (static_cast<std::size_t>(row) * width + column);
  return {pixels[offset], pixels[offset + 1], pixels[offset + 2]};
}

std::size_t RgbImage::count_pixels_unlike_corner() const {
  if (empty()) return 0;
  std::size_t count = 0;
  for (std::size_t offset = 0; offset < pixels.size(); offset += 3) {
    if (pixels[offset] != pixels[0] || pixels[offset + 1] != pixels[1] || pixels[offset + 2] != pixels[2]) ++count;
  }
  return count;
}

int colour_distance(const RgbPixel& a, const RgbPixel& b) {
  return std::max({std::abs(a.red - b.red), std::abs(a.green - b.green), std::abs(a.blue - b.blue)});
}

namespace {

// Written with libpng directly: no row filter and zlib's fastest level. The frames are large
// flat areas (long runs of one colour, which deflate finds without a filter), so this is nearly
// as small as libpng's adaptive filters at its default level and several times faster (measured
// in the README), which matters at three pictures per output. Measured on bench-flume frames:
// the "sub" filter took as long and gave 14 % larger files; zlib's run-length strategy was slower
// and 40 % larger; libdeflate (levels 1-6) was 15-60 % slower than zlib level 1.
// row(k) gives the k-th row from the top; with_filler: 4 bytes per pixel, the fourth dropped.
template <class Row>
void write_png_rows(int width, int height, bool with_filler, Row row, const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw std::runtime_error("write_png: could not open " + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw std::runtime_error("write_png: could not write " + path);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (with_filler) png_set_filler(png, 0, PNG_FILLER_AFTER);  // on writing: strips the fourth byte
  for (int k = 0; k < height; ++k) png_write_row(png, const_cast<png_bytep>(row(k)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) throw std::runtime_error("write_png: could not write " + path);
}

}  // namespace

void write_png(const RgbImage& image, const std::string& path) {
  if (image.empty()) throw std::runtime_error("write_png: empty image for " + path);
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(image.width);
  write_png_rows(image.width, image.height, false,
                 [&](int k) { return image.pixels.data() + row_bytes * static_cast<std::size_t>(k); }, path);
}

void write_png(const RgbaBuffer& buffer, const std::string& path) {
  if (buffer.empty()) throw std::runtime_error("write_png: empty image for " + path);
  const std::size_t row_bytes = 4 * static_cast<std::size_t>(buffer.width);
  write_png_rows(buffer.width, buffer.height, true,
                 [&](int k) { return buffer.pixels + row_bytes * static_cast<std::size_t>(buffer.height - 1 - k); },
                 path);
}

RgbImage to_rgb_image(const RgbaBuffer& buffer) {
  RgbImage image;
  if (buffer.empty()) return image;
  image.width = buffer.width;
  image.height = buffer.height;
  image.pixels.resize(3 * static_cast<std::size_t>(buffer.width) * buffer.height);
  std::uint8_t* target = image.pixels.data();
  for (int row = 0; row < buffer.height; ++row) {
    const std::uint8_t* source = buffer.pixels + 4 * static_cast<std::size_t>(buffer.width) * (buffer.height - 1 - row);
    for (int column = 0; column < buffer.width; ++column, source += 4, target += 3) {
      target[0] = source[0];
      target[1] = source[1];
      target[2] = source[2];
    }
  }
  return image;
}

RgbImage read_png(const std::string& path) {
  if (!std::ifstream(path).good()) throw std::runtime_error("read_png: cannot open " + path);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  vtkDataArray* scalars = data ? data->GetPointData()->GetScalars() : nullptr;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars);
  if (!bytes || bytes->GetNumberOfComponents() < 3) throw std::runtime_error("read_png: not an 8-bit RGB PNG: " + path);
  int dimensions[3];
  data->GetDimensions(dimensions);
  RgbImage image;
  image.width = dimensions[0];
  image.height = dimensions[1];
  image.pixels.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  const int components = bytes->GetNumberOfComponents();
  for (int row = 0; row < image.height; ++row) {
    const unsigned char* source = bytes->GetPointer(0) +
                                  static_cast<std::size_t>(components) * image.width * (image.height - 1 - row);
    std::uint8_t* target = image.pixels.data() + 3 * static_cast<std::size_t>(image.width) * row;
    for (int column = 0; column < image.width; ++column) {
      std::copy(source + components * column, source + components * column + 3, target + 3 * column);
    }
  }
  return image;
}

RgbImage tile_images(const std::vector<std::vector<RgbImage>>& rows, int gap, RgbPixel background) {
  std::vector<int> row_height(rows.size(), 0), column_width;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (column_width.size() <= c) column_width.resize(c + 1, 0);
      column_width[c] = std::max(column_width[c], rows[r][c].width);
      row_height[r] = std::max(row_height[r], rows[r][c].height);
    }
  RgbImage out;
  if (column_width.empty()) return out;
  gap = std::max(gap, 0);
  out.width = gap;
  for (int w : column_width) out.width += w + gap;
  out.height = gap;
  for (int h : row_height) out.height += h + gap;
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (std::size_t k = 0; k < out.pixels.size(); k += 3) {
    out.pixels[k] = background.red;
    out.pixels[k + 1] = background.green;
    out.pixels[k + 2] = background.blue;
  }
  int top = gap;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int left = gap;
    for (std::size_t c = 0; c < column_width.size(); ++c) {
      if (c < rows[r].size() && !rows[r][c].empty()) {
        const RgbImage& picture = rows[r][c];
        const int x0 = left + (column_width[c] - picture.width) / 2;
        const int y0 = top + (row_height[r] - picture.height) / 2;
        for (int y = 0; y < picture.height; ++y)
          std::copy_n(&picture.pixels[static_cast<std::size_t>(y) * picture.width * 3], picture.width * 3,
                      &out.pixels[(static_cast<std::size_t>(y0 + y) * out.width + x0) * 3]);
      }
      left += column_width[c] + gap;
    }
    top += row_height[r] + gap;
  }
  return out;
}

}  // namespace flumelab
