// The Dear ImGui front end: a GLFW window with the live field, the gauges, the run controls and
// panels generated from the parameter table (app/gui/README in the main README, "The GUI").
#pragma once
#include <string>
#include <vector>

namespace flumelab {

struct GuiOptions {
  std::string preset;                  // preset file (default: presets/double-perforated-caisson.toml)
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string resume;                  // a run directory: start from its checkpoint (read only)
  double duration_s = -1.0;            // > 0: time.duration_s (for --resume: at or after the checkpoint)
  std::string out = "gui-output";      // folder of the saved pictures, states and presets
  int threads = 0;                     // solver threads (0: all cores but one for the interface)
  int width = 1600, height = 900;      // window size (pixels)
  double fps = 60.0;                   // frame rate while the user works the window
  double idle_fps = 20.0;              // frame rate after 2 s without input (frees the cores for the solver)
  bool paused = false;                 // start paused
  std::string style = "pressure";      // field shown first (a frame style name)
  // Scripted use (tests, documentation): after the field has first been shown, run `frames`
  // interface frames, then do the save actions asked for and exit.
  int frames = 0;
  double wait_for_time_s = 0.0;        // with `frames`: first wait until the run has reached this time
  std::string screenshot;              // PNG of the whole window
  std::string save_png, save_vtu, save_preset;  // the Save buttons' actions, to these paths
};

// Runs the window until it is closed (or the scripted frames are done). Returns the exit code:
// 0, 1 when the GUI failed, 2 when there is no display or the input is bad (the message says which).
int run_gui(const GuiOptions& options);

}  // namespace flumelab
