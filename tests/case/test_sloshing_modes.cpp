// Tier 2, exact values against linear theory: the initial sloshing field of any mode n
// (water.sloshing_mode, k = n pi / L) and the second mode's period and shape in a closed tank,
// against omega^2 = g k tanh(k d) and the mode's cos(k x) surface.
#include "app/case/flume_case.hpp"
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"
#include "engine/analysis/record_statistics.hpp"
#include "engine/sph/field_sampling.hpp"
#include "engine/sph/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace flumelab;

TEST_CASE("The second sloshing mode: its start field, period and shape against linear theory", "[sloshing]") {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");  // 1.0 m x 0.4 m of water
  config.sph.dp_m = 0.02;
  const double u0 = 0.1, L = config.tank.length_m, d = config.water.depth_m, g = config.physics.gravity_m_s2;
  config.water.sloshing_velocity_m_s = u0;
  config.water.sloshing_mode = 2.0;
  REQUIRE(validate_config(config).empty());
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();

  // The particles start with u = -U sin(kx) cosh(kz)/cosh(kd), w = U cos(kx) sinh(kz)/cosh(kd).
  const double k = 2.0 * M_PI / L;
  double worst = 0.0;
  const ParticleFields& p = simulation.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double x = p.position[i].x(), z = p.position[i].y();
    const Vec exact(-u0 * std::sin(k * x) * std::cosh(k * z) / std::cosh(k * d), u0 * std::cos(k * x) * std::sinh(k * z) / std::cosh(k * d));
    worst = std::max(worst, (p.velocity[i] - exact).norm());
  }
  REQUIRE(worst < 1e-12);

  // Four periods; gauges at the wall (antinode), the quarter point (node) and the centre (antinode).
  const double period = 2.0 * M_PI / std::sqrt(g * k * std::tanh(k * d));
  const SurfaceScan scan = surface_scan(config);
  const double wall = L - 0.04, node = 0.25 * L, centre = 0.5 * L;
  std::vector<double> time, at_wall, at_node, at_centre;
  for (double t = 0.0; t < 4.0 * period + 1e-9; t += 0.01) {
    while (simulation.time() < t - 1e-12) simulation.step(t);
    time.push_back(simulation.time());
    at_wall.push_back(surface_elevation(simulation, wall, scan) - d);
    at_node.push_back(surface_elevation(simulation, node, scan) - d);
    at_centre.push_back(surface_elevation(simulation, centre, scan) - d);
  }
  double mean = 0.0;
  for (double v : at_wall) mean += v / at_wall.size();
  const auto crossings = up_crossings(time, at_wall, mean);
  REQUIRE(crossings.size() >= 4);
  const double measured = (crossings.back().time - crossings.front().time) / (crossings.size() - 1);
  auto range = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end()); };
  // Correlation of the two records about their means (the gauges read the surface a fraction of
  // dp off the still-water level at rest, the same at both).
  double centre_mean = 0.0;
  for (double v : at_centre) centre_mean += v / at_centre.size();
  double product = 0.0, wall_square = 0.0, centre_square = 0.0;
  for (std::size_t s = 0; s < time.size(); ++s) {
    product += (at_wall[s] - mean) * (at_centre[s] - centre_mean);
    wall_square += (at_wall[s] - mean) * (at_wall[s] - mean);
    centre_square += (at_centre[s] - centre_mean) * (at_centre[s] - centre_mean);
  }
  const double correlation = product / std::sqrt(wall_square * centre_square);
  std::printf("sloshing mode 2 (k = %.4f rad/m, dp = 0.02 m, U = %.2f m/s): period %.4f s, linear theory %.4f s "
              "(%+.2f %%); wall range %.4f m, node/wall range %.3f, wall-centre correlation %.3f\n",
              k, u0, measured, period, 100.0 * (measured / period - 1.0), range(at_wall), range(at_node) / range(at_wall),
              correlation);
  // Linear theory at k A = 0.07: the nonlinear shift of the period is below 0.1 %; the rest is the
  // SPH's own dispersion at L/dp = 50 (the first mode's 2.2 test allows 1.5 % at the same dp).
  CHECK(measured == Approx(period).epsilon(0.02));
  CHECK(range(at_node) < 0.25 * range(at_wall));  // the mode's node
  CHECK(correlation < -0.9);                      // wall and centre swing in opposite phase
}

TEST_CASE("A sloshing mode that is not a whole number is refused", "[sloshing][presets]") {
  CaseConfig config = load_preset(preset_directory() + "/hydrostatic.toml");
  config.water.sloshing_mode = 1.5;
  const auto problems = validate_config(config);
  for (const auto& problem : problems) std::printf("%s: %s\n", problem.key.c_str(), problem.message.c_str());
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0].key == "water.sloshing_mode");
  REQUIRE(problems[0].message.find("whole number") != std::string::npos);
}
