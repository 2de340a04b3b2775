// The figure-10 case's outputs: snapshots every k-th output (time.snapshot_interval_s), the
// wave-pressure frames, and `flumelab figures` (figure 10 fields, figures 11-12 velocity lines and
// their CSV read straight from the probe series). Runs with DISPLAY unset.
#include "command_line_helpers.hpp"

#include "app/case/probe_series.hpp"
#include "app/case/run_file.hpp"
#include "render/rgb_image.hpp"
#include "render/vtu_writer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace flumelab;
namespace fs = std::filesystem;
using flumelab::testing::read;
using flumelab::testing::run;
using flumelab::testing::scratch;

namespace {

const std::string& tiny = flumelab::testing::tiny_preset;

std::size_t count_files(const fs::path& folder, const std::string& prefix) {
  std::size_t n = 0;
  if (!fs::is_directory(folder)) return 0;
  for (const auto& f : fs::directory_iterator(folder))
    if (f.path().filename().string().rfind(prefix, 0) == 0) ++n;
  return n;
}

// The tiny perforated caisson for 0.4 s: probes every 0.02 s, snapshots every 0.1 s, figure times
// 0.2 and 0.4 s, small pictures.
testing::Result run_tiny_case(const fs::path& dir, const std::string& extra = "") {
  return run("run " + tiny + " --out " + dir.string() +
                 " --duration 0.4 --threads 1 --quiet --render --set time.snapshot_interval_s=0.1"
                 " --set picture.figure_times_s=0.2,0.4 --set picture.width_px=320 --set picture.height_px=200 " +
                 extra,
             "env -u DISPLAY");
}

}  // namespace

TEST_CASE("Snapshots and frames every k-th output, probes every output, wave-pressure frames", "[frames][figures]") {
  const fs::path dir = scratch("snapshots") / "run";
  const auto result = run_tiny_case(dir);
  INFO(result.output);
  REQUIRE(result.code == 0);
  // 0.4 s at 0.02 s: 21 probe rows; at 0.1 s: 5 snapshots (0, 0.1, 0.2, 0.3, 0.4).
  const ProbeSeries gauges = read_probe_csv((dir / "probes" / "wave_gauges.csv").string());
  CHECK(gauges.columns[0].size() == 21);
  const std::vector<PvdEntry> steps = read_pvd((dir / "run.pvd").string());
  REQUIRE(steps.size() == 5);
  for (std::size_t k = 0; k < steps.size(); ++k) CHECK(steps[k].time == Approx(0.1 * k).margin(1e-9));
  CHECK(count_files(dir / "vtu", "particles_0") == 5);
  // Frames numbered without gaps (ffmpeg reads %05d from 0): 00000 .. 00004 in every style.
  for (const std::string style : {"pressure", "velocity", "panel", "wave_pressure"}) {
    INFO(style);
    CHECK(count_files(dir / "frames", style + "_0") == 5);
    CHECK(fs::is_regular_file(dir / "frames" / (style + "_00004.png")));
  }
  const RgbImage wave = read_png((dir / "frames" / "wave_pressure_00002.png").string());
  CHECK(wave.width == 320);
  CHECK(wave.count_pixels_unlike_corner() > 320 * 200 / 10);

  SECTION("a snapshot interval that is not a multiple of the output interval is refused") {
    const fs::path bad = scratch("snapshots_bad") / "run";
    const auto refused = run("run " + tiny + " --out " + bad.string() + " --set time.snapshot_interval_s=0.05");
    CHECK(refused.code == 2);
    CHECK(refused.output.find("time.snapshot_interval_s") != std::string::npos);
    CHECK(!fs::exists(bad / "probes"));
  }
}

