// The Dear ImGui front end: window, run controls, parameter panels, live field, gauges and K_r.
#include "app/gui/gui_app.hpp"

#include "app/case/case_runner.hpp"
#include "app/case/parameters.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/reflection_report.hpp"
#include "app/gui/field_view.hpp"
#include "app/gui/live_simulation.hpp"
#include "app/gui/parameter_panel.hpp"
#include "app/gui/probe_plots.hpp"
#include "app/visual/case_pictures.hpp"

#include "render/rgb_image.hpp"
#include "render/vtu_writer.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace flumelab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The folder of the presets shipped with the source (the preset picker lists it).
std::string presets_directory() {
  if (fs::is_directory("presets")) return "presets";
  return std::string(FLUMELAB_SOURCE_DIR) + "/presets";
}

std::vector<std::string> preset_files() {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(presets_directory(), error))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// `path`, or path-2, path-3 ... before the extension: a save never replaces an earlier file.
std::string unused_path(const fs::path& path) {
  if (!fs::exists(path)) return path.string();
  for (int k = 2;; ++k) {
    fs::path candidate = path.parent_path() / (path.stem().string() + "-" + std::to_string(k) + path.extension().string());
    if (!fs::exists(candidate)) return candidate.string();
  }
}

std::string clock_text(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "--:--:--";
  const long long s = std::llround(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%02lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

std::string time_tag(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t%07.3fs", t);
  return text;
}

// The field picture as an OpenGL texture of the interface's context.
class FieldTexture {
 public:
  ~FieldTexture() {
    if (id_) glDeleteTextures(1, &id_);
  }
  void upload(const FieldPicture& picture) {
    if (!id_) glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // GL_RGB8: the picture's alpha (0 where VTK drew nothing under the particles) is not shown.
    if (picture.width != width_ || picture.height != height_) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, picture.width, picture.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   picture.rgba.data());
      width_ = picture.width;
      height_ = picture.height;
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, picture.rgba.data());
    }
  }
  ImTextureID id() const { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(id_)); }
  bool empty() const { return id_ == 0 || width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLuint id_ = 0;
  int width_ = 0, height_ = 0;
};

// Everything the window shows and steers.
class GuiSession {
 public:
  GuiSession(const GuiOptions& options, CaseConfig config, std::string preset_path)
      : options_(options), preset_path_(std::move(preset_path)), resume_directory_(options.resume),
        running_config_(config), pending_(config), view_config_(config) {
    parse_frame_style(options.style, &settings_.style);
    start(options.paused);
  }

  void start(bool paused) {
    simulation_.reset();
    picture_ = FieldPicture();
    requested_generation_ = 0;
    reflection_text_.clear();
    if (!resume_directory_.empty())
      simulation_ = std::make_unique<LiveSimulation>(running_config_, resume_directory_, solver_threads(), paused);
    else
      simulation_ = std::make_unique<LiveSimulation>(running_config_, solver_threads(), paused);
  }

