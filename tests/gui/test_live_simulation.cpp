// The GUI's worker-thread run (LiveSimulation) and its running K_r: the same bits as `flumelab
// run`, with or without pauses and single steps; the separation of series held in memory.
#include "app/case/case_runner.hpp"
#include "app/case/flume_layout.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/probe_series.hpp"
#include "app/case/probe_tables.hpp"
#include "app/case/reflection_report.hpp"
#include "app/case/run_file.hpp"
#include "app/gui/live_simulation.hpp"
#include "app/command_line_helpers.hpp"

#include "engine/waves/linear_wave_theory.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <thread>

using namespace flumelab;

namespace {

// Waits (at most `seconds`) until `done()`.
template <class Condition>
bool wait_until(Condition done, double seconds = 120.0) {
  const auto start = std::chrono::steady_clock::now();
  while (!done()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

CaseConfig tiny_config(double duration) {
  CaseConfig config = load_preset(testing::tiny_preset);
  config.time.duration_s = duration;
  return config;
}

}  // namespace

TEST_CASE("A live run records the probe series of flumelab run to the bit, with pauses and single steps", "[gui]") {
  const double duration = 0.3;
  const auto dir = testing::scratch("live_reference");
  const auto cli = testing::run("run " + testing::tiny_preset + " --out " + (dir / "run").string() +
                                " --duration 0.3 --threads 1 --quiet --no-vtu");
  REQUIRE(cli.code == 0);
  const ProbeSeries reference = read_run_probes((dir / "run").string(), "wave_gauges");

  LiveSimulation live(tiny_config(duration), 1, /*start_paused=*/true);
  // Paused once the worker holds before its first step (the phase is "running" until then).
  REQUIRE(wait_until([&] { return live.status().phase == LivePhase::paused; }));
  CHECK(live.status().steps == 0);
  std::uint64_t generation = 0;
  REQUIRE(live.snapshot(&generation) != nullptr);  // the state at t = 0
  for (int k = 1; k <= 5; ++k) {
    const std::uint64_t before = generation;
    live.step_once();
    REQUIRE(wait_until([&] { return live.status().steps == k; }));
    REQUIRE(wait_until([&] {
      live.snapshot(&generation);
      return generation > before;
    }));
    const auto snapshot = live.snapshot();
    CHECK(snapshot->time == Approx(live.status().time));
  }
  REQUIRE(wait_until([&] { return live.status().phase == LivePhase::paused; }));
  CHECK(live.status().steps == 5);
  const auto paused_snapshot = live.snapshot();
  CHECK(paused_snapshot->size() == live.status().particles);
  live.resume();
  live.wait();
  const LiveStatus status = live.status();
  CHECK(status.phase == LivePhase::finished);
  CHECK(status.time == Approx(duration));

  const ProbeSeries series = live.probe_series("wave_gauges");
  REQUIRE(series.names == reference.names);
  REQUIRE(series.columns.size() == reference.columns.size());
  std::size_t different = 0;
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    REQUIRE(series.columns[c].size() == reference.columns[c].size());
    for (std::size_t i = 0; i < series.columns[c].size(); ++i) different += series.columns[c][i] != reference.columns[c][i];
  }
  INFO(series.columns[0].size() << " rows of " << series.names.size() - 1 << " gauges");
  CHECK(different == 0);
  const auto kinds = live.probe_kinds();
  CHECK(std::find(kinds.begin(), kinds.end(), "wavemaker") != kinds.end());
}

TEST_CASE("A live run stops between two steps when asked, and a bad config fails with the preset's message", "[gui]") {
  {
    LiveSimulation live(tiny_config(10.0), 1);
    REQUIRE(wait_until([&] { return live.status().steps >= 20; }));
    live.stop();
    live.wait();
    const LiveStatus status = live.status();
    CHECK(status.phase == LivePhase::stopped);
    CHECK(status.time < 10.0);
    CHECK(status.steps_per_second > 0.0);
  }
  CaseConfig bad = tiny_config(1.0);
  bad.structure.width_m = 5.0;  // longer than the flume
  LiveSimulation live(bad, 1);
  live.wait();
  const LiveStatus status = live.status();
  CHECK(status.phase == LivePhase::failed);
  INFO(status.message);
  CHECK(status.message.find("the GUI's parameters") != std::string::npos);
  CHECK(status.message.find("structure.width_m") != std::string::npos);
}

TEST_CASE("The running K_r separates series in memory: an incident and a reflected wave of known heights", "[gui]") {
  // eta = a_I cos(k x - w t) + a_R cos(k x + w t + phi) at the preset's two gauges, sampled every
  // 0.02 s: Goda & Suzuki on a window of whole periods recovers the heights exactly (to rounding).
  const CaseConfig config = tiny_config(2.4);
  const LinearWave wave = make_linear_wave(config.wavemaker.period_s, config.wavemaker.height_m,
                                           config.water.depth_m, config.physics.gravity_m_s2);
  const FlumeLayout layout = flume_layout(config);
  const double a_incident = 0.015, a_reflected = 0.006, phi = 0.7;
  ProbeSeries series;
  series.names = {"time_s", "A1_eta_m", "A2_eta_m"};
  series.columns.resize(3);
  std::vector<double> x;
  for (const std::string name : {"A1", "A2"})
    for (const ProbeSpec& probe : config.probes)
      if (probe.name == name) {
        std::string problem;
        x.push_back(probe_x(probe, layout, &problem));
      }
  REQUIRE(x.size() == 2);
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.02 * i;
    series.columns[0].push_back(t);
    for (int g = 0; g < 2; ++g)
      series.columns[g + 1].push_back(a_incident * std::cos(wave.wavenumber * x[g] - wave.angular_frequency * t) +
                                      a_reflected * std::cos(wave.wavenumber * x[g] + wave.angular_frequency * t + phi));
  }
  const ReflectionReport report = separate_gauge_series(series, config, {"A1", "A2"}, 0.8, 0.0, "synthetic gauges");
  REQUIRE(report.has_two_gauge);
  INFO("H_I = " << report.two_gauge.incident_height << " m, H_R = " << report.two_gauge.reflected_height
                << " m, K_r = " << report.two_gauge.reflection_coefficient << " (exact 0.4)");
  CHECK(report.two_gauge.incident_height == Approx(2 * a_incident).epsilon(1e-9));
  CHECK(report.two_gauge.reflected_height == Approx(2 * a_reflected).epsilon(1e-9));
  CHECK(report.two_gauge.reflection_coefficient == Approx(0.4).epsilon(1e-9));
  CHECK_THROWS_WITH(separate_gauge_series(series, config, {"A1", "B7"}, 0.8, 0.0, "synthetic gauges"),
                    Catch::Contains("gauge 'B7' is not in synthetic gauges"));
}

