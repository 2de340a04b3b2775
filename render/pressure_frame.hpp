// The pressure picture (figure 10a): fluid coloured by pressure (or wave pressure) in kPa, walls grey,
// still-water line.
#pragma once

#include "render/scene_parts.hpp"

#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <limits>

namespace flumelab {

// What the panel colours: the pressure, the wave pressure (pressure minus still-water pressure),
// or the speed |u| of the fluid (m/s; the same discs, another scalar).
enum class PressureQuantity { total, wave, speed };

class PressurePanel {
 public:
  explicit PressurePanel(PressureQuantity quantity = PressureQuantity::total);
  vtkRenderer* renderer() const { return renderer_; }
  // Rebuilds the scene for one frame (frame.minimum/maximum: colour range in kPa, m/s for speed).
  void update(const PanelFrame& frame);
  // The fluid and walls of the last frame, to lay under the rendered picture (none with the
  // smooth field, where VTK draws the walls).
  const DiscImage* particle_image() const { return painted_ ? &discs_ : nullptr; }

 private:
  void update_smooth_field(const PanelFrame& frame, double spacing);

  PressureQuantity quantity_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkLookupTable> table_;
  std::array<double, 2> table_range_ = {std::numeric_limits<double>::quiet_NaN(), 0.0};  // range it was filled for
  DiscImage discs_;  // fluid and walls, painted on the CPU
  bool painted_ = false;
  DiscLayer fluid_;  // fluid and walls as VTK splats: only the walls, over the smooth field
  DiscLayer walls_;
  LevelLine still_water_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  vtkSmartPointer<vtkTextActor> time_text_;
  vtkSmartPointer<vtkTextActor> heading_text_;
  vtkSmartPointer<vtkImageData> smooth_image_;
  vtkSmartPointer<vtkImageActor> smooth_actor_;
};

}  // namespace flumelab
