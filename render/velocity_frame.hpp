// The velocity picture (figure 10b): arrows on a regular sample grid coloured by speed, reference arrow.
#pragma once

#include "render/scene_parts.hpp"

#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <limits>

namespace flumelab {

class VelocityPanel {
 public:
  VelocityPanel();
  vtkRenderer* renderer() const { return renderer_; }
  // Rebuilds the scene for one frame (frame.minimum/maximum: speed range in m/s).
  void update(const PanelFrame& frame);
  double reference_speed() const { return reference_speed_; }
  // The fluid and walls of the last frame, to lay under the rendered picture.
  const DiscImage* particle_image() const { return &discs_; }
  std::size_t arrow_count() const { return arrow_count_; }

 private:
  void draw_arrows(const PanelFrame& frame, double spacing, double sample_spacing, double arrow_scale);
  void place_reference_arrow(const PanelFrame& frame, double arrow_scale);

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkLookupTable> table_;
  std::array<double, 2> table_range_ = {std::numeric_limits<double>::quiet_NaN(), 0.0};  // range it was filled for
  DiscImage discs_;  // fluid (water tint) and walls, painted on the CPU
  LevelLine still_water_;
  vtkSmartPointer<vtkPolyData> arrows_;  // all sample arrows, speed as point scalars
  vtkSmartPointer<vtkActor> arrow_actor_;
  vtkSmartPointer<vtkPolyData> reference_arrow_;
  vtkSmartPointer<vtkActor> reference_actor_;
  vtkSmartPointer<vtkTextActor> reference_text_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  vtkSmartPointer<vtkTextActor> time_text_;
  vtkSmartPointer<vtkTextActor> heading_text_;
  double reference_speed_ = 0.0;
  std::size_t arrow_count_ = 0;
};

// Appends a flat arrow (shaft quad and head triangle) from tail (x, z) along (u, w) with the
// given length; shaft and head keep a minimum size in pixels (pixel: metres per pixel) so
// short arrows stay legible without anti-aliasing. Zero vectors add nothing.
void append_arrow(vtkPoints* points, vtkCellArray* polygons, double x, double z, double u, double w, double length,
                  double pixel);

}  // namespace flumelab
