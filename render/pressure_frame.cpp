// The pressure picture: discs coloured by p in kPa, optionally an SPH-interpolated field (Wendland kernel).
#include "render/pressure_frame.hpp"

#include "render/field_renderer.hpp"

#include <vtkCullerCollection.h>
#include <vtkFloatArray.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSPHInterpolator.h>
#include <vtkStaticPointLocator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWendlandQuinticKernel.h>

#include <algorithm>
#include <cmath>

namespace flumelab {

namespace {
constexpr RgbColour wall_grey = {0.55, 0.55, 0.55};
constexpr RgbColour background = {1.0, 1.0, 1.0};
}

PressurePanel::PressurePanel(PressureQuantity quantity)
    : quantity_(quantity),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      table_(vtkSmartPointer<vtkLookupTable>::New()),
      bar_(make_scalar_bar()),
      time_text_(make_text(14)),
      heading_text_(make_text(14, true)),
      smooth_image_(vtkSmartPointer<vtkImageData>::New()),
      smooth_actor_(vtkSmartPointer<vtkImageActor>::New()) {
  renderer_->SetBackground(background.red, background.green, background.blue);
  renderer_->GetCullers()->RemoveAllItems();  // everything is in view; culling only measured bounds
  fluid_.actor()->SetPosition(0.0, 0.0, layer_depth::particles);
  walls_.actor()->SetPosition(0.0, 0.0, layer_depth::walls);
  walls_.set_uniform_colour(wall_grey);
  smooth_actor_->GetMapper()->SetInputData(smooth_image_);
  smooth_actor_->SetPosition(0.0, 0.0, layer_depth::smooth_field);
  smooth_actor_->GetProperty()->SetInterpolationTypeToLinear();
  smooth_actor_->VisibilityOff();
  renderer_->AddActor(smooth_actor_);
  renderer_->AddActor(fluid_.actor());
  renderer_->AddActor(walls_.actor());
  renderer_->AddActor(still_water_.actor());
  renderer_->AddActor2D(bar_);
  renderer_->AddActor2D(time_text_);
  renderer_->AddActor2D(heading_text_);
}

void PressurePanel::update(const PanelFrame& frame) {
  const FieldView& view = *frame.view;
  const PanelLayout& layout = *frame.layout;
  const FrameOptions& options = *frame.options;
  refill_lookup_table(*frame.colormap, table_, table_range_, frame.minimum, frame.maximum);

  const double spacing = effective_spacing(view);
  const double radius = std::max(0.5 * options.particle_size * spacing, 0.75 / layout.pixels_per_metre);
  const bool wave = quantity_ == PressureQuantity::wave;
  const bool speed = quantity_ == PressureQuantity::speed;
  const double density = options.reference_density, gravity = options.gravity;
  const auto pressure_kpa = [&view, wave, speed, density, gravity](std::size_t i) {
    if (speed) return view.velocity ? view.velocity[i].norm() : 0.0;
    if (!view.pressure) return 0.0;
    return (wave ? wave_pressure(view, i, density, gravity) : view.pressure[i]) / 1000.0;
  };
  if (options.smooth_pressure) {
    // The interpolated field replaces the fluid; the walls stay discs drawn by VTK over it.
    fill_particle_layers(view, layout.window, 2.0 * spacing, fluid_, walls_, true, pressure_kpa);
    walls_.set_radius(radius);
    fluid_.actor()->VisibilityOff();
    painted_ = false;
    update_smooth_field(frame, spacing);
  } else {
    discs_.begin(layout, DiscImage::to_bytes(background));
    const DiscImage::Colour wall = DiscImage::to_bytes(wall_grey);
    paint_particles(
        view, layout, radius, discs_,
        [&](std::size_t i) {
          const unsigned char* colour = table_->MapValue(pressure_kpa(i));
          return DiscImage::Colour{colour[0], colour[1], colour[2]};
        },
        wall);
    painted_ = true;
    fluid_.actor()->VisibilityOff();
    walls_.actor()->VisibilityOff();
    smooth_actor_->VisibilityOff();
  }

  still_water_.update(layout.window, view.still_water_level, std::max(1.5, frame.image_height / 360.0));
  place_scalar_bar(bar_, table_, speed ? "|u| (m/s)" : (wave ? "p - p_still (kPa)" : "p (kPa)"), layout.scalar_bar, layout.panel, frame.image_height);
  place_heading(time_text_, heading_text_, frame);
  set_panel_camera(renderer_, layout, frame.image_width, frame.image_height);
}

// SPH interpolation of the fluid pressure on a grid of small cells with vtkSPHInterpolator and
// vtkWendlandQuinticKernel (the engine's Wendland C2 kernel, support 2h), Shepard-normalised;
// grid points whose Shepard sum (the kernel-weighted particle volume) is below 1/2 lie outside
// the water and are left transparent.
void PressurePanel::update_smooth_field(const PanelFrame& frame, double spacing) {
  const FieldView& view = *frame.view;
  const PanelLayout& layout = *frame.layout;
  const FramingWindow& window = layout.window;
  vtkPolyData* fluid = fluid_.cloud();
  const vtkIdType count = fluid->GetNumberOfPoints();
  if (count == 0) {
    smooth_actor_->VisibilityOff();
    return;
  }
  vtkNew<vtkPolyData> source;
  source->SetPoints(fluid->GetPoints());
  vtkDataArray* pressure = fluid->GetPointData()->GetScalars();
  source->GetPointData()->AddArray(pressure);
  vtkNew<vtkFloatArray> volume;  // m = dp^2 and rho = 1 per particle: volume m / rho = dp^2
  volume->SetName("particle_volume");
  volume->SetNumberOfTuples(count);
  volume->Fill(spacing * spacing);
  vtkNew<vtkFloatArray> unit_density;
  unit_density->SetName("unit_density");
  unit_density->SetNumberOfTuples(count);
  unit_density->Fill(1.0);
  source->GetPointData()->AddArray(volume);
  source->GetPointData()->AddArray(unit_density);

  const double cell = std::max(frame.options->smooth_cell_pixels, 1.0) / layout.pixels_per_metre;
  const int nx = std::max(2, static_cast<int>(std::ceil((window.x_max - window.x_min) / cell)));
  const int nz = std::max(2, static_cast<int>(std::ceil((window.z_max - window.z_min) / cell)));
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(nx, nz, 1);
  grid->SetOrigin(window.x_min + 0.5 * cell, window.z_min + 0.5 * cell, 0.0);
  grid->SetSpacing(cell, cell, 1.0);

  const double smoothing_length = view.smoothing_length > 0.0 ? view.smoothing_length : 2.0 * spacing;
  vtkNew<vtkWendlandQuinticKernel> kernel;
  kernel->SetDimension(2);
  kernel->SetSpatialStep(smoothing_length);
  vtkNew<vtkStaticPointLocator> locator;
  vtkNew<vtkSPHInterpolator> interpolator;
  interpolator->SetInputData(grid);
  interpolator->SetSourceData(source);
  interpolator->SetKernel(kernel);
  interpolator->SetLocator(locator);
  interpolator->SetMassArrayName("particle_volume");
  interpolator->SetDensityArrayName("unit_density");
  interpolator->ShepardNormalizationOn();
  interpolator->ComputeShepardSumOn();
  interpolator->SetShepardSumArrayName("shepard_sum");
  interpolator->SetNullPointsStrategyToNullValue();
  interpolator->SetNullValue(0.0);
  interpolator->PassPointArraysOff();
  interpolator->Update();
  vtkDataSet* output = interpolator->GetOutput();
  vtkDataArray* values = output->GetPointData()->GetArray(pressure->GetName());
  vtkDataArray* sums = output->GetPointData()->GetArray("shepard_sum");
  if (!values || !sums) {
    smooth_actor_->VisibilityOff();
    return;
  }
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(4);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(nx) * nz);
  unsigned char* rgba = colours->GetPointer(0);
  for (vtkIdType k = 0; k < static_cast<vtkIdType>(nx) * nz; ++k, rgba += 4) {
    const unsigned char* colour = table_->MapValue(values->GetTuple1(k));
    rgba[0] = colour[0];
    rgba[1] = colour[1];
    rgba[2] = colour[2];
    rgba[3] = sums->GetTuple1(k) >= 0.5 ? 255 : 0;
  }
  smooth_image_->SetDimensions(nx, nz, 1);
  smooth_image_->SetOrigin(grid->GetOrigin());
  smooth_image_->SetSpacing(grid->GetSpacing());
  smooth_image_->GetPointData()->SetScalars(colours);
  smooth_image_->Modified();
  smooth_actor_->VisibilityOn();
}

}  // namespace flumelab
