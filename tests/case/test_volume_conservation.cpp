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
// first layers), 0.2 m clear of the paddle and the caisson, averaged over the last wave period of
// `duration` seconds of waves (eight instants). The band is fixed, not material: the waves move
// water across its top, so one instant's count swings with the wave's phase (stop 46, dp = 0.02 m,
// default method: 1.0146 / 1.0073 / 1.0104 / 1.0031 / 1.0021 at 5 / 10 / 15 / 20 / 25 s; without
// shifting 1.0010 at 20 s and 1.0104 at 25 s), as much as the tolerance below.
double number_density_after(KernelCorrection kernel_correction, double duration,
                            ParticleShifting shifting = SphSettings{}.shifting) {
  CaseConfig config = load_preset(preset_directory() + "/validation-standing-wave.toml");
  config.sph.dp_m = 0.02;
  config.sph.kernel_correction = kernel_correction;
  config.sph.shifting = shifting;
  config.tank.length_m = 2.45;  // the caisson face 2 m from the paddle
  config.probes.clear();
  FlumeCase flume(config);
  Simulation& simulation = flume.simulation();
  const double x0 = 0.2, x1 = 2.0 - 0.2, z0 = 0.04, z1 = 0.28, dp = config.sph.dp_m;
  const double period = config.wavemaker.period_s;
  constexpr int instants = 8;
  double sum = 0.0;
  for (int k = 1; k <= instants; ++k) {
    const double at = duration - period + k * period / instants;
    while (simulation.time() < at - 1e-12) simulation.step(at);
    const ParticleFields& p = simulation.particles();
    std::size_t count = 0;
    for (std::size_t n = 0; n < p.size(); ++n) {
      if (!is_fluid(p.kind[n])) continue;
      const Vec& r = p.position[n];
      if (r.x() >= x0 && r.x() < x1 && r.y() >= z0 && r.y() < z1) ++count;
    }
    sum += count * dp * dp / ((x1 - x0) * (z1 - z0));
  }
  return sum / instants;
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
  // Measured: 1.0057 with the default (stop 46; at the single instant t = 25 s it read 0.9979 before
  // shifting was the default, 1.0021 with it).
  CHECK(momentum_only == Approx(1.0).margin(0.01));
}

TEST_CASE("With CSPM in the continuity equation too the same waves compact the particles", "[volume][waves][long]") {
  // [long] (135 s, not in CI): the counter-example that shows the test above can fail. Without
  // particle shifting, the method it was found with: with the default shifting the same run compacts
  // too (1.0365 at 15 s) and then stops at 15.56 s, a particle next to the paddle at 0.795 rho0
  // (stop 46).
  const double both = number_density_after(KernelCorrection::both, wave_duration_s, ParticleShifting::none);
  std::printf("number density below the troughs after %.0f s of waves, / (1/dp^2): CSPM in momentum and continuity "
              "%.4f\n",
              wave_duration_s, both);
  // Measured: 1.0839 (stop 46; the default method 1.0057, the test above).
  CHECK(both > 1.015);
}
