// Headless OpenGL through OSMesa: the GLEW shim, a vtkGenericOpenGLRenderWindow subclass and its context.
#include "render/osmesa_context.hpp"

// GLEW (through VTK's header) must come before any other OpenGL header.
#include <vtk_glew.h>

// glew.h undefines GLAPI at its end; osmesa.h needs it.
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <stdexcept>
#include <vector>

using GlProcedure = void (*)();

// GLEW (built for GLX on Debian) loads every OpenGL entry point through glXGetProcAddressARB.
// This definition, exported from the executable, takes precedence over libGLX's: while an OSMesa
// context is current, GL names resolve through OSMesaGetProcAddress; GLX names, and everything
// when no OSMesa context is current, go on to the next definition (libGLX) so that ordinary X
// windows in the same process keep working.
extern "C" __attribute__((visibility("default"))) GlProcedure glXGetProcAddressARB(const unsigned char* name) {
  const char* text = reinterpret_cast<const char*>(name);
  if (OSMesaGetCurrentContext() != nullptr && std::strncmp(text, "glX", 3) != 0) {
    return reinterpret_cast<GlProcedure>(OSMesaGetProcAddress(text));
  }
  using Lookup = GlProcedure (*)(const unsigned char*);
  const auto next = reinterpret_cast<Lookup>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  return next != nullptr ? next(name) : nullptr;
}

namespace flumelab {

// vtkGenericOpenGLRenderWindow on an OSMesa context it does not own.
class OsmesaRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static OsmesaRenderWindow* New();
  vtkTypeMacro(OsmesaRenderWindow, vtkGenericOpenGLRenderWindow);

  // The context and the client buffer (RGBA, width x height) that MakeCurrent binds.
  void attach(OSMesaContext context, unsigned char* buffer, int width, int height) {
    context_ = context;
    buffer_ = buffer;
    buffer_width_ = width;
    buffer_height_ = height;
  }

  void MakeCurrent() override {
    if (context_ == nullptr) return;
    if (IsCurrent()) {
      void* bound = nullptr;
      GLint width = 0, height = 0, format = 0;
      if (OSMesaGetColorBuffer(context_, &width, &height, &format, &bound) && bound == buffer_ &&
          width == buffer_width_ && height == buffer_height_) {
        return;
      }
    }
    if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, buffer_width_, buffer_height_)) {
      vtkErrorMacro("OSMesaMakeCurrent failed");
    }
  }

  bool IsCurrent() override { return context_ != nullptr && OSMesaGetCurrentContext() == context_; }
  int SupportsOpenGL() override { return 1; }
  vtkTypeBool IsDirect() override { return 1; }

  // VTK 9.1's version calls glewInit and gives up (reporting "GLEW could not be initialized")
  // unless it returns GLEW_OK. glewInit loads the GL entry points (here from OSMesa, through the
  // shim) and then the GLX ones; the GLX part cannot succeed without an X display and is not
  // used on this path. So accept a GLX-only failure, and otherwise do what VTK does.
  void OpenGLInitContext() override {
    this->ContextCreationTime.Modified();
    if (this->Initialized) return;
    const GLenum result = glewInit();
    this->GlewInitValid = result == GLEW_OK || result == GLEW_ERROR_NO_GLX_DISPLAY ||
                          result == GLEW_ERROR_GLX_VERSION_11_ONLY;
    if (!this->GlewInitValid) {
      vtkErrorMacro("GLEW could not load the OpenGL entry points from OSMesa: "
                    << reinterpret_cast<const char*>(glewGetErrorString(result)));
      return;
    }
    if (!GLEW_VERSION_3_2) {
      vtkErrorMacro("The OSMesa context does not provide OpenGL 3.2");
      return;
    }
    this->Initialized = true;
    this->MaximumHardwareLineWidth = 1.0f;
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
    if (glGetError() == GL_NO_ERROR) this->MaximumHardwareLineWidth = range[1];
  }

 protected:
  OsmesaRenderWindow() = default;
  ~OsmesaRenderWindow() override = default;

 private:
  OSMesaContext context_ = nullptr;
  unsigned char* buffer_ = nullptr;
  int buffer_width_ = 0;
  int buffer_height_ = 0;
};

vtkStandardNewMacro(OsmesaRenderWindow);

struct OffscreenContext::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;   // OSMesa's default framebuffer (VTK does not blit to it)
  std::vector<unsigned char> picture;  // the last frame, read from VTK's display framebuffer
  vtkSmartPointer<OsmesaRenderWindow> window;
  int width = 0;
  int height = 0;
};

namespace {

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument("OffscreenContext: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1..16384");
  }
}

