// The velocity picture: particle velocities averaged on a regular grid, drawn as speed-coloured arrows.
#include "render/velocity_frame.hpp"

#include "render/field_renderer.hpp"

#include <vtkCellArray.h>
#include <vtkCullerCollection.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace flumelab {

namespace {
constexpr RgbColour wall_grey = {0.55, 0.55, 0.55};
constexpr RgbColour water_tint = {0.84, 0.89, 0.96};
constexpr RgbColour background = {1.0, 1.0, 1.0};
constexpr double arrow_pixels = 32.0;   // default sample spacing
constexpr double arrow_fill = 1.0;      // arrow at the top of the range: this fraction of the spacing

vtkSmartPointer<vtkActor> make_flat_actor(vtkPolyData* arrows) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(arrows);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->SetPosition(0.0, 0.0, layer_depth::arrows);
  return actor;
}

void reset_polygons(vtkPolyData* data) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  data->SetPoints(points);
  vtkNew<vtkCellArray> polygons;
  data->SetPolys(polygons);
}

}  // namespace

void append_arrow(vtkPoints* points, vtkCellArray* polygons, double x, double z, double u, double w, double length,
                  double pixel) {
  const double magnitude = std::hypot(u, w);
  if (!(magnitude > 0.0) || !(length > 0.0)) return;
  const double ex = u / magnitude, ez = w / magnitude;  // along the arrow
  const double nx = -ez, nz = ex;                        // across it
  const double head_length = std::min(length, std::max(0.34 * length, 4.0 * pixel));
  const double head_half_width = std::max(0.16 * length, 2.5 * pixel);
  const double shaft_half_width = std::max(0.045 * length, 1.0 * pixel);
  const double shaft_end = length - head_length;
  auto point = [&](double along, double across) {
    return points->InsertNextPoint(x + along * ex + across * nx, z + along * ez + across * nz, 0.0);
  };
  if (shaft_end > 0.0) {
    const vtkIdType shaft[4] = {point(0.0, -shaft_half_width), point(shaft_end, -shaft_half_width),
                                point(shaft_end, shaft_half_width), point(0.0, shaft_half_width)};
    polygons->InsertNextCell(4, shaft);
  }
  const vtkIdType head[3] = {point(shaft_end, -head_half_width), point(length, 0.0), point(shaft_end, head_half_width)};
  polygons->InsertNextCell(3, head);
}

VelocityPanel::VelocityPanel()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      table_(vtkSmartPointer<vtkLookupTable>::New()),
      arrows_(vtkSmartPointer<vtkPolyData>::New()),
      reference_arrow_(vtkSmartPointer<vtkPolyData>::New()),
      reference_text_(make_text(12)),
      bar_(make_scalar_bar()),
      time_text_(make_text(14)),
      heading_text_(make_text(14, true)) {
  renderer_->SetBackground(background.red, background.green, background.blue);
  renderer_->GetCullers()->RemoveAllItems();  // everything is in view; culling only measured bounds

  reset_polygons(arrows_);
  arrow_actor_ = make_flat_actor(arrows_);
  auto* arrow_mapper = arrow_actor_->GetMapper();
  arrow_mapper->SetLookupTable(table_);
  arrow_mapper->SetScalarModeToUsePointData();
  arrow_mapper->ScalarVisibilityOn();
  reset_polygons(reference_arrow_);
  reference_actor_ = make_flat_actor(reference_arrow_);
  reference_actor_->GetMapper()->ScalarVisibilityOff();
  reference_actor_->GetProperty()->SetColor(0.0, 0.0, 0.0);

  renderer_->AddActor(still_water_.actor());
  renderer_->AddActor(arrow_actor_);
  renderer_->AddActor(reference_actor_);
  renderer_->AddActor2D(reference_text_);
  renderer_->AddActor2D(bar_);
  renderer_->AddActor2D(time_text_);
  renderer_->AddActor2D(heading_text_);
}

void VelocityPanel::update(const PanelFrame& frame) {
  const FieldView& view = *frame.view;
  const PanelLayout& layout = *frame.layout;
  const FrameOptions& options = *frame.options;
  refill_lookup_table(*frame.colormap, table_, table_range_, frame.minimum, frame.maximum);

  const double spacing = effective_spacing(view);
  const double radius = std::max(0.5 * options.particle_size * spacing, 0.75 / layout.pixels_per_metre);
  discs_.begin(layout, DiscImage::to_bytes(background));
  const DiscImage::Colour water = DiscImage::to_bytes(water_tint);
  paint_particles(view, layout, radius, discs_, [&water](std::size_t) { return water; },
                  DiscImage::to_bytes(wall_grey));

  const double sample_spacing =
      options.arrow_spacing > 0.0 ? options.arrow_spacing : arrow_pixels / layout.pixels_per_metre;
  const double top_speed = frame.maximum > 0.0 ? frame.maximum : 1.0;
  const double arrow_scale = arrow_fill * sample_spacing / top_speed;  // m of arrow per m/s
  draw_arrows(frame, spacing, sample_spacing, arrow_scale);
  arrow_actor_->GetMapper()->SetScalarRange(frame.minimum, frame.maximum);
  place_reference_arrow(frame, arrow_scale);

  still_water_.update(layout.window, view.still_water_level, std::max(1.5, frame.image_height / 360.0));
  place_scalar_bar(bar_, table_, "speed (m/s)", layout.scalar_bar, layout.panel, frame.image_height);
  place_heading(time_text_, heading_text_, frame);
  set_panel_camera(renderer_, layout, frame.image_width, frame.image_height);
}

