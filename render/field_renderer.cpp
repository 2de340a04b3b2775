// Pictures of one output step: colour ranges, framing, layout, and the panels drawn off screen.
#include "render/field_renderer.hpp"

#include "render/colormaps.hpp"
#include "render/pressure_frame.hpp"
#include "render/scene_parts.hpp"
#include "render/velocity_frame.hpp"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace flumelab {

double round_up_nicely(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return 1.0;
  const double step = 0.5 * std::pow(10.0, std::floor(std::log10(value)));
  return std::ceil(value / step * (1.0 - 1e-12)) * step;
}

double round_down_nicely(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double factor : {5.0, 2.0, 1.0}) {
    if (factor * decade <= value * (1.0 + 1e-12)) return factor * decade;
  }
  return decade;
}

double wave_pressure(const FieldView& view, std::size_t i, double reference_density, double gravity) {
  const double p = view.pressure ? view.pressure[i] : 0.0;
  if (!std::isfinite(view.still_water_level)) return p;
  return p - reference_density * gravity * std::max(view.still_water_level - view.position[i].y(), 0.0);
}

namespace {

// Height of the still water above the lowest fluid particle (or the fluid's height without a level).
double water_depth(const FieldView& view) {
  double lowest = INFINITY, highest = -INFINITY;
  for (std::size_t i = 0; i < view.count; ++i) {
    if (view.kind_of(i) != particle_kind::fluid) continue;
    lowest = std::min(lowest, view.position[i].y());
    highest = std::max(highest, view.position[i].y());
  }
  if (!std::isfinite(lowest)) return 0.0;
  const double top = std::isfinite(view.still_water_level) ? view.still_water_level : highest;
  return std::max(top - lowest, 0.0);
}

// Range of fluid values value(i) over the view.
template <class Value>
std::array<double, 2> fluid_extent(const FieldView& view, Value value) {
  double low = INFINITY, high = -INFINITY;
  for (std::size_t i = 0; i < view.count; ++i) {
    if (view.kind_of(i) != particle_kind::fluid) continue;
    const double v = value(i);
    low = std::min(low, v);
    high = std::max(high, v);
  }
  if (!std::isfinite(low)) return {0.0, 1.0};
  if (high <= low) high = low + std::max(1e-9, 1e-6 * std::abs(low));
  return {low, high};
}

std::array<double, 2> resolve_range(const ColourRange& requested, std::optional<std::array<double, 2>>& frozen,
                                    const std::array<double, 2>& derived_default,
                                    const std::array<double, 2>& frame_extent) {
  if (requested.mode == RangeMode::automatic) return frame_extent;
  if (!frozen) {
    std::array<double, 2> range = {std::isnan(requested.minimum) ? derived_default[0] : requested.minimum,
                                   std::isnan(requested.maximum) ? derived_default[1] : requested.maximum};
    if (!(range[1] > range[0])) range[1] = range[0] + 1.0;
    frozen = range;
  }
  return *frozen;
}

}  // namespace

// Every style has its own panels, and all their renderers stay in the window: a style's frame
// only switches the others' drawing off. Removing a renderer from a VTK window releases its
// graphics resources, and a panel moved between layouts rebuilds its scalar bar and text
// textures, so with one shared set of panels each picture re-created them all (render/README.md
// has the measurements).
struct FieldRenderer::Pipeline {
  FrameOptions options;
  Colormap colormap;
  Colormap wave_colormap;
  std::unique_ptr<RenderSurface> owned_surface;  // before the VTK scene, so that it is destroyed after it
  RenderSurface& surface;
  vtkSmartPointer<vtkRenderer> title_renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkTextActor> title_text = make_text(20, true);
  PressurePanel pressure_alone;    // FrameStyle::pressure
  VelocityPanel velocity_alone;    // FrameStyle::velocity
  PressurePanel pressure_beside;   // FrameStyle::side_by_side, left
  VelocityPanel velocity_beside;   // FrameStyle::side_by_side, right
  PressurePanel wave_alone{PressureQuantity::wave};  // FrameStyle::wave_pressure
  PressurePanel speed_alone{PressureQuantity::speed};  // FrameStyle::speed
  std::optional<FramingWindow> frozen_framing;
  std::optional<std::array<double, 2>> frozen_pressure_range;
  std::optional<std::array<double, 2>> frozen_speed_range;
  std::optional<std::array<double, 2>> frozen_wave_range;
  FrameLayout layout;
  std::array<double, 2> pressure_range = {0.0, 1.0};
  std::array<double, 2> speed_range = {0.0, 1.0};
  std::array<double, 2> wave_range = {-1.0, 1.0};
  const VelocityPanel* last_velocity = &velocity_alone;

