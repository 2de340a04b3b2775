// Pieces shared by the pressure and velocity pictures: particle discs, lines, text, scalar bars, camera.
#pragma once

#include "render/colormaps.hpp"
#include "render/disc_image.hpp"
#include "render/field_snapshot.hpp"
#include "render/frame_layout.hpp"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>
#include <string>

namespace flumelab {

struct FrameOptions;

// What a panel needs to draw one frame.
struct PanelFrame {
  const FieldView* view = nullptr;
  const PanelLayout* layout = nullptr;
  const FrameOptions* options = nullptr;
  const Colormap* colormap = nullptr;
  double minimum = 0.0;  // colour range
  double maximum = 1.0;
  int image_width = 0;
  int image_height = 0;
  std::string heading;  // panel name shown at the right of the heading band ("" for none)
};

// Depth of each layer along the camera axis (larger is nearer the viewer).
namespace layer_depth {
constexpr double smooth_field = -0.02;
constexpr double particles = 0.0;
constexpr double walls = 0.002;
constexpr double still_water_line = 0.01;
constexpr double arrows = 0.02;
}  // namespace layer_depth

// Particles drawn by VTK as flat discs in one colour (vtkPointGaussianMapper with a disc splat, no
// lighting): the walls over the smooth pressure field. The point set can also carry one scalar per
// particle (the fluid's pressures as that field's source). Frames without the smooth field paint
// particles on the CPU instead (DiscImage).
class DiscLayer {
 public:
  DiscLayer();
  vtkActor* actor() const { return actor_; }
  vtkPolyData* cloud() const { return cloud_; }
  // Resizes the point set; write the coordinates through coordinates() (x, z, 0 per particle).
  void resize(std::size_t count, bool with_scalars);
  float* coordinates();
  float* scalars();
  void finish_update();  // marks the arrays modified after writing them
  void set_radius(double radius);
  void set_uniform_colour(const RgbColour& colour);

 private:
  vtkSmartPointer<vtkPolyData> cloud_;
  vtkSmartPointer<vtkFloatArray> scalars_;
  vtkSmartPointer<vtkPointGaussianMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

// Copies the particles inside the window (with a margin) into a fluid and a boundary layer;
// fluid_value(i), when given, fills the fluid scalars. Returns the number of fluid particles.
template <class FluidValue>
std::size_t fill_particle_layers(const FieldView& view, const FramingWindow& window, double margin,
                                 DiscLayer& fluid, DiscLayer& boundary, bool fluid_scalars, FluidValue fluid_value);

// Horizontal line across the window at height z (the still-water level).
class LevelLine {
 public:
  LevelLine();
  vtkActor* actor() const { return actor_; }
  void update(const FramingWindow& window, double z, double line_width);

