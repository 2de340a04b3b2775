// Tier 3 invariant: regular waves in a closed flume keep the water's area. Below the wave troughs
// the particles' number density stays that of the initial lattice (1 / dp^2), so the still-water
// level holds. With the CSPM-corrected kernel gradient in the continuity equation as well
// (kernel_correction = "cspm") it does not: the corrected divergence does not see the arrangement
// compact, the density and pressure stay put while the particles pack closer, and the level falls.
#include "app/case/preset_file.hpp"
#include "app/validation/validation_cases.hpp"
#include "app/case/flume_case.hpp"
#include "engine/sph/simulation.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace flumelab;

namespace {

// Fluid particles per dp^2 in the band 0.04 m <= z <= 0.28 m (below the troughs, above the bed's
// first layers), 0.2 m clear of the paddle and the caisson, after `duration` seconds of waves.
double number_density_after(KernelCorrection kernel_correction, double duration) {
  CaseConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml");
  config.sph.dp_m = 0.02;
  config.sph.kernel_correction = kernel_correction;
  config.tank.length_m = 2.45;  // the caisson face 2 m from the paddle
  config.probes.clear();
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  while (simulation.time() < duration - 1e-12) simulation.step(duration);
  const ParticleFields& p = simulation.particles();
  const double x0 = 0.2, x1 = 2.0 - 0.2, z0 = 0.04, z1 = 0.28, dp = config.sph.dp_m;
  std::size_t count = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!is_fluid(p.kind[k])) continue;
    const Vec& r = p.position[k];
    if (r.x() >= x0 && r.x() < x1 && r.y() >= z0 && r.y() < z1) ++count;
  }
  return count * dp * dp / ((x1 - x0) * (z1 - z0));
}

}  // namespace

// About 31 periods of the section 2.2 waves.
constexpr double wave_duration_s = 25.0;

TEST_CASE("Waves in a closed flume keep the water's area (no compaction of the particles)", "[volume][waves][slow]") {
  const double momentum_only = number_density_after(KernelCorrection::momentum, wave_duration_s);
  std::printf("number density below the troughs after %.0f s of waves, / (1/dp^2): CSPM in momentum only %.4f\n",
              wave_duration_s, momentum_only);
  // Initially exactly 1 (a square lattice, up to the band's edges). A 1 % change lowers a 0.4 m
  // water column by 4 mm, 5 % of the wave height.
  // Measured: 0.9979 with the default (no correction at all: 1.0000).
  CHECK(momentum_only == Approx(1.0).margin(0.01));
}

TEST_CASE("With CSPM in the continuity equation too the same waves compact the particles", "[volume][waves][long]") {
  // [long] (135 s, not in CI): the counter-example that shows the test above can fail.
  const double both = number_density_after(KernelCorrection::both, wave_duration_s);
  std::printf("number density below the troughs after %.0f s of waves, / (1/dp^2): CSPM in momentum and continuity "
              "%.4f\n",
              wave_duration_s, both);
  // Measured: 1.0323.
  CHECK(both > 1.015);
}