TEST_CASE("A live run opened from a run's checkpoint continues it to the bits of the uninterrupted run", "[gui]") {
  const auto dir = testing::scratch("live_resume");
  const std::string whole = (dir / "whole").string(), part = (dir / "part").string();
  REQUIRE(testing::run("run " + testing::tiny_preset + " --out " + whole + " --duration 0.3 --threads 1 --quiet --no-vtu")
              .code == 0);
  REQUIRE(testing::run("run " + testing::tiny_preset + " --out " + part + " --duration 0.16 --threads 1 --quiet --no-vtu")
              .code == 0);
  const std::string status_before = testing::read(dir / "part" / "status.json");
  LiveSimulation live(resume_config(part, 0.3), part, 1);
  live.wait();
  REQUIRE(live.status().phase == LivePhase::finished);
  const ProbeSeries reference = read_run_probes(whole, "wave_gauges");
  const ProbeSeries series = live.probe_series("wave_gauges");
  REQUIRE(series.names == reference.names);
  std::size_t different = 0;
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    REQUIRE(series.columns[c].size() == reference.columns[c].size());
    for (std::size_t i = 0; i < series.columns[c].size(); ++i) different += series.columns[c][i] != reference.columns[c][i];
  }
  INFO(series.columns[0].size() << " rows, the first " << 1 + std::lround(0.16 / 0.02) << " from the run's own series");
  CHECK(different == 0);
  CHECK(testing::read(dir / "part" / "status.json") == status_before);  // the run directory is only read
}
