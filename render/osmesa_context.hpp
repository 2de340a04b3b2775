// Headless OpenGL through OSMesa: a VTK render window on a client-memory buffer, no X display needed.
#pragma once

#include "render/render_surface.hpp"
#include "render/rgb_image.hpp"

#include <cstdint>
#include <memory>
#include <string>

class vtkRenderWindow;

namespace flumelab {

// An OSMesa context (core profile, OpenGL 3.2 or later, Mesa llvmpipe) drawn into a buffer in
// memory, wrapped in a vtkGenericOpenGLRenderWindow that does not own the context. VTK renderers
// and context views attach to window(); render() draws them and capture() reads the picture back.
//
// Debian's VTK 9.1 is built for X only, so VTK's own off-screen windows need a display; this one
// does not. The executable must link flumelab_render (which exports the glXGetProcAddressARB shim
// and puts libOSMesa ahead of libGL); the constructor throws std::runtime_error if the process was
// linked so that GLEW or the gl* entry points would not reach OSMesa.
class OffscreenContext : public RenderSurface {
 public:
  OffscreenContext(int width, int height);
  ~OffscreenContext() override;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // The VTK window (a vtkGenericOpenGLRenderWindow); add renderers or set it on a vtkContextView.
  vtkRenderWindow* window() const override;

  int width() const override;
  int height() const override;
  void resize(int width, int height) override;

  // Makes the context current and renders every renderer of window().
  void render() override;

  // The last rendered frame (rows bottom-up, RGBA), read from VTK's display framebuffer into a
  // buffer the context keeps; valid until the next frame(), render() or resize().
  RgbaBuffer frame() const override;
  // The same buffer for writing (compositing into a finished frame, after frame()).
  std::uint8_t* writable_pixels() override;
  // The last rendered frame as an RGB picture (a copy of frame()).
  RgbImage capture() const;
  // The last rendered frame read back through VTK's own vtkRenderWindow::GetPixelData; slower
  // than capture(), kept to check that frame() holds what VTK shows.
  RgbImage read_back_through_vtk() const;

  // "llvmpipe (LLVM ...), OpenGL 4.5 (Core Profile) Mesa ..." for logs.
  std::string renderer_description() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flumelab
