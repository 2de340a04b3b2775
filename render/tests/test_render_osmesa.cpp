// The OSMesa path itself: llvmpipe context without a display, no VTK messages, resizing, several contexts.
#include "render/chart_plot.hpp"
#include "render/field_renderer.hpp"
#include "render/osmesa_context.hpp"
#include "render/tests/synthetic_fields.hpp"

#include <catch2/catch.hpp>

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>

#include <cstdlib>

using namespace flumelab;

namespace {

// Collects whatever VTK would print (errors, warnings) while it lives.
class CapturedVtkOutput {
 public:
  CapturedVtkOutput() : previous_(vtkOutputWindow::GetInstance()) {
    vtkOutputWindow::SetInstance(captured_);
  }
  ~CapturedVtkOutput() { vtkOutputWindow::SetInstance(previous_); }
  std::string text() const { return captured_->GetOutput(); }

 private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkNew<vtkStringOutputWindow> captured_;
};

}  // namespace

TEST_CASE("an OSMesa context renders with DISPLAY unset and VTK reports nothing", "[render][osmesa]") {
  CHECK(std::getenv("DISPLAY") == nullptr);  // ctest runs this executable with DISPLAY unset
  CapturedVtkOutput output;
  OffscreenContext context(320, 200);
  CHECK(context.renderer_description().find("llvmpipe") != std::string::npos);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.4, 0.6);
  context.window()->AddRenderer(renderer);
  context.render();
  RgbImage image = context.capture();
  REQUIRE(image.width == 320);
  REQUIRE(image.height == 200);
  CHECK(colour_distance(image.at(0, 0), {51, 102, 153}) <= 1);
  CHECK(colour_distance(image.at(319, 199), {51, 102, 153}) <= 1);

  context.resize(200, 120);
  renderer->SetBackground(1.0, 0.0, 0.0);
  context.render();
  image = context.capture();
  CHECK(image.width == 200);
  CHECK(image.height == 120);
  CHECK(colour_distance(image.at(199, 119), {255, 0, 0}) <= 1);
  context.window()->RemoveRenderer(renderer);
  CHECK(output.text().empty());  // in particular no "GLEW could not be initialized"
}

TEST_CASE("frame() holds the picture VTK reads back (two viewports, after a resize)", "[render][osmesa]") {
  // FieldRenderer takes its pictures from OffscreenContext::frame(), which reads VTK's display
  // framebuffer itself; this checks it against VTK's own read-back.
  CapturedVtkOutput output;
  OffscreenContext context(400, 240);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.7, 0.3);
  renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  vtkNew<vtkRenderer> other;
  other->SetBackground(0.9, 0.2, 0.4);
  other->SetViewport(0.5, 0.0, 1.0, 1.0);
  context.window()->AddRenderer(renderer);
  context.window()->AddRenderer(other);
  for (int size : {0, 1}) {
    if (size == 1) context.resize(333, 177);
    context.render();
    const RgbImage from_buffer = context.capture();
    const RgbImage through_vtk = context.read_back_through_vtk();
    REQUIRE(from_buffer.width == through_vtk.width);
    CHECK(from_buffer.pixels == through_vtk.pixels);
    CHECK(colour_distance(from_buffer.at(0, 0), {26, 179, 77}) <= 1);
    CHECK(colour_distance(from_buffer.at(from_buffer.width - 1, 0), {230, 51, 102}) <= 1);
  }
  context.window()->RemoveRenderer(renderer);
  context.window()->RemoveRenderer(other);
  CHECK(output.text().empty());
}

TEST_CASE("the VTK output capture used above does see VTK messages", "[render][osmesa]") {
  CapturedVtkOutput output;
  const vtkLogger::Verbosity stderr_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);  // VTK also logs the probe to stderr
  vtkGenericWarningMacro("probe message");
  vtkLogger::SetStderrVerbosity(stderr_verbosity);
  CHECK(output.text().find("probe message") != std::string::npos);
}

TEST_CASE("field renderers and charts with their own contexts can be interleaved", "[render][osmesa]") {
  CapturedVtkOutput output;
  const FieldSnapshot tank = test_fields::hydrostatic_tank(2.0, 0.5, 0.02);
  FrameOptions small;
  small.width = 640;
  small.height = 360;
  FieldRenderer first(small);
  FieldRenderer second(small);
  const RgbImage a = first.render(tank.view(), FrameStyle::pressure);
  const RgbImage b = second.render(tank.view(), FrameStyle::velocity);
  ChartSeries series;
  series.name = "SPH";
  series.x = {0.0, 1.0, 2.0};
  series.y = {0.0, 0.5, 0.2};
  const RgbImage chart = render_chart({series});
  const RgbImage a_again = first.render(tank.view(), FrameStyle::pressure);
  const RgbImage b_again = second.render(tank.view(), FrameStyle::velocity);
  CHECK(chart.width == 1280);
  CHECK(a.pixels == a_again.pixels);
  CHECK(b.pixels == b_again.pixels);
  CHECK(a.pixels != b.pixels);

  FieldSnapshot empty;
  const RgbImage nothing = first.render(empty.view(), FrameStyle::side_by_side);
  CHECK(nothing.width == 640);
  CHECK(output.text().empty());
}
