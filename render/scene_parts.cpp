// Pieces shared by the pressure and velocity pictures: particle discs, lines, text, scalar bars, camera.
#include "render/scene_parts.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarsToColors.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flumelab {
namespace {

// Fragment code for vtkPointGaussianMapper: a hard-edged disc of radius ScaleFactor.
constexpr const char* disc_splat_shader =
    "//VTK::Color::Impl\n"
    "  float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "  if (dist2 > 1.0) { discard; }\n";

void style_text(vtkTextProperty* property, int font_size, bool bold) {
  property->SetFontFamilyToArial();
  property->SetFontSize(font_size);
  property->SetColor(0.0, 0.0, 0.0);
  property->SetBold(bold);
  property->SetItalic(false);
  property->SetShadow(false);
}

}  // namespace

DiscLayer::DiscLayer()
    : cloud_(vtkSmartPointer<vtkPolyData>::New()),
      scalars_(vtkSmartPointer<vtkFloatArray>::New()),
      mapper_(vtkSmartPointer<vtkPointGaussianMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  cloud_->SetPoints(points);
  scalars_->SetName("value");
  scalars_->SetNumberOfComponents(1);
  mapper_->SetInputData(cloud_);
  mapper_->SetSplatShaderCode(disc_splat_shader);
  mapper_->SetTriangleScale(1.0f);
  mapper_->SetEmissive(false);
  mapper_->SetScaleFactor(0.01);
  mapper_->ScalarVisibilityOff();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetOpacity(1.0);
}

void DiscLayer::resize(std::size_t count, bool with_scalars) {
  cloud_->GetPoints()->SetNumberOfPoints(static_cast<vtkIdType>(count));
  if (with_scalars) {
    scalars_->SetNumberOfTuples(static_cast<vtkIdType>(count));
    cloud_->GetPointData()->SetScalars(scalars_);
  } else {
    cloud_->GetPointData()->SetScalars(nullptr);
  }
}

float* DiscLayer::coordinates() {
  return static_cast<float*>(cloud_->GetPoints()->GetVoidPointer(0));
}

float* DiscLayer::scalars() { return scalars_->GetPointer(0); }

void DiscLayer::finish_update() {
  cloud_->GetPoints()->Modified();
  scalars_->Modified();
  cloud_->Modified();
  actor_->SetVisibility(cloud_->GetNumberOfPoints() > 0);
}

void DiscLayer::set_radius(double radius) { mapper_->SetScaleFactor(radius); }

void DiscLayer::set_uniform_colour(const RgbColour& colour) {
  mapper_->ScalarVisibilityOff();
  actor_->GetProperty()->SetColor(colour.red, colour.green, colour.blue);
}

LevelLine::LevelLine() : line_(vtkSmartPointer<vtkPolyData>::New()), actor_(vtkSmartPointer<vtkActor>::New()) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2);
  line_->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  const vtkIdType ends[2] = {0, 1};
  lines->InsertNextCell(2, ends);
  line_->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(line_);
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetColor(0.05, 0.2, 0.75);
}

void LevelLine::update(const FramingWindow& window, double z, double line_width) {
  const bool visible = std::isfinite(z) && z >= window.z_min && z <= window.z_max;
  actor_->SetVisibility(visible);
  if (!visible) return;
  line_->GetPoints()->SetPoint(0, window.x_min, z, layer_depth::still_water_line);
  line_->GetPoints()->SetPoint(1, window.x_max, z, layer_depth::still_water_line);
  line_->GetPoints()->Modified();
  line_->Modified();
  actor_->GetProperty()->SetLineWidth(static_cast<float>(line_width));
}

vtkSmartPointer<vtkTextActor> make_text(int font_size, bool bold) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  style_text(text->GetTextProperty(), font_size, bold);
  return text;
}

void place_text(vtkTextActor* text, const std::string& content, double column, double row, int image_height,
                int justification, int vertical_justification, int font_size) {
  text->SetInput(content.c_str());
  vtkTextProperty* property = text->GetTextProperty();
  property->SetFontSize(font_size);
  property->SetJustification(justification);
  property->SetVerticalJustification(vertical_justification);
  text->SetDisplayPosition(static_cast<int>(std::lround(column)), static_cast<int>(std::lround(image_height - row)));
}