  // Once per interface frame, before the widgets: new pictures, the running K_r.
  void update(LiveFieldView& view, FieldTexture& texture) {
    std::uint64_t generation = 0;
    const auto snapshot = simulation_->snapshot(&generation);
    const bool view_changed = settings_.style != drawn_settings_.style || settings_.width != drawn_settings_.width ||
                              settings_.height != drawn_settings_.height || view_edited_;
    // At most 20 pictures a second, and no more often than three drawing times: the drawing
    // thread then takes at most a third of a core from the solver (llvmpipe draws on the CPU).
    const double since_request = std::chrono::duration<double>(Clock::now() - last_request_).count();
    const bool due = since_request >= std::max(0.05, 3.0e-3 * picture_.milliseconds) || view_changed;
    if (snapshot && (generation != requested_generation_ || view_changed) && due && !view.busy()) {
      last_request_ = Clock::now();
      view.request(view_config_, snapshot, settings_);
      requested_generation_ = generation;
      drawn_settings_ = settings_;
      view_edited_ = false;
    }
    FieldPicture picture;
    if (view.newest(picture_.serial, picture)) {
      if (!picture.rgba.empty()) {
        texture.upload(picture);
        ++pictures_shown_;
        picture_ms_.push_back(picture.milliseconds);
      }
      picture_ = std::move(picture);
    }
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_reflection_).count() > 1.0) {
      last_reflection_ = now;
      update_reflection();
    }
  }

  void widgets(const FieldTexture& texture, const std::vector<std::pair<int, int>>& presses) {
    presses_ = &presses;
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->WorkPos);
    ImGui::SetNextWindowSize(viewport->WorkSize);
    ImGui::Begin("flumelab", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    const float panel_width = 430.0f;
    ImGui::BeginChild("controls", ImVec2(panel_width, 0), true);
    run_panel();
    case_panel();
    save_panel();
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("view", ImVec2(0, 0), false);
    view_panel(texture);
    ImGui::EndChild();
    ImGui::End();
  }

  bool field_shown() const { return pictures_shown_ > 0; }
  // "field pictures: 57 drawn, median 31 ms" (drawn on the drawing thread, shown as they came).
  std::string picture_statistics() const {
    if (picture_ms_.empty()) return "no field pictures";
    std::vector<double> sorted = picture_ms_;
    std::sort(sorted.begin(), sorted.end());
    char text[120];
    std::snprintf(text, sizeof text, "field pictures: %zu drawn, median %.0f ms (95 %% %.0f ms)", sorted.size(),
                  sorted[sorted.size() / 2], sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)]);
    return text;
  }
  // The running K_r line as the window shows it, computed now.
  const std::string& reflection_estimate() {
    update_reflection();
    return reflection_text_;
  }
  LiveStatus status() const { return simulation_->status(); }
  const std::string& message() const { return message_; }

  // The Save buttons' actions; each returns the path written ("" and a message when it could not).
  std::string save_png(const std::string& path) {
    if (picture_.rgba.empty()) return fail("no field picture yet");
    const std::string target = path.empty() ? default_path(std::string(frame_style_name(settings_.style)), ".png") : path;
    return attempt(target, [&] {
      write_png(RgbaBuffer{picture_.rgba.data(), picture_.width, picture_.height}, target);
    });
  }
  std::string save_vtu(const std::string& path) {
    const auto snapshot = simulation_->snapshot();
    if (!snapshot) return fail("no state yet");
    const std::string target = path.empty() ? default_path("state", ".vtu") : path;
    return attempt(target, [&] { write_vtu(snapshot->view(), target); });
  }
  std::string save_preset(const std::string& path) {
    const auto problems = validate_config(pending_);
    if (!problems.empty()) return fail("the parameters have problems: " + problems.front().key + ": " + problems.front().message);
    const std::string target = path.empty() ? default_path("preset", ".toml") : path;
    return attempt(target, [&] {
      std::ofstream file(target);
      file << write_preset(pending_);
      if (!file.good()) throw std::runtime_error(target + ": cannot write the preset");
    });
  }

 private:
  int solver_threads() const {
    if (options_.threads > 0) return options_.threads;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  }

  std::string fail(const std::string& text) {
    message_ = text;
    return "";
  }

  template <class Write>
  std::string attempt(const std::string& target, Write write) {
    try {
      const fs::path parent = fs::path(target).parent_path();
      if (!parent.empty()) fs::create_directories(parent);
      write();
      message_ = "saved " + target;
      return target;
    } catch (const std::exception& error) {
      return fail(error.what());
    }
  }

  std::string default_path(const std::string& what, const std::string& extension) const {
    const double t = picture_.rgba.empty() ? 0.0 : picture_.time;
    const fs::path path = fs::path(options_.out) / (running_config_.case_info.name + "_" + what + "_" + time_tag(t) + extension);
    return unused_path(path);
  }

  void update_reflection() {
    const LiveStatus status = simulation_->status();
    const CaseConfig& config = running_config_;
    if (config.wavemaker.type != WavemakerType::piston) {
      reflection_text_ = "K_r: the case has no wavemaker";
      return;
    }
    const std::vector<std::string> gauges = analysis_gauges(config);
    if (gauges.size() < 2) {
      reflection_text_ = "K_r: the preset names no analysis gauges (analysis.gauge_1, analysis.gauge_2)";
      return;
    }
    const double opens =
        config.analysis.window_start_s > 0.0 ? config.analysis.window_start_s : automatic_window_start(config);
    const double ready = opens + 2.0 * config.wavemaker.period_s;
    if (status.time < ready - 1e-6 * config.wavemaker.period_s) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "K_r from t = %.1f s (the analysis window opens at %.1f s and needs two periods)",
                    ready, opens);
      reflection_text_ = text;
      return;
    }
    try {
      const ReflectionReport report = separate_gauge_series(simulation_->probe_series("wave_gauges"), config, gauges,
                                                            config.analysis.window_start_s, 0.0, "the live gauges");
      char text[400];
      std::snprintf(text, sizeof text, "K_r = %.3f  (Goda & Suzuki, %s & %s: H_I = %.4f m, H_R = %.4f m, %.2f-%.2f s, %d periods)",
                    report.two_gauge.reflection_coefficient, gauges[0].c_str(), gauges[1].c_str(),
                    report.two_gauge.incident_height, report.two_gauge.reflected_height, report.two_gauge.window.start,
                    report.two_gauge.window.end, report.two_gauge.window.period_count);
      reflection_text_ = text;
      if (report.has_three_gauge) {
        std::snprintf(text, sizeof text, "\nK_r = %.3f  (Mansard & Funke, three gauges)",
                      report.three_gauge.reflection_coefficient);
        reflection_text_ += text;
      }
    } catch (const std::exception& error) {
      reflection_text_ = std::string("K_r: ") + error.what();
    }
  }

  void run_panel() {
    const LiveStatus status = simulation_->status();
    ImGui::Text("%s", running_config_.case_info.name.c_str());
    ImGui::TextDisabled("%s", preset_path_.c_str());
    if (!resume_directory_.empty()) ImGui::TextDisabled("from the checkpoint of %s", resume_directory_.c_str());
    ImGui::Separator();
    ImGui::Text("t = %.3f / %.3g s   (%s)", status.time, status.duration, live_phase_name(status.phase));
    ImGui::ProgressBar(status.duration > 0.0 ? static_cast<float>(status.time / status.duration) : 0.0f, ImVec2(-1, 0));
    ImGui::Text("%.0f steps/s   ETA %s   dt = %.2e s", status.steps_per_second, clock_text(status.eta_seconds).c_str(),
                status.last_dt);
    ImGui::Text("%zu particles (%zu fluid), %lld steps", status.particles, status.fluid, status.steps);
    ImGui::Text("interface %.0f fps, field picture %.0f ms", ImGui::GetIO().Framerate, picture_.milliseconds);
    if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());
    const bool over = status.phase == LivePhase::finished || status.phase == LivePhase::stopped ||
                      status.phase == LivePhase::failed;
    // Buttons and their keys (Space: pause / resume, S: one step, R: reset), not while typing.
    const bool space = pressed(GLFW_KEY_SPACE);
    if (over) {
      if (ImGui::Button("Start again") || space) act("start again", [&] { start(false); });
    } else if (simulation_->paused()) {
      if (ImGui::Button("Resume (Space)") || space) act("resume", [&] { simulation_->resume(); });
    } else if (ImGui::Button("Pause (Space)") || space) {
      act("pause", [&] { simulation_->pause(); });
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!simulation_->paused() || over);
    if (ImGui::Button("Step (S)")) act("one step", [&] { simulation_->step_once(); });
    if (simulation_->paused() && !over)
      for (int k = pressed_count(GLFW_KEY_S); k > 0; --k) act("one step", [&] { simulation_->step_once(); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)") || pressed(GLFW_KEY_R))
      act("reset", [&] { start(true); });
    ImGui::SameLine();
    ImGui::BeginDisabled(over);
    if (ImGui::Button("Stop")) act("stop", [&] { simulation_->stop(); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("Ctrl+Q quits");
    // A pause takes effect between two steps: say where.
    if (status.phase == LivePhase::paused && reported_phase_ != LivePhase::paused)
      std::cout << "flumelab gui: paused at t = " << status.time << " s, step " << status.steps << std::endl;
    reported_phase_ = status.phase;
  }

  // Presses of a key without modifiers since the last frame; none while a text field has the keyboard.
  int pressed_count(int key) const {
    if (!presses_ || ImGui::GetIO().WantTextInput) return 0;
    int count = 0;
    for (const auto& [k, mods] : *presses_) count += k == key && (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT)) == 0;
    return count;
  }
  bool pressed(int key) const { return pressed_count(key) > 0; }

  // A control's action, logged on standard output with the run's time and step (for scripts and
  // bug reports).
  template <class Action>
  void act(const char* what, Action action) {
    const LiveStatus status = simulation_->status();
    std::cout << "flumelab gui: " << what << " (t = " << status.time << " s, step " << status.steps << ")" << std::endl;
    action();
  }

  void case_panel() {
    if (!ImGui::CollapsingHeader("Case", ImGuiTreeNodeFlags_DefaultOpen)) return;
    bool changed = false;
    if (ImGui::BeginCombo("preset", fs::path(preset_path_).filename().string().c_str())) {
      for (const std::string& file : preset_files()) {
        if (ImGui::Selectable(fs::path(file).filename().string().c_str(), file == preset_path_)) {
          try {
            pending_ = load_preset(file);
            preset_path_ = file;
            new_preset_ = true;  // its own [picture] section comes with it
            changed = true;
            message_ = "loaded " + file + ": Apply and restart runs it";
          } catch (const std::exception& error) {
            message_ = error.what();
          }
        }
      }
      ImGui::EndCombo();
    }
    ImGui::PushItemWidth(150.0f);
    changed |= parameter_widgets(main_panel_keys(), pending_);
    if (ImGui::TreeNode("All parameters")) {
      changed |= all_parameter_widgets(pending_, {"picture"});
      ImGui::TreePop();
    }
    ImGui::PopItemWidth();
    if (changed || !pending_checked_) check_pending();
    for (const auto& problem : pending_problems_) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.25f, 0.2f, 1.0f));
      ImGui::TextWrapped("%s: %s", problem.key.c_str(), problem.message.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::BeginDisabled(!pending_problems_.empty());
    if (ImGui::Button(pending_differs_ ? "Apply and restart" : "Restart")) {
      if (pending_differs_) resume_directory_.clear();  // another case starts at t = 0
      running_config_ = pending_;
      const PictureSection picture = view_config_.picture;  // the view's live edits stay
      view_config_ = pending_;
      if (!new_preset_) view_config_.picture = picture;
      view_edited_ = true;
      new_preset_ = false;
      check_pending();
      start(false);
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!pending_differs_);
    if (ImGui::Button("Revert")) {
      pending_ = running_config_;
      new_preset_ = false;
      check_pending();
    }
    ImGui::EndDisabled();
    if (pending_differs_) ImGui::TextDisabled("edited: the run goes on with the applied values");
  }

  // The edited config's problems and whether it differs from the running one (only when edited:
  // validate_config builds the structure on the particle lattice).
  void check_pending() {
    pending_problems_ = validate_config(pending_);
    pending_differs_ = write_preset(pending_) != write_preset(running_config_);
    pending_checked_ = true;
  }

  void save_panel() {
    if (!ImGui::CollapsingHeader("Save", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::TextDisabled("into %s/", options_.out.c_str());
    if (ImGui::Button("Frame as PNG")) save_png("");
    ImGui::SameLine();
    if (ImGui::Button("State as .vtu")) save_vtu("");
    ImGui::SameLine();
    if (ImGui::Button("Parameters as preset")) save_preset("");
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
  }

  void view_panel(const FieldTexture& texture) {
    ImGui::PushItemWidth(320.0f);
    if (ImGui::BeginCombo("field", frame_style_label(settings_.style))) {
      for (FrameStyle style : all_frame_styles())
        if (ImGui::Selectable(frame_style_label(style), style == settings_.style)) settings_.style = style;
      ImGui::EndCombo();
    }
    ImGui::PopItemWidth();
    ImGui::SameLine();
    bool zoom = view_config_.picture.framing == PictureFraming::structure;
    if (ImGui::Checkbox("zoom to the structure", &zoom)) {
      view_config_.picture.framing = zoom ? PictureFraming::structure : PictureFraming::flume;
      view_edited_ = true;
    }
    ImGui::SameLine();
    ImGui::Text("colours %.3g .. %.3g", picture_.range[0], picture_.range[1]);
    if (ImGui::TreeNode("Picture")) {
      ImGui::PushItemWidth(160.0f);
      view_edited_ |= parameter_widgets(view_panel_keys(), view_config_);
      ImGui::PopItemWidth();
      ImGui::TreePop();
    }
    // The picture fills the width; its pixel size follows the panel (a new size redraws).
    const float charts_height = 2 * 170.0f + 3 * ImGui::GetTextLineHeightWithSpacing() + 24.0f;
    const ImVec2 available = ImGui::GetContentRegionAvail();
    const float image_height = std::max(120.0f, available.y - charts_height);
    const int width = std::max(64, static_cast<int>(available.x) / 8 * 8);
    const int height = std::max(64, static_cast<int>(image_height) / 8 * 8);
    settings_.width = width;
    settings_.height = height;
    if (!texture.empty()) {
      const float scale = std::min(available.x / texture.width(), image_height / texture.height());
      ImGui::Image(texture.id(), ImVec2(texture.width() * scale, texture.height() * scale), ImVec2(0, 1), ImVec2(1, 0));
    } else {
      ImGui::Dummy(ImVec2(available.x, image_height));
    }
    if (!picture_.error.empty()) ImGui::TextWrapped("field view: %s", picture_.error.c_str());
    ImGui::TextUnformatted(reflection_text_.c_str());
    chart("wave_gauges", "eta (mm)", 1000.0);
    chart("pressure", "p (kPa)", 0.001);
  }

  void chart(const std::string& kind, const std::string& unit, double scale) {
    const ProbeSeries series = simulation_->probe_series(kind);
    std::vector<std::size_t> columns;
    for (std::size_t c = 1; c < series.names.size() && columns.size() < 8; ++c) columns.push_back(c);
    ImGui::TextDisabled("%s: the last 10 s, t in s", kind == "wave_gauges" ? "wave gauges" : "pressure probes");
    time_series_chart(kind.c_str(), series, columns, 10.0, scale, unit, 170.0f);
  }

  GuiOptions options_;
  std::string preset_path_;
  std::string resume_directory_;  // the run whose checkpoint Start, Reset and Restart go back to
  CaseConfig running_config_, pending_, view_config_;
  std::vector<ConfigProblem> pending_problems_;
  bool pending_differs_ = false, pending_checked_ = false, new_preset_ = false;
  FieldViewSettings settings_, drawn_settings_;
  bool view_edited_ = false;
  const std::vector<std::pair<int, int>>* presses_ = nullptr;  // this frame's key presses
  LivePhase reported_phase_ = LivePhase::building;  // the [picture] keys changed since the last picture was asked for
  std::unique_ptr<LiveSimulation> simulation_;
  FieldPicture picture_;
  std::uint64_t requested_generation_ = 0;
  int pictures_shown_ = 0;
  std::vector<double> picture_ms_;  // drawing time of every picture shown
  std::string reflection_text_, message_;
  Clock::time_point last_reflection_{}, last_request_{};
};

// The interface thread's own work per frame (events, widgets, draw calls), the buffer swap (where
// a software OpenGL rasterises the frame) and the frame rate, over the frames so far.
std::string frame_statistics(std::vector<double> work_ms, std::vector<double> swap_ms, std::vector<double> interval_ms) {
  if (work_ms.empty() || interval_ms.size() < 2) return "no frames";
  auto quantile = [](std::vector<double>& values, double q) {
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()))];
  };
  interval_ms.erase(interval_ms.begin());  // the first has no previous frame
  double total = 0.0;
  for (double ms : interval_ms) total += ms;
  char text[300];
  std::snprintf(text, sizeof text,
                "frame work median %.1f ms (95 %% %.1f ms), buffer swap median %.1f ms (95 %% %.1f ms), %.1f frames/s "
                "over %zu frames",
                quantile(work_ms, 0.5), quantile(work_ms, 0.95), swap_ms.empty() ? 0.0 : quantile(swap_ms, 0.5),
                swap_ms.empty() ? 0.0 : quantile(swap_ms, 0.95), 1000.0 * interval_ms.size() / total, interval_ms.size());
  return text;
}