  Pipeline(const FrameOptions& frame_options, std::unique_ptr<RenderSurface> owned, RenderSurface& target)
      : options(frame_options),
        colormap(frame_options.colormap),
        wave_colormap(frame_options.wave_pressure_colormap),
        owned_surface(std::move(owned)),
        surface(target) {
    surface.resize(options.width, options.height);
    title_renderer->SetBackground(1.0, 1.0, 1.0);
    title_renderer->AddActor2D(title_text);
    vtkRenderWindow* window = surface.window();
    window->AddRenderer(title_renderer);
    for (vtkRenderer* renderer : renderers()) {
      if (renderer == title_renderer) continue;
      renderer->DrawOff();
      window->AddRenderer(renderer);
    }
  }

  // A borrowed surface outlives this pipeline: its window lets go of the renderers (releasing
  // their graphics resources while the context is current).
  ~Pipeline() {
    if (owned_surface) return;
    vtkRenderWindow* window = surface.window();
    window->MakeCurrent();
    for (vtkRenderer* renderer : renderers()) {
      renderer->ReleaseGraphicsResources(window);
      window->RemoveRenderer(renderer);
    }
  }

  std::array<vtkRenderer*, 7> renderers() {
    return {title_renderer.Get(), pressure_alone.renderer(), velocity_alone.renderer(), pressure_beside.renderer(),
            velocity_beside.renderer(), wave_alone.renderer(), speed_alone.renderer()};
  }

  void show(FrameStyle style) {
    pressure_alone.renderer()->SetDraw(style == FrameStyle::pressure);
    velocity_alone.renderer()->SetDraw(style == FrameStyle::velocity);
    pressure_beside.renderer()->SetDraw(style == FrameStyle::side_by_side);
    velocity_beside.renderer()->SetDraw(style == FrameStyle::side_by_side);
    wave_alone.renderer()->SetDraw(style == FrameStyle::wave_pressure);
    speed_alone.renderer()->SetDraw(style == FrameStyle::speed);
  }

  FramingWindow framing(const FieldView& view) {
    if (options.framing) return *options.framing;
    if (!frozen_framing) {
      const auto bounds = particle_bounds(view);
      const double margin = effective_spacing(view);
      FramingWindow window{bounds[0] - margin, bounds[1] + margin, bounds[2] - margin, bounds[3] + margin};
      if (std::isfinite(view.still_water_level)) window.z_max = std::max(window.z_max, view.still_water_level + margin);
      frozen_framing = window;
    }
    return *frozen_framing;
  }

  void update_ranges(const FieldView& view) {
    const double depth = water_depth(view);
    const double g = options.gravity;
    const std::array<double, 2> pressure_default = {
        0.0, round_up_nicely(options.reference_density * g * depth / 1000.0)};
    const auto pressure_extent =
        fluid_extent(view, [&view](std::size_t i) { return view.pressure ? view.pressure[i] / 1000.0 : 0.0; });
    auto speed_extent =
        fluid_extent(view, [&view](std::size_t i) { return view.velocity ? view.velocity[i].norm() : 0.0; });
    speed_extent[0] = 0.0;
    const double fastest = view.velocity ? speed_extent[1] : 0.0;
    const std::array<double, 2> speed_default = {
        0.0, round_up_nicely(std::max(1.2 * fastest, 0.1 * std::sqrt(g * depth)))};
    pressure_range = resolve_range(options.pressure_range, frozen_pressure_range, pressure_default, pressure_extent);
    speed_range = resolve_range(options.speed_range, frozen_speed_range, speed_default, speed_extent);
    const double wave_top = round_up_nicely(0.1 * options.reference_density * g * depth / 1000.0);
    const double density = options.reference_density;
    const auto wave_extent = fluid_extent(
        view, [&view, density, g](std::size_t i) { return wave_pressure(view, i, density, g) / 1000.0; });
    wave_range = resolve_range(options.wave_pressure_range, frozen_wave_range, {-wave_top, wave_top}, wave_extent);
  }