// The process must be linked so that GLEW's glXGetProcAddressARB is ours (exported from the
// executable) and the plain gl* calls VTK makes reach libOSMesa rather than libGL/libOpenGL.
void check_process_linkage() {
  void* resolved = dlsym(RTLD_DEFAULT, "glXGetProcAddressARB");
  if (resolved != reinterpret_cast<void*>(&glXGetProcAddressARB)) {
    throw std::runtime_error(
        "flumelab_render: glXGetProcAddressARB resolves to libGLX, not to the OSMesa shim; link the "
        "executable against flumelab_render (it exports the symbol with "
        "-Wl,--export-dynamic-symbol=glXGetProcAddressARB) or with ENABLE_EXPORTS / -rdynamic");
  }
}

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : state_(std::make_unique<State>()) {
  check_size(width, height);
  check_process_linkage();
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 2,
                            0};
  state_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (state_->context == nullptr) {
    throw std::runtime_error("OffscreenContext: OSMesaCreateContextAttribs failed (core profile 3.2)");
  }
  state_->width = width;
  state_->height = height;
  state_->buffer.assign(4 * static_cast<std::size_t>(width) * height, 0);
  state_->picture.assign(4 * static_cast<std::size_t>(width) * height, 0);
  if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(state_->context);
    throw std::runtime_error("OffscreenContext: OSMesaMakeCurrent failed");
  }
  if (glGetString(GL_VERSION) == nullptr) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(state_->context);
    throw std::runtime_error(
        "flumelab_render: gl* calls do not reach OSMesa; libOSMesa must come before libGL/libOpenGL "
        "among the executable's libraries (link flumelab_render before any OpenGL library)");
  }
  state_->window = vtkSmartPointer<OsmesaRenderWindow>::New();
  OsmesaRenderWindow* window = state_->window;
  window->attach(state_->context, state_->buffer.data(), width, height);
  window->SetOwnContext(false);
  window->SetReadyForRendering(true);
  window->SetIsCurrent(true);
  window->SetMapped(1);
  window->SetMultiSamples(0);  // llvmpipe: 4x MSAA doubles the frame time and washes out thin arrows
  window->SetSize(width, height);
  window->SetFrameBlitModeToNoBlit();  // frame() reads VTK's display framebuffer itself
  window->InitializeFromCurrentContext();
}

OffscreenContext::~OffscreenContext() {
  if (!state_) return;
  if (state_->window) {
    state_->window->MakeCurrent();
    state_->window->Finalize();  // releases VTK's graphics resources while the context is current
    state_->window->attach(nullptr, nullptr, 0, 0);
  }
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(state_->context);
}

vtkRenderWindow* OffscreenContext::window() const { return state_->window; }
int OffscreenContext::width() const { return state_->width; }
int OffscreenContext::height() const { return state_->height; }

void OffscreenContext::resize(int width, int height) {
  check_size(width, height);
  if (width == state_->width && height == state_->height) return;
  state_->width = width;
  state_->height = height;
  state_->buffer.assign(4 * static_cast<std::size_t>(width) * height, 0);
  state_->picture.assign(4 * static_cast<std::size_t>(width) * height, 0);
  state_->window->attach(state_->context, state_->buffer.data(), width, height);
  state_->window->MakeCurrent();
  state_->window->SetSize(width, height);
}

void OffscreenContext::render() {
  state_->window->MakeCurrent();
  state_->window->Render();
}

RgbaBuffer OffscreenContext::frame() const {
  OsmesaRenderWindow* window = state_->window;
  window->MakeCurrent();
  read_display_framebuffer(window, state_->width, state_->height, state_->picture.data());
  return {state_->picture.data(), state_->width, state_->height};
}

std::uint8_t* OffscreenContext::writable_pixels() { return state_->picture.data(); }

RgbImage OffscreenContext::capture() const { return to_rgb_image(frame()); }

RgbImage OffscreenContext::read_back_through_vtk() const {
  OsmesaRenderWindow* window = state_->window;
  window->MakeCurrent();
  vtkNew<vtkUnsignedCharArray> data;
  const int width = state_->width;
  const int height = state_->height;
  window->GetPixelData(0, 0, width - 1, height - 1, /*front=*/1, data, /*right=*/0);
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  for (int row = 0; row < height; ++row) {  // OpenGL rows start at the bottom
    std::memcpy(image.pixels.data() + row_bytes * row, data->GetPointer(0) + row_bytes * (height - 1 - row),
                row_bytes);
  }
  return image;
}

std::string OffscreenContext::renderer_description() const {
  state_->window->MakeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace flumelab
