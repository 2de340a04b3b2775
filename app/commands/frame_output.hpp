// Visual outputs of a run: ParaView files (RUN_DIR/vtu/*.vtu, RUN_DIR/run.pvd) and rendered
// frames (RUN_DIR/frames/*.png), as run observers; shared by `flumelab run` and `flumelab render`.
#pragma once
#include "app/case/case_runner.hpp"
#include "app/visual/case_pictures.hpp"

#include "engine/sph/runner.hpp"
#include "app/case/case_config.hpp"

#include "render/background_png_writer.hpp"
#include "render/field_renderer.hpp"
#include "render/field_snapshot.hpp"
#include "render/vtu_writer.hpp"

#include <memory>
#include <string>
#include <vector>

namespace flumelab {

// RUN_DIR/run.pvd (render's PvdAppender) lists files relative to RUN_DIR ("vtu/particles_000042.vtu").
// RUN_DIR/vtu/particles_NNNNNN.vtu every output (all particles: fluid, walls, moving walls; point
// arrays pressure, velocity, speed, density, kind) through render's VtuSeriesWriter, which also keeps
// RUN_DIR/vtu/particles.pvd; RUN_DIR/run.pvd lists the same steps; RUN_DIR/vtu/boundary.vtu holds the
// boundary particles (walls, structure, paddle at t = 0), written once at the first output.
//
// With a stride k > 1 (time.snapshot_interval_s) only every k-th output is written (output 0, k, 2k ...).
class VtuOutput : public RunObserver {
 public:
  VtuOutput(const std::string& run_directory, std::string title, double still_water_level, int stride = 1);
  void on_output(const Simulation& simulation, int output_index) override;
  // A resumed run: keeps the collections' first `snapshots` entries (and boundary.vtu of t = 0).
  void resume(std::size_t snapshots);

  std::size_t steps() const { return series_.entries().size(); }
  double milliseconds() const { return milliseconds_; }  // total time spent writing
  std::string collection_path() const { return run_collection_.path(); }

 private:
  std::string run_directory_;
  std::string title_;
  double still_water_level_;
  VtuSeriesWriter series_;
  PvdAppender run_collection_;
  bool boundary_written_ = false;
  int stride_ = 1;
  double milliseconds_ = 0.0;
};

// A saved snapshot of a run: its time and .vtu path.
struct RunSnapshot {
  double time = 0.0;
  std::string path;
};
// The run's snapshots in order: RUN_DIR/run.pvd, else RUN_DIR/vtu/particles.pvd, else
// vtu/particles_*.vtu by name (times 0); empty when there are none. Throws on an unreadable .pvd.
// run.h5's snapshots (RUN_DIR/snapshots/*.h5) where the run has them, else the VTU series.
std::vector<RunSnapshot> run_snapshots(const std::string& run_directory);
// One snapshot of run_snapshots(), from its .h5 or .vtu file.
FieldSnapshot read_run_snapshot(const std::string& path);

// Writes the boundary particles (kind != fluid) of a view as one .vtu file.
void write_boundary_vtu(const FieldView& view, const std::string& path);

struct FrameOutputOptions {
  FrameOptions frame;                      // size, colour map; ranges fixed for the whole run by default
  std::vector<FrameStyle> styles = all_frame_styles();
  int stride = 1;                          // render every stride-th output (time.snapshot_interval_s)
};

// Renders RUN_DIR/frames/<style>_NNNNN.png for every output with one FieldRenderer for the whole run
// (fixed colour ranges and framing, taken from the first frame). NNNNN is the snapshot index (the
// output index over the stride), so the frames of a run are numbered without gaps for ffmpeg. The
// PNG files are encoded on a background thread (BackgroundPngWriter): the run goes on while the
// last pictures of an output are compressed; finish() (called at the run's end) waits for them.
class FrameOutput : public RunObserver {
 public:
  FrameOutput(const std::string& run_directory, std::string title, double still_water_level,
              const FrameOutputOptions& options = {});
  void on_output(const Simulation& simulation, int output_index) override;
  void on_finish(const Simulation& simulation) override;

  // Renders one view into the frames directory (used by `flumelab render` too).
  void write_frames(const FieldView& view, int index);
  // Waits until every picture is on disk; throws std::runtime_error naming a file that failed.
  void finish();

  int frames() const { return frames_; }                 // outputs rendered
  double milliseconds() const { return milliseconds_; }  // time the caller waited: drawing, handing over, finish()
  double encode_milliseconds() const { return writer_.encode_milliseconds(); }  // PNG time on the worker
  const FieldRenderer& renderer() const { return renderer_; }
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  std::string title_;
  double still_water_level_;
  std::vector<FrameStyle> styles_;
  int stride_ = 1;
  FieldRenderer renderer_;
  BackgroundPngWriter writer_{3};  // one output's pictures
  int frames_ = 0;
  double milliseconds_ = 0.0;
};

// The visual outputs of `flumelab run`: VTU snapshots (unless off) and rendered frames (--render),
// attached to the run once its case is built.
struct VisualOutputOptions {
  bool vtu = true;
  bool frames = false;
  FrameOutputOptions frame_options;
};

class VisualOutputs : public RunOutputs {
 public:
  explicit VisualOutputs(VisualOutputOptions options) : options_(std::move(options)) {}
  void attach(const FlumeCase& flume, const RunDirectory& directory, Runner& runner,
              const ResumePoint* resume) override;
  void write_summary(std::ostream& json) const override;
  const VtuOutput* vtu() const { return vtu_.get(); }
  const FrameOutput* frames() const { return frames_.get(); }

 private:
  VisualOutputOptions options_;
  std::unique_ptr<VtuOutput> vtu_;
  std::unique_ptr<FrameOutput> frames_;
};

}  // namespace flumelab
