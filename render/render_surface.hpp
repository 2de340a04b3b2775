// Where VTK draws a frame: an OpenGL context with a VTK window on it (OSMesa headless, a GLFW context in the GUI).
#pragma once

#include "render/rgb_image.hpp"

#include <cstdint>

class vtkOpenGLRenderWindow;
class vtkRenderWindow;

namespace flumelab {

// The renderers (FieldRenderer) draw through this interface and never create a context
// themselves: the headless commands give them an OffscreenContext (render/osmesa_context.hpp,
// library flumelab_render), the GUI a context of its own window system (app/gui/). A surface is
// used from one thread at a time.
class RenderSurface {
 public:
  virtual ~RenderSurface() = default;
  // The VTK window (a vtkGenericOpenGLRenderWindow); renderers are added to it.
  virtual vtkRenderWindow* window() const = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void resize(int width, int height) = 0;
  // Makes the context current and renders every renderer of window().
  virtual void render() = 0;
  // The last rendered frame (rows bottom-up, RGBA) in a buffer the surface keeps; valid until
  // the next frame(), render() or resize().
  virtual RgbaBuffer frame() const = 0;
  // The same buffer for writing (compositing into a finished frame, after frame()).
  virtual std::uint8_t* writable_pixels() = 0;
};

// Reads VTK's display framebuffer of `window` (current) into `pixels` (4 * width * height bytes):
// the picture VTK resolved at the end of its last frame, without the blit to the default
// framebuffer. Shared by the surfaces.
void read_display_framebuffer(vtkOpenGLRenderWindow* window, int width, int height, std::uint8_t* pixels);

}  // namespace flumelab