// When the user last moved, clicked, scrolled or typed, and how many such events there were.
// Key presses are kept here as they arrive: Dear ImGui 1.86 samples key state once per frame, so a
// press and release within one frame (a fast typist, xdotool) would be lost.
struct InputClock {
  Clock::time_point last = Clock::now();
  unsigned long events = 0;
  std::vector<std::pair<int, int>> presses;  // GLFW key and modifiers, since the last frame
};

void touched(GLFWwindow* window) {
  auto* input = static_cast<InputClock*>(glfwGetWindowUserPointer(window));
  input->last = Clock::now();
  ++input->events;
}

// The window's back buffer as a PNG (after ImGui has drawn, before the swap).
void write_screenshot(GLFWwindow* window, const std::string& path) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  std::vector<std::uint8_t> pixels(4 * static_cast<std::size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  write_png(RgbaBuffer{pixels.data(), width, height}, path);
}

}  // namespace

int run_gui(const GuiOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << "flumelab gui: no display (DISPLAY is not set). The GUI needs a window system; without one use the "
                 "headless commands: `flumelab run PRESET --render`, `flumelab render RUN_DIR`, `flumelab figures "
                 "RUN_DIR`, or run the GUI under a virtual display: `xvfb-run -a flumelab gui PRESET`.\n";
    return 2;
  }
  for (const std::string* path : {&options.screenshot, &options.save_png, &options.save_vtu, &options.save_preset}) {
    if (!path->empty() && fs::exists(*path)) {
      std::cerr << "flumelab gui: " << *path << " exists; the GUI does not overwrite files (choose another name)\n";
      return 2;
    }
  }
  FrameStyle style;
  if (!parse_frame_style(options.style, &style)) {
    std::cerr << "flumelab gui: --style " << options.style << ": expected " << frame_style_list() << "\n";
    return 2;
  }
  std::string preset =
      options.preset.empty() ? presets_directory() + "/double-perforated-caisson.toml" : options.preset;
  CaseConfig config;
  try {
    if (!options.resume.empty()) {
      if (!options.preset.empty() || !options.overrides.empty())
        throw PresetError("flumelab gui: --resume RUN_DIR takes the run's own preset; give no preset and no --set");
      config = resume_config(options.resume, options.duration_s);
      preset = options.resume + "/preset.toml";
    } else {
      std::vector<std::string> overrides = options.overrides;
      if (options.duration_s > 0.0) overrides.push_back("time.duration_s=" + format_number(options.duration_s));
      config = load_preset(preset, overrides);
    }
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }

  glfwSetErrorCallback([](int code, const char* text) { std::cerr << "GLFW error " << code << ": " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << "flumelab gui: cannot open the display '" << (display ? display : "") << "' (glfwInit failed); use the "
                 "headless commands (`flumelab run PRESET --render`) or `xvfb-run -a flumelab gui PRESET`\n";
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "flumelab", nullptr, nullptr);
  if (!window) {
    std::cerr << "flumelab gui: cannot create an OpenGL 3.2 window\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (fs::exists(font)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
  ImGui::StyleColorsLight();
  // Input callbacks before ImGui's (which chains to them): when the user last did something.
  InputClock input;
  glfwSetWindowUserPointer(window, &input);
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { touched(w); });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { touched(w); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { touched(w); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    touched(w);
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
      static_cast<InputClock*>(glfwGetWindowUserPointer(w))->presses.emplace_back(key, mods);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { touched(w); });
  glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int, int) { touched(w); });
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 150");

  int exit_code = 0;
  try {
    LiveFieldView view;
    FieldTexture texture;
    GuiSession session(options, config, preset);
    int frames_after_field = 0;
    const auto started = Clock::now();
    // options.fps while the user works the window (input in the last 2 s), options.idle_fps else:
    // on a machine without a GPU every frame is rasterised on the cores the solver uses.
    auto next_frame = Clock::now();
    std::vector<double> work_ms, swap_ms, interval_ms;  // per frame: the interface's own work, the swap, frame to frame
    auto previous_frame = Clock::now();
    while (!glfwWindowShouldClose(window)) {
      const auto frame_start = Clock::now();
      interval_ms.push_back(std::chrono::duration<double, std::milli>(frame_start - previous_frame).count());
      previous_frame = frame_start;
      glfwPollEvents();
      session.update(view, texture);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      session.widgets(texture, input.presses);
      for (const auto& [key, mods] : input.presses)
        if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL)) glfwSetWindowShouldClose(window, GLFW_TRUE);
      input.presses.clear();
      ImGui::Render();
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      glViewport(0, 0, width, height);
      glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (options.frames > 0) {
        const LiveStatus status = session.status();
        const bool reached = status.time >= options.wait_for_time_s || status.phase == LivePhase::finished ||
                             status.phase == LivePhase::stopped;
        if (status.phase == LivePhase::failed) {
          std::cerr << "flumelab gui: the run failed: " << status.message << "\n";
          exit_code = 1;
          break;
        }
        if (session.field_shown() && reached) ++frames_after_field;
        if (frames_after_field >= options.frames) {
          if (!options.screenshot.empty()) write_screenshot(window, options.screenshot);
          bool saved = true;
          if (!options.save_png.empty()) saved &= !session.save_png(options.save_png).empty();
          if (!options.save_vtu.empty()) saved &= !session.save_vtu(options.save_vtu).empty();
          if (!options.save_preset.empty()) saved &= !session.save_preset(options.save_preset).empty();
          if (!saved) {
            std::cerr << "flumelab gui: " << session.message() << "\n";
            exit_code = 1;
          }
          std::cout << "flumelab gui: " << options.frames << " frames after the field showed, at t = " << status.time
                    << " s, step " << status.steps << ", " << live_phase_name(status.phase) << "; " << frame_statistics(work_ms, swap_ms, interval_ms) << "; " << session.picture_statistics()
                    << (options.screenshot.empty() ? "" : "; screenshot " + options.screenshot) << "\n"
                    << "flumelab gui: " << session.reflection_estimate() << "\n";
          break;
        }
        if (!session.field_shown() && std::chrono::duration<double>(Clock::now() - started).count() > 600.0) {
          std::cerr << "flumelab gui: the field did not show within 600 s\n";
          exit_code = 1;
          break;
        }
      }
      work_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count());
      const auto swap_start = Clock::now();
      glfwSwapBuffers(window);
      swap_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - swap_start).count());
      const bool active = std::chrono::duration<double>(Clock::now() - input.last).count() < 2.0;
      next_frame += std::chrono::microseconds(static_cast<long long>(1e6 / (active ? options.fps : options.idle_fps)));
      auto now = Clock::now();
      if (next_frame <= now) next_frame = now;
      while (now < next_frame) {  // input wakes the loop at once
        const auto before = input.events;
        glfwWaitEventsTimeout(std::chrono::duration<double>(next_frame - now).count());
        if (input.events != before) break;
        now = Clock::now();
      }
    }
    if (glfwWindowShouldClose(window)) {
      const LiveStatus status = session.status();
      std::cout << "flumelab gui: closed at t = " << status.time << " s, step " << status.steps << ", "
                << live_phase_name(status.phase) << std::endl;
    }
  } catch (const std::exception& error) {
    std::cerr << "flumelab gui: " << error.what() << "\n";
    exit_code = 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace flumelab