 private:
  vtkSmartPointer<vtkPolyData> line_;
  vtkSmartPointer<vtkActor> actor_;
};

// Text placed in image pixels (display coordinates of the whole picture).
vtkSmartPointer<vtkTextActor> make_text(int font_size, bool bold = false);
// justification: 0 left, 1 centre, 2 right; vertical: 0 bottom, 1 centre, 2 top.
void place_text(vtkTextActor* text, const std::string& content, double column, double row, int image_height,
                int justification, int vertical_justification, int font_size);

// Fills `table` from the colour map for [minimum, maximum] unless `filled_range` says it already
// holds that range (a refilled table makes VTK rebuild the scalar bar's labels and texture).
void refill_lookup_table(const Colormap& colormap, vtkLookupTable* table, std::array<double, 2>& filled_range,
                         double minimum, double maximum);

// Vertical scalar bar with title and labels in black, placed in a rectangle of a panel.
vtkSmartPointer<vtkScalarBarActor> make_scalar_bar();
void place_scalar_bar(vtkScalarBarActor* bar, vtkScalarsToColors* table, const std::string& title,
                      const PixelRectangle& where, const PixelRectangle& panel, int image_height);

// Parallel camera looking down -z that maps the panel's framing window onto its plot area.
void set_panel_camera(vtkRenderer* renderer, const PanelLayout& layout, int image_width, int image_height);

// Particle spacing of a view: its own, or estimated from the area its particles cover.
double effective_spacing(const FieldView& view);

// Time label, e.g. "t = 6.54 s".
std::string time_label(double time);

// Shared text of a panel's heading band: time label at the left, panel name at the right.
void place_heading(vtkTextActor* time_text, vtkTextActor* heading_text, const PanelFrame& frame);

// Label format with enough decimals for the range of a scalar bar ("%.1f", "%.2f", ...).
std::string label_format(double minimum, double maximum);

// Paints the particles of a view that touch the panel's window onto `image` (already begun): the
// fluid first, in fluid_colour(i), then the boundary particles in `wall`, so that walls cover
// the fluid as their layer depths order them.
template <class FluidColour>
void paint_particles(const FieldView& view, const PanelLayout& layout, double radius, DiscImage& image,
                     FluidColour fluid_colour, const DiscImage::Colour& wall);

// ---- template implementation ----

template <class FluidColour>
void paint_particles(const FieldView& view, const PanelLayout& layout, double radius, DiscImage& image,
                     FluidColour fluid_colour, const DiscImage::Colour& wall) {
  const FramingWindow& window = layout.window;
  const double x_min = window.x_min - radius, x_max = window.x_max + radius;
  const double z_min = window.z_min - radius, z_max = window.z_max + radius;
  for (int pass = 0; pass < 2; ++pass) {
    const bool fluid_pass = pass == 0;
    for (std::size_t i = 0; i < view.count; ++i) {
      if ((view.kind_of(i) == particle_kind::fluid) != fluid_pass) continue;
      const Eigen::Vector2d& r = view.position[i];
      if (r.x() < x_min || r.x() > x_max || r.y() < z_min || r.y() > z_max) continue;
      image.paint(r.x(), r.y(), radius, fluid_pass ? fluid_colour(i) : wall);
    }
  }
}

template <class FluidValue>
std::size_t fill_particle_layers(const FieldView& view, const FramingWindow& window, double margin,
                                 DiscLayer& fluid, DiscLayer& boundary, bool fluid_scalars, FluidValue fluid_value) {
  const double x_min = window.x_min - margin, x_max = window.x_max + margin;
  const double z_min = window.z_min - margin, z_max = window.z_max + margin;
  std::size_t fluid_count = 0, boundary_count = 0;
  for (std::size_t i = 0; i < view.count; ++i) {
    const Eigen::Vector2d& r = view.position[i];
    if (r.x() < x_min || r.x() > x_max || r.y() < z_min || r.y() > z_max) continue;
    (view.kind_of(i) == particle_kind::fluid ? fluid_count : boundary_count)++;
  }
  fluid.resize(fluid_count, fluid_scalars);
  boundary.resize(boundary_count, false);
  float* fluid_xyz = fluid.coordinates();
  float* fluid_scalar = fluid_scalars ? fluid.scalars() : nullptr;
  float* boundary_xyz = boundary.coordinates();
  for (std::size_t i = 0; i < view.count; ++i) {
    const Eigen::Vector2d& r = view.position[i];
    if (r.x() < x_min || r.x() > x_max || r.y() < z_min || r.y() > z_max) continue;
    float*& target = view.kind_of(i) == particle_kind::fluid ? fluid_xyz : boundary_xyz;
    target[0] = static_cast<float>(r.x());
    target[1] = static_cast<float>(r.y());
    target[2] = 0.0f;
    target += 3;
    if (fluid_scalar && view.kind_of(i) == particle_kind::fluid) *fluid_scalar++ = static_cast<float>(fluid_value(i));
  }
  fluid.finish_update();
  boundary.finish_update();
  return fluid_count;
}

}  // namespace flumelab