TEST_CASE("flumelab figures draws figure 10 and the velocity lines at the figure times", "[frames][figures]") {
  const fs::path dir = scratch("figures") / "run";
  REQUIRE(run_tiny_case(dir).code == 0);
  const auto result = run("figures " + dir.string() + " --width 320 --height 200", "env -u DISPLAY");
  INFO(result.output);
  REQUIRE(result.code == 0);
  const fs::path figures = dir / "figures";

  // Figure 10: two rows (t = 0.2, 0.4 s) of pressure, wave pressure and velocity, gaps of 8 pixels.
  const RgbImage grid = read_png((figures / "figure10.png").string());
  CHECK(grid.width == 3 * 320 + 4 * 8);
  CHECK(grid.height == 2 * 200 + 3 * 8);
  for (const std::string name : {"figure10_pressure_t0.2s.png", "figure10_wave_pressure_t0.4s.png",
                                 "figure10_velocity_t0.4s.png"}) {
    INFO(name);
    const RgbImage panel = read_png((figures / name).string());
    CHECK(panel.width == 320);
    CHECK(panel.count_pixels_unlike_corner() > 320 * 200 / 10);
  }
  // Where the chamber's water stands at each figure time.
  CHECK(result.output.find("t = 0.4 s:  C (chamber.middle) eta = ") != std::string::npos);

  // Figures 11-12: the table holds the probe series' own values at those rows, exactly.
  const ProbeSeries velocity = read_run_probes(dir.string(), "velocity");  // run.h5, as figures reads it
  const ProbeSeries line = read_probe_csv((figures / "velocity_V_chamber.csv").string());
  REQUIRE(line.names == std::vector<std::string>{"z_m", "u_t0.2s_m_s", "w_t0.2s_m_s", "u_t0.4s_m_s", "w_t0.4s_m_s"});
  REQUIRE(line.columns[0].size() == 7);
  const std::vector<double>& time = velocity.columns[0];
  std::size_t row = 0;
  while (row < time.size() && std::abs(time[row] - 0.4) > 1e-9) ++row;
  REQUIRE(row < time.size());
  int nonzero = 0;
  for (std::size_t k = 0; k < 7; ++k) {
    const double z = line.columns[0][k];
    CHECK(z == Approx(0.24 * k / 6.0).margin(1e-12));
    std::ostringstream name;
    name << "V_chamber_z" << z;
    const std::vector<double>* u = nullptr;
    const std::vector<double>* w = nullptr;
    for (std::size_t c = 0; c < velocity.names.size(); ++c) {
      const std::string& n = velocity.names[c];
      if (n.rfind("V_chamber_z", 0) != 0) continue;
      const double column_z = std::stod(n.substr(11));
      if (std::abs(column_z - z) > 1e-9) continue;
      if (n.find("_u_m_s") != std::string::npos) u = &velocity.columns[c];
      if (n.find("_w_m_s") != std::string::npos) w = &velocity.columns[c];
    }
    REQUIRE(u);
    REQUIRE(w);
    CHECK(line.columns[3][k] == (*u)[row]);
    CHECK(line.columns[4][k] == (*w)[row]);
    if ((*u)[row] != 0.0) ++nonzero;
  }
  CHECK(nonzero >= 3);  // the water moves in the chamber
  const RgbImage chart = read_png((figures / "velocity_V_chamber.png").string());
  CHECK(chart.width > 2 * 600);
  CHECK(chart.count_pixels_unlike_corner() > 10000);

  SECTION("a time without a snapshot is refused, naming the nearest") {
    const auto refused = run("figures " + dir.string() + " --times 0.25", "env -u DISPLAY");
    CHECK(refused.code == 2);
    CHECK(refused.output.find("no snapshot at t = 0.25 s (nearest: 0.2 s)") != std::string::npos);
  }
  SECTION("a run without figure times is told where to set them") {
    const fs::path plain = scratch("figures_plain") / "run";
    REQUIRE(run("run " + tiny + " --out " + plain.string() + " --duration 0.1 --threads 1 --quiet").code == 0);
    const auto refused = run("figures " + plain.string());
    CHECK(refused.code == 2);
    CHECK(refused.output.find("picture.figure_times_s") != std::string::npos);
  }
  SECTION("a folder that is not a run") {
    const auto refused = run("figures " + scratch("figures_empty").string());
    CHECK(refused.code == 2);
    CHECK(refused.output.find("preset.toml not found") != std::string::npos);
  }
}
