// The GUI's field picture: FieldRenderer on a hidden GLFW context, on a drawing thread of its own.
#include "app/gui/field_view.hpp"

#include "app/case/preset_file.hpp"
#include "app/visual/case_pictures.hpp"

// GLEW (through VTK's header) before any other OpenGL header, GLFW without its own GL header.
#include <vtk_glew.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <stdexcept>

namespace flumelab {

namespace {

// vtkGenericOpenGLRenderWindow on the context of a GLFW window it does not own.
class GlfwVtkWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static GlfwVtkWindow* New();
  vtkTypeMacro(GlfwVtkWindow, vtkGenericOpenGLRenderWindow);
  void attach(GLFWwindow* window) { window_ = window; }
  void MakeCurrent() override {
    if (window_ && glfwGetCurrentContext() != window_) glfwMakeContextCurrent(window_);
  }
  bool IsCurrent() override { return window_ && glfwGetCurrentContext() == window_; }
  int SupportsOpenGL() override { return 1; }
  vtkTypeBool IsDirect() override { return 1; }

 protected:
  GlfwVtkWindow() = default;
  ~GlfwVtkWindow() override = default;

 private:
  GLFWwindow* window_ = nullptr;
};

vtkStandardNewMacro(GlfwVtkWindow);

// The surface FieldRenderer draws on: VTK's framebuffers in the hidden window's context.
class GlfwRenderSurface : public RenderSurface {
 public:
  explicit GlfwRenderSurface(GLFWwindow* window) : window_(vtkSmartPointer<GlfwVtkWindow>::New()) {
    window_->attach(window);
    window_->MakeCurrent();
    window_->SetOwnContext(false);
    window_->SetReadyForRendering(true);
    window_->SetMapped(1);
    window_->SetMultiSamples(0);
    window_->SetSize(width_, height_);
    window_->SetFrameBlitModeToNoBlit();  // frame() reads VTK's display framebuffer itself
    window_->InitializeFromCurrentContext();
    picture_.assign(4 * static_cast<std::size_t>(width_) * height_, 0);
  }
  ~GlfwRenderSurface() override {
    window_->MakeCurrent();
    window_->Finalize();
  }
  vtkRenderWindow* window() const override { return window_; }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void resize(int width, int height) override {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
      throw std::invalid_argument("field view: picture size outside 1..16384");
    width_ = width;
    height_ = height;
    picture_.assign(4 * static_cast<std::size_t>(width) * height, 0);
    window_->MakeCurrent();
    window_->SetSize(width, height);
  }
  void render() override {
    window_->MakeCurrent();
    window_->Render();
  }
  RgbaBuffer frame() const override {
    window_->MakeCurrent();
    read_display_framebuffer(window_, width_, height_, const_cast<std::uint8_t*>(picture_.data()));
    return {picture_.data(), width_, height_};
  }
  std::uint8_t* writable_pixels() override { return picture_.data(); }
  std::string description() const {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
  }

 private:
  vtkSmartPointer<GlfwVtkWindow> window_;
  int width_ = 64, height_ = 64;
  std::vector<std::uint8_t> picture_;
};

// The colour range of a picture's first panel.
std::array<double, 2> first_range(const FieldRenderer& renderer, FrameStyle style) {
  switch (style) {
    case FrameStyle::velocity: return renderer.speed_range();
    case FrameStyle::wave_pressure: return renderer.wave_pressure_range();
    case FrameStyle::speed: return renderer.speed_range();
    default: return renderer.pressure_range();
  }
}

}  // namespace

LiveFieldView::LiveFieldView() {
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(64, 64, "flumelab field view", nullptr, nullptr);
  glfwDefaultWindowHints();
  if (!window_) throw std::runtime_error("cannot create an OpenGL 3.2 core context for the field view");
  thread_ = std::thread([this] { draw_loop(); });
}

LiveFieldView::~LiveFieldView() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  glfwDestroyWindow(window_);
}

void LiveFieldView::request(const CaseConfig& config, std::shared_ptr<const FieldSnapshot> snapshot,
                        const FieldViewSettings& settings) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    config_ = config;
    snapshot_ = std::move(snapshot);
    settings_ = settings;
    pending_ = true;
  }
  wake_.notify_all();
}

bool LiveFieldView::newest(std::uint64_t serial, FieldPicture& picture) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (picture_.serial <= serial) return false;
  picture = picture_;
  return true;
}

bool LiveFieldView::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_ || drawing_;
}

void LiveFieldView::draw_loop() {
  glfwMakeContextCurrent(window_);
  std::unique_ptr<GlfwRenderSurface> surface;
  std::unique_ptr<FieldRenderer> renderer;
  std::string renderer_key, description;
  std::uint64_t serial = 0;
  for (;;) {
    CaseConfig config;
    std::shared_ptr<const FieldSnapshot> snapshot;
    FieldViewSettings settings;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_; });
      if (stop_) break;
      config = config_;
      snapshot = snapshot_;
      settings = settings_;
      pending_ = false;
      drawing_ = true;
    }
    FieldPicture picture;
    try {
      if (!surface) {
        surface = std::make_unique<GlfwRenderSurface>(window_);
        description = surface->description();
      }
      // A new case, [picture] section or size starts a new renderer (its framing and fixed ranges
      // are taken from the first picture it draws, as in a headless run).
      config.picture.width_px = settings.width;
      config.picture.height_px = settings.height;
      const std::string key = write_preset(config);
      if (!renderer || key != renderer_key) {
        renderer.reset();
        renderer = std::make_unique<FieldRenderer>(case_frame_options(config), *surface);
        renderer_key = key;
      }
      if (snapshot) {
        const auto start = std::chrono::steady_clock::now();
        const RgbaBuffer buffer = renderer->render_in_place(snapshot->view(), settings.style);
        picture.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        picture.rgba.assign(buffer.pixels, buffer.pixels + 4 * static_cast<std::size_t>(buffer.width) * buffer.height);
        picture.width = buffer.width;
        picture.height = buffer.height;
        picture.time = snapshot->time;
        picture.range = first_range(*renderer, settings.style);
      }
    } catch (const std::exception& error) {
      picture.error = error.what();
    }
    picture.renderer = description;
    std::lock_guard<std::mutex> lock(mutex_);
    drawing_ = false;
    if (picture.rgba.empty() && picture.error.empty()) continue;
    picture.serial = ++serial;
    picture_ = std::move(picture);
  }
  renderer.reset();
  surface.reset();
  glfwMakeContextCurrent(nullptr);
}

}  // namespace flumelab
