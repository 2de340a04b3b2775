// Reading VTK's display framebuffer into memory (any OpenGL context VTK renders in).
#include "render/render_surface.hpp"

// GLEW (through VTK's header) must come before any other OpenGL header.
#include <vtk_glew.h>

#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

namespace flumelab {

// VTK renders into its own framebuffer object and, at the end of each frame, resolves it into its
// display framebuffer. The surfaces set their windows not to blit that on to the default
// framebuffer (a full-picture textured draw in llvmpipe); the picture is read from the display
// framebuffer straight into a buffer kept for the whole run (glReadPixels into a fresh array each
// frame, as vtkRenderWindow::GetPixelData does, took about 16 ms of a 1280 x 720 frame, mostly
// page faults).
void read_display_framebuffer(vtkOpenGLRenderWindow* window, int width, int height, std::uint8_t* pixels) {
  vtkOpenGLState* gl = window->GetState();
  gl->PushReadFramebufferBinding();
  window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  window->GetDisplayFramebuffer()->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  gl->PopReadFramebufferBinding();
}

}  // namespace flumelab