// Mean fluid velocity in each cell of a regular grid over the framing window; cells less than
// about a third full (free surface, splashes) get no arrow.
void VelocityPanel::draw_arrows(const PanelFrame& frame, double spacing, double sample_spacing, double arrow_scale) {
  const FieldView& view = *frame.view;
  const FramingWindow& window = frame.layout->window;
  const int nx = std::max(1, static_cast<int>(std::floor((window.x_max - window.x_min) / sample_spacing)));
  const int nz = std::max(1, static_cast<int>(std::floor((window.z_max - window.z_min) / sample_spacing)));
  const double x0 = window.x_min + 0.5 * ((window.x_max - window.x_min) - nx * sample_spacing);
  const double z0 = window.z_min + 0.5 * ((window.z_max - window.z_min) - nz * sample_spacing);
  std::vector<double> sum_x(static_cast<std::size_t>(nx) * nz, 0.0), sum_z(sum_x.size(), 0.0);
  std::vector<int> count(sum_x.size(), 0);
  for (std::size_t i = 0; i < view.count; ++i) {
    if (view.kind_of(i) != particle_kind::fluid) continue;
    const Eigen::Vector2d& r = view.position[i];
    const int column = static_cast<int>(std::floor((r.x() - x0) / sample_spacing));
    const int row = static_cast<int>(std::floor((r.y() - z0) / sample_spacing));
    if (column < 0 || column >= nx || row < 0 || row >= nz) continue;
    const std::size_t cell = static_cast<std::size_t>(row) * nx + column;
    if (view.velocity) {
      sum_x[cell] += view.velocity[i].x();
      sum_z[cell] += view.velocity[i].y();
    }
    ++count[cell];
  }
  const double expected = (sample_spacing / spacing) * (sample_spacing / spacing);
  const int minimum_count = std::max(1, static_cast<int>(std::floor(0.35 * expected)));
  const double pixel = 1.0 / frame.layout->pixels_per_metre;
  reset_polygons(arrows_);
  vtkPoints* points = arrows_->GetPoints();
  vtkCellArray* polygons = arrows_->GetPolys();
  vtkNew<vtkFloatArray> speeds;
  speeds->SetName("speed");
  arrow_count_ = 0;
  for (int row = 0; row < nz; ++row) {
    for (int column = 0; column < nx; ++column) {
      const std::size_t cell = static_cast<std::size_t>(row) * nx + column;
      if (count[cell] < minimum_count) continue;
      const double u = sum_x[cell] / count[cell], w = sum_z[cell] / count[cell];
      const double speed = std::hypot(u, w);
      const vtkIdType before = points->GetNumberOfPoints();
      // The arrow is centred on the sample point.
      const double length = std::min(speed * arrow_scale, 1.5 * sample_spacing);
      const double x = x0 + (column + 0.5) * sample_spacing, z = z0 + (row + 0.5) * sample_spacing;
      if (speed > 0.0) {
        append_arrow(points, polygons, x - 0.5 * length * u / speed, z - 0.5 * length * w / speed, u, w, length,
                     pixel);
      }
      for (vtkIdType k = before; k < points->GetNumberOfPoints(); ++k) {
        speeds->InsertNextValue(static_cast<float>(speed));
      }
      if (points->GetNumberOfPoints() > before) ++arrow_count_;
    }
  }
  arrows_->GetPointData()->SetScalars(speeds);
  arrows_->Modified();
  arrow_actor_->SetVisibility(arrow_count_ > 0);
}

// Black arrow of a round speed in the column under the scalar bar, with its label.
void VelocityPanel::place_reference_arrow(const PanelFrame& frame, double arrow_scale) {
  const PanelLayout& layout = *frame.layout;
  const double top_speed = frame.maximum > 0.0 ? frame.maximum : 1.0;
  reference_speed_ =
      frame.options->reference_speed > 0.0 ? frame.options->reference_speed : round_down_nicely(top_speed);
  const double length_pixels = reference_speed_ * arrow_scale * layout.pixels_per_metre;
  const PixelRectangle& box = layout.reference_arrow;
  const auto tail = layout.to_world(box.left + 0.5 * (box.width - length_pixels), box.top + 0.3 * box.height);
  reset_polygons(reference_arrow_);
  append_arrow(reference_arrow_->GetPoints(), reference_arrow_->GetPolys(), tail[0], tail[1], 1.0, 0.0,
               reference_speed_ * arrow_scale, 1.0 / layout.pixels_per_metre);
  reference_arrow_->Modified();

  char label[64];
  const double magnitude = reference_speed_;
  std::snprintf(label, sizeof label, magnitude >= 1.0 ? "%.1f m/s" : (magnitude >= 0.1 ? "%.2f m/s" : "%.3f m/s"),
                magnitude);
  const int font_size = std::max(10, static_cast<int>(std::lround(0.022 * frame.image_height)));
  place_text(reference_text_, label, box.left + 0.5 * box.width, box.top + 0.3 * box.height + 0.6 * font_size + 4,
             frame.image_height, 1, 2, font_size);
}

}  // namespace flumelab