void refill_lookup_table(const Colormap& colormap, vtkLookupTable* table, std::array<double, 2>& filled_range,
                         double minimum, double maximum) {
  if (filled_range == std::array<double, 2>{minimum, maximum}) return;
  colormap.fill_lookup_table(table, minimum, maximum);
  filled_range = {minimum, maximum};
}

vtkSmartPointer<vtkScalarBarActor> make_scalar_bar() {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetOrientationToVertical();
  bar->SetNumberOfLabels(6);
  bar->SetMaximumNumberOfColors(256);
  bar->SetUnconstrainedFontSize(true);
  bar->SetTextPositionToSucceedScalarBar();
  bar->SetDrawFrame(false);
  bar->SetDrawBackground(false);
  bar->SetBarRatio(0.3);
  bar->SetTextPad(4);
  style_text(bar->GetTitleTextProperty(), 14, false);
  style_text(bar->GetLabelTextProperty(), 12, false);
  return bar;
}

void place_scalar_bar(vtkScalarBarActor* bar, vtkScalarsToColors* table, const std::string& title,
                      const PixelRectangle& where, const PixelRectangle& panel, int image_height) {
  bar->SetLookupTable(table);
  bar->SetTitle(title.c_str());
  const double* range = table->GetRange();
  bar->SetLabelFormat(label_format(range[0], range[1]).c_str());
  const int label_size = std::max(10, static_cast<int>(std::lround(0.022 * image_height)));
  bar->GetLabelTextProperty()->SetFontSize(label_size);
  bar->GetTitleTextProperty()->SetFontSize(std::max(11, static_cast<int>(std::lround(0.026 * image_height))));
  bar->SetVerticalTitleSeparation(label_size / 2);
  const auto position = where.normalized_position_in(panel);
  const auto size = where.normalized_size_in(panel);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(position[0], position[1]);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPosition2Coordinate()->SetValue(size[0], size[1]);
}

void set_panel_camera(vtkRenderer* renderer, const PanelLayout& layout, int image_width, int image_height) {
  const auto viewport = layout.panel.normalized(image_width, image_height);
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  const auto view = layout.camera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(view[0], view[1], 0.0);
  camera->SetPosition(view[0], view[1], 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(view[2]);
  camera->SetClippingRange(1.0, 20.0);
}

double effective_spacing(const FieldView& view) {
  if (view.particle_spacing > 0.0) return view.particle_spacing;
  if (view.count < 2) return 0.01;
  const auto bounds = particle_bounds(view);
  const double area = std::max((bounds[1] - bounds[0]) * (bounds[3] - bounds[2]), 1e-12);
  return std::sqrt(area / double(view.count));
}

std::string time_label(double time) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.2f s", time);
  return text;
}

void place_heading(vtkTextActor* time_text, vtkTextActor* heading_text, const PanelFrame& frame) {
  const PanelLayout& layout = *frame.layout;
  const int font_size = std::max(10, static_cast<int>(std::lround(0.03 * frame.image_height)));
  const double row = layout.heading.top + 0.5 * layout.heading.height;
  place_text(time_text, time_label(frame.view->time), layout.heading.left, row, frame.image_height, 0, 1, font_size);
  heading_text->SetVisibility(!frame.heading.empty());
  if (!frame.heading.empty()) {
    place_text(heading_text, frame.heading, layout.heading.left + layout.heading.width, row, frame.image_height, 2, 1,
               font_size);
  }
}

std::string label_format(double minimum, double maximum) {
  // Labels are 6 evenly spaced values: the fewest decimals that show the step exactly (up to two
  // more than its order of magnitude needs).
  const double step = std::abs(maximum - minimum) / 5.0;
  if (!(step > 0.0) || !std::isfinite(step)) return "%.1f";
  const int least = std::max(0, -static_cast<int>(std::floor(std::log10(step))));
  int decimals = least + 1;
  for (int d = least; d <= least + 2; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) {
      decimals = d;
      break;
    }
  }
  return "%." + std::to_string(std::min(decimals, 6)) + "f";
}

}  // namespace flumelab
