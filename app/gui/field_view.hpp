// The GUI's field picture: render/'s FieldRenderer on a hidden GLFW window's OpenGL context, drawn
// on a thread of its own so that the interface keeps its frame rate while VTK draws.
#pragma once
#include "app/case/case_config.hpp"

#include "render/field_renderer.hpp"
#include "render/field_snapshot.hpp"

#include <array>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

struct GLFWwindow;

namespace flumelab {

// What the view shows: the frame style and the picture's size. Everything else about the picture
// (colour map, colour range mode, framing, range tops) is the case config's [picture] section,
// edited live in the GUI through the same parameter table that presets use.
struct FieldViewSettings {
  FrameStyle style = FrameStyle::pressure;
  int width = 1280, height = 560;  // pixels of the picture
};

// A finished picture: bottom-up RGBA, and the ranges it was drawn with.
struct FieldPicture {
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  double time = 0.0;
  std::uint64_t serial = 0;                 // grows with every picture
  std::array<double, 2> range = {0.0, 1.0}; // colour range of the picture's (first) panel
  double milliseconds = 0.0;                // drawing time
  std::string renderer;                     // GL_RENDERER of the context
  std::string error;                        // why the picture could not be drawn
};

class LiveFieldView {
 public:
  // Creates the hidden window on the calling thread (GLFW's rule: the main thread) and starts the
  // drawing thread. Throws std::runtime_error when the context cannot be created.
  LiveFieldView();
  ~LiveFieldView();
  LiveFieldView(const LiveFieldView&) = delete;
  LiveFieldView& operator=(const LiveFieldView&) = delete;

  // Draws `snapshot` of `config`'s case with `settings` (the newest request wins; a request waits
  // while the previous picture is drawn).
  void request(const CaseConfig& config, std::shared_ptr<const FieldSnapshot> snapshot,
               const FieldViewSettings& settings);
  // The newest picture when it is newer than `serial`; copies it into `picture`.
  bool newest(std::uint64_t serial, FieldPicture& picture) const;
  bool busy() const;

 private:
  void draw_loop();

  GLFWwindow* window_ = nullptr;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, pending_ = false, drawing_ = false;
  CaseConfig config_;
  std::shared_ptr<const FieldSnapshot> snapshot_;
  FieldViewSettings settings_;
  FieldPicture picture_;
  std::thread thread_;
};

}  // namespace flumelab