  void place_title(const FieldView& view) {
    const int height = options.height;
    const int font_size = std::max(12, static_cast<int>(std::lround(0.034 * height)));
    const auto viewport = layout.title_band.normalized(options.width, height);
    title_renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    title_text->SetVisibility(!view.title.empty());
    place_text(title_text, view.title, 0.5 * options.width, layout.title_band.top + 0.55 * layout.title_band.height,
               height, 1, 1, font_size);
  }
};

FieldRenderer::FieldRenderer(const FrameOptions& options, RenderSurface& surface)
    : pipeline_(std::make_unique<Pipeline>(options, nullptr, surface)) {}

FieldRenderer::FieldRenderer(const FrameOptions& options, std::unique_ptr<RenderSurface> surface) {
  RenderSurface& target = *surface;
  pipeline_ = std::make_unique<Pipeline>(options, std::move(surface), target);
}

FieldRenderer::~FieldRenderer() = default;

RgbaBuffer FieldRenderer::render_in_place(const FieldView& view, FrameStyle style) {
  view.check();
  Pipeline& p = *pipeline_;
  const bool both = style == FrameStyle::side_by_side;
  p.layout = make_frame_layout(p.options.width, p.options.height, both ? 2 : 1, p.framing(view));
  p.update_ranges(view);
  p.show(style);
  p.place_title(view);

  PanelFrame frame;
  frame.view = &view;
  frame.options = &p.options;
  frame.colormap = &p.colormap;
  frame.image_width = p.options.width;
  frame.image_height = p.options.height;
  const bool wave = style == FrameStyle::wave_pressure;
  const bool speed = style == FrameStyle::speed;
  PressurePanel* pressure =
      style == FrameStyle::velocity
          ? nullptr
          : (speed ? &p.speed_alone : (wave ? &p.wave_alone : (both ? &p.pressure_beside : &p.pressure_alone)));
  VelocityPanel* velocity = style == FrameStyle::pressure || wave || speed
                                ? nullptr
                                : (both ? &p.velocity_beside : &p.velocity_alone);
  std::size_t panel = 0;
  if (pressure) {
    frame.layout = &p.layout.panels[panel++];
    frame.minimum = speed ? p.speed_range[0] : (wave ? p.wave_range[0] : p.pressure_range[0]);
    frame.maximum = speed ? p.speed_range[1] : (wave ? p.wave_range[1] : p.pressure_range[1]);
    frame.heading = both ? "(a) pressure" : "";
    if (wave) frame.colormap = &p.wave_colormap;
    pressure->update(frame);
    frame.colormap = &p.colormap;
  }
  if (velocity) {
    frame.layout = &p.layout.panels[panel++];
    frame.minimum = p.speed_range[0];
    frame.maximum = p.speed_range[1];
    frame.heading = both ? "(b) velocity" : "";
    velocity->update(frame);
    p.last_velocity = velocity;
  }
  p.surface.render();
  const RgbaBuffer picture = p.surface.frame();
  // The particles go under what VTK drew (see DiscImage).
  for (const DiscImage* image : {pressure ? pressure->particle_image() : nullptr,
                                 velocity ? velocity->particle_image() : nullptr}) {
    if (image) image->lay_under(p.surface.writable_pixels(), picture.width, picture.height);
  }
  return picture;
}

RgbImage FieldRenderer::render(const FieldView& view, FrameStyle style) {
  return to_rgb_image(render_in_place(view, style));
}

void FieldRenderer::write_png(const FieldView& view, FrameStyle style, const std::string& path) {
  flumelab::write_png(render_in_place(view, style), path);  // straight from the context's buffer
}

const FrameOptions& FieldRenderer::options() const { return pipeline_->options; }
const FrameLayout& FieldRenderer::layout() const { return pipeline_->layout; }
std::array<double, 2> FieldRenderer::pressure_range() const { return pipeline_->pressure_range; }
std::array<double, 2> FieldRenderer::speed_range() const { return pipeline_->speed_range; }
std::array<double, 2> FieldRenderer::wave_pressure_range() const { return pipeline_->wave_range; }
double FieldRenderer::reference_speed() const { return pipeline_->last_velocity->reference_speed(); }


}  // namespace flumelab
