// Runs one case into a run directory: preset as run, energy and probe series, status.
#pragma once
#include "app/frame_output.hpp"

#include "engine/runner.hpp"
#include "engine/simulation_config.hpp"

#include <string>

namespace flumelab {

// Visual outputs of a run. The defaults (nothing) are those of the validation runs; `flumelab run`
// writes VTU unless --no-vtu and renders frames with --render.
struct CaseOutputs {
  bool vtu = false;      // RUN_DIR/vtu/particles_NNNNNN.vtu, vtu/boundary.vtu, RUN_DIR/run.pvd
  bool frames = false;   // RUN_DIR/frames/{pressure,velocity,panel}_NNNNN.png
  FrameOutputOptions frame_options;
};

struct CaseRunResult {
  RunSummary summary;
  std::size_t particles = 0, fluid = 0, boundary = 0;
  double last_dt = 0.0;
  std::size_t vtu_steps = 0;     // .vtu files written
  double vtu_ms = 0.0;           // total time writing them
  int frame_outputs = 0;         // outputs rendered (each one PNG per style)
  double frame_ms = 0.0;         // time the run waited for its frames (drawing, handing over to the PNG thread)
  double frame_png_ms = 0.0;     // PNG encoding on the background thread, overlapping the run
};

// Throws PresetError (exit 2) when RUN_DIR holds a run and !overwrite, SimulationFailure (exit 1)
// when a guard trips (status.json then says "failed").
// Removes the visual outputs of an earlier run (vtu/, frames/, plots/, run.pvd) when RUN_DIR is reused.
CaseRunResult run_case(const SimulationConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads, const CaseOutputs& outputs);
// The same without visual outputs (the validation runs).
CaseRunResult run_case(const SimulationConfig& config, const std::string& run_directory, bool quiet, bool overwrite,
                       int threads);

}  // namespace flumelab
