// flumelab-gui: the Dear ImGui front end (also started by `flumelab gui`). Linked without the
// headless OSMesa library, so VTK and ImGui draw through the window system's OpenGL.
#include "app/case/hdf5_file.hpp"
#include "app/gui/gui_app.hpp"
#include "app/visual/case_pictures.hpp"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  flumelab::keep_hdf5_exit_handler_off();
  CLI::App app{"flumelab gui: watch and steer a flume live (GLFW + OpenGL 3 + Dear ImGui)"};
  flumelab::GuiOptions options;
  app.add_option("preset", options.preset, "preset file (default: presets/double-perforated-caisson.toml)");
  app.add_option("--set", options.overrides, "override a preset key: --set sph.dp_m=0.02 (repeatable)");
  app.add_option("--resume", options.resume,
                 "a run directory: start from its checkpoint, with its series so far (the run is only read)");
  app.add_option("--duration", options.duration_s, "simulated time in seconds (overrides time.duration_s)")
      ->check(CLI::Range(1e-6, 1e6));
  app.add_option("--out", options.out, "folder of the saved pictures, states and presets (default gui-output)");
  app.add_option("--threads", options.threads, "solver threads (default: all cores but one)")->check(CLI::Range(1, 1024));
  app.add_option("--width", options.width, "window width in pixels")->check(CLI::Range(640, 8192));
  app.add_option("--height", options.height, "window height in pixels")->check(CLI::Range(480, 8192));
  app.add_option("--fps", options.fps, "frame rate while you work the window (default 60)")->check(CLI::Range(1.0, 240.0));
  app.add_option("--idle-fps", options.idle_fps, "frame rate after 2 s without input (default 20)")
      ->check(CLI::Range(1.0, 240.0));
  app.add_flag("--paused", options.paused, "start paused (Resume or Step to go on)");
  app.add_option("--style", options.style, "field shown first: " + flumelab::frame_style_list());
  app.add_option("--frames", options.frames,
                 "scripted: after the field first shows, run N frames, then save what is asked and exit")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--wait-for", options.wait_for_time_s,
                 "scripted: count the frames only once the run has reached this simulated time (s)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--screenshot", options.screenshot, "scripted: PNG of the whole window after the frames");
  app.add_option("--save-png", options.save_png, "scripted: the Save panel's field PNG, to this path");
  app.add_option("--save-vtu", options.save_vtu, "scripted: the Save panel's state .vtu, to this path");
  app.add_option("--save-preset", options.save_preset, "scripted: the Save panel's preset, to this path");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  return flumelab::run_gui(options);
}
