// The time loop controlled from another thread: pause holds it between steps, a single step
// advances exactly one, stop ends it with on_interrupt (that a stopped run resumes to the same bits
// is tested through the executable, tests/app/test_checkpoint_resume.cpp).
#include "engine/sph/run_control.hpp"
#include "engine/sph/runner.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace flumelab;

namespace {

// Still water in a small box (bed and side walls three layers thick): it takes steps and stays put.
Simulation small_tank() {
  const Real dp = 0.02, rho0 = 1000.0, mass = rho0 * dp * dp;
  ParticleFields p;
  for (int column = -3; column < 23; ++column)
    for (int row = -3; row < 14; ++row) {
      const bool wall = column < 0 || column >= 20 || row < 0;
      if (!wall && row >= 10) continue;
      const Vec r((column + 0.5) * dp, (row + 0.5) * dp);
      if (wall) {
        const Vec normal = row < 0 && column >= 0 && column < 20 ? Vec(0.0, 1.0) : Vec(column < 0 ? 1.0 : -1.0, 0.0);
        p.add(r, Vec::Zero(), rho0, mass, ParticleKind::wall, 0, normal);
      } else {
        p.add(r, Vec::Zero(), rho0, mass, ParticleKind::fluid, 0);
      }
    }
  SolverSettings settings;
  settings.sph.dp_m = dp;
  settings.reference_depth_m = 0.2;
  return Simulation(settings, p, Vec(-0.2, -0.2), Vec(0.6, 0.6));
}

struct Interrupts : RunObserver {
  int interrupts = 0, finishes = 0, last_output = -1;
  void on_interrupt(const Simulation&, int output) override {
    ++interrupts;
    last_output = output;
  }
  void on_finish(const Simulation&) override { ++finishes; }
};

}  // namespace

TEST_CASE("Pause then single-step then resume and stop the time loop from another thread", "[run-control]") {
  Simulation simulation = small_tank();
  RunControl control;
  control.pause();
  Runner runner(simulation, 10.0, 0.01);
  runner.set_control(&control);
  Interrupts seen;
  runner.add_observer(seen);
  RunSummary summary;
  std::string failure;
  std::thread loop([&] {
    try {
      summary = runner.run();
    } catch (const std::exception& e) {
      failure = e.what();
    }
  });
  auto wait = [] { std::this_thread::sleep_for(std::chrono::milliseconds(150)); };
  wait();
  CHECK(simulation.step_count() == 0);  // paused before the first step
  CHECK(control.holding());
  control.step_once();
  wait();
  CHECK(simulation.step_count() == 1);
  control.step_once();
  control.step_once();
  wait();
  CHECK(simulation.step_count() == 3);
  control.resume();
  wait();
  const long long running = simulation.step_count();
  CHECK(running > 3);
  control.pause();
  wait();
  REQUIRE(control.holding());  // the step under way when the pause came has ended
  const long long held = simulation.step_count();
  wait();
  CHECK(simulation.step_count() == held);  // no step while paused
  CHECK(control.holding());
  control.request_stop();                  // a stop also ends a paused run
  loop.join();
  INFO(failure);
  REQUIRE(failure.empty());
  CHECK(summary.interrupted);
  CHECK(seen.interrupts == 1);
  CHECK(seen.finishes == 0);
  CHECK(simulation.time() < 10.0);
  std::printf("run control: 3 single steps, %lld steps running, held at %lld while paused, stopped at t = %.4f s\n",
              running, held, simulation.time());
}
