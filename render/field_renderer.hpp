// Pictures of one output step (figure-10 style): pressure field, velocity field, or both side by side.
#pragma once

#include "render/field_snapshot.hpp"
#include "render/frame_layout.hpp"
#include "render/render_surface.hpp"
#include "render/rgb_image.hpp"

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace flumelab {

enum class FrameStyle {
  pressure,      // (a) fluid coloured by pressure (kPa), walls grey, still-water line
  velocity,      // (b) arrows on a regular sample grid coloured by speed (m/s), reference arrow
  side_by_side,  // (c) both panels in one picture
  wave_pressure, // (d) fluid coloured by the wave pressure p - rho g (SWL - z)+ (kPa), diverging colours
  speed,         // (e) fluid coloured by its speed |u| (m/s), the speed range and colour map
};

enum class RangeMode {
  fixed,      // one range for every frame of the renderer, so frames of a run compare
  automatic,  // each frame's own minimum and maximum
};

// Colour range of one quantity. With `fixed` and NaN bounds the renderer derives them from the
// first frame it draws and keeps them for all later frames: pressure 0 .. rho g depth (kPa),
// speed 0 .. the larger of 1.2 times the fastest fluid particle and 0.1 sqrt(g depth) (m/s),
// both rounded up to a round number; depth is the still-water level above the lowest fluid
// particle. Arrows of speeds above the range are drawn at most 1.5 sample spacings long.
struct ColourRange {
  RangeMode mode = RangeMode::fixed;
  double minimum = std::numeric_limits<double>::quiet_NaN();
  double maximum = std::numeric_limits<double>::quiet_NaN();
};

struct FrameOptions {
  int width = 1280;   // pixels
  int height = 720;
  std::optional<FramingWindow> framing;  // default: all particles of the first frame, plus one spacing
  std::string colormap = "viridis";      // see Colormap::names()
  ColourRange pressure_range;            // kPa
  ColourRange speed_range;               // m/s
  // Wave pressure: the pressure minus the still-water pressure at the particle's height,
  // p - rho g max(SWL - z, 0), in kPa; the hydrostatic gradient that dominates the total pressure
  // is gone and what the waves do shows. Fixed default: -r .. r with r = 0.1 rho g depth rounded up.
  ColourRange wave_pressure_range;       // kPa
  std::string wave_pressure_colormap = "coolwarm";  // diverging: zero in the middle
  double reference_density = 1000.0;     // kg/m^3, for the default pressure range
  double gravity = 9.81;                 // m/s^2
  double particle_size = 1.5;            // disc diameter in particle spacings (>= 1.42 closes the gaps)
  bool smooth_pressure = false;          // also draw the SPH-interpolated pressure field on a grid
  double smooth_cell_pixels = 2.0;       // grid cell of that field, in pixels
  double arrow_spacing = 0.0;            // m between velocity samples (0: about 32 pixels)
  double reference_speed = 0.0;          // m/s of the reference arrow (0: a round number near the range top)
};

// Draws frames on a RenderSurface. Keep one renderer for a run: the VTK pipeline, the compiled
// shaders and the fixed colour ranges are reused from frame to frame.
class FieldRenderer {
 public:
  // Off screen through OSMesa, no display: an OffscreenContext of the options' size, owned by the
  // renderer. Defined in the headless library flumelab_render (offscreen_field_renderer.cpp),
  // so a program that does not link it (the GUI) cannot create one by accident.
  explicit FieldRenderer(const FrameOptions& options = {});
  // On a surface the caller keeps (current on the calling thread while the renderer draws, and
  // alive until the renderer is gone); the surface is resized to the options' size. The renderer
  // takes its VTK renderers off the surface's window when it is destroyed.
  FieldRenderer(const FrameOptions& options, RenderSurface& surface);
  // On a surface the renderer owns.
  FieldRenderer(const FrameOptions& options, std::unique_ptr<RenderSurface> surface);
  ~FieldRenderer();
  FieldRenderer(const FieldRenderer&) = delete;
  FieldRenderer& operator=(const FieldRenderer&) = delete;

  RgbImage render(const FieldView& view, FrameStyle style);
  void write_png(const FieldView& view, FrameStyle style, const std::string& path);
  // Renders and returns the picture where OSMesa drew it (bottom-up RGBA, no copy); valid until
  // the renderer draws again. For writers that take the pixels elsewhere (BackgroundPngWriter).
  RgbaBuffer render_in_place(const FieldView& view, FrameStyle style);

  const FrameOptions& options() const;
  // Geometry of the last frame (panels left to right: pressure, then velocity).
  const FrameLayout& layout() const;
  // Colour ranges of the last frame: pressure in kPa, speed in m/s.
  std::array<double, 2> pressure_range() const;
  std::array<double, 2> speed_range() const;
  std::array<double, 2> wave_pressure_range() const;  // kPa
  // Speed of the reference arrow of the last velocity frame (m/s).
  double reference_speed() const;

 private:
  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

// Wave pressure of particle i (Pa): p - rho g max(SWL - z, 0); the pressure itself without a
// still-water level (NaN).
double wave_pressure(const FieldView& view, std::size_t i, double reference_density, double gravity);

// One-off convenience: a headless renderer for a single picture (flumelab_render).
void write_field_png(const FieldView& view, FrameStyle style, const std::string& path,
                     const FrameOptions& options = {});

// Round number at or above a positive value: the next multiple of half its power of ten.
double round_up_nicely(double value);
// Round number (1, 2 or 5 times a power of ten) at or below a positive value.
double round_down_nicely(double value);

}  // namespace flumelab
