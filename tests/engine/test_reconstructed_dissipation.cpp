// Tier 1: the Riemann U* dissipation with the pressure jump reconstructed along the CSPM pressure
// gradients (MUSCL-type, van Leer 1979) leaves every linear pressure field alone, and the momentum
// pass's pressure gradient that it uses is exact for a linear field.
#include "engine/sph/equation_of_state.hpp"
#include "engine/sph/simulation.hpp"
#include "engine/sph/sph_schemes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

using namespace flumelab;

namespace {

constexpr double rest_density = 1000.0;
constexpr double sound_speed = 20.0;

const RiemannScheme<LowDissipationRiemannSolver> scheme{
    LowDissipationRiemannSolver{rest_density * sound_speed, sound_speed, LowDissipationLimiter{0.0}, 0.2},
    ViscosityParameters{0.0, 0.0, 0.02, sound_speed}, HydrostaticReference{Vec(0.0, -9.81), rest_density, sound_speed}};

// U*'s part of d(rho_i)/dt: reconstructed along the gradients, or against the hydrostatic jump.
double density_rate(bool reconstructed, const PairGeometry& g, const PairParticle& i, const PairParticle& j) {
  return reconstructed ? scheme.continuity<true>(g, i, j).density_rate : scheme.continuity<false>(g, i, j).density_rate;
}

// A particle at rest at r in the pressure field p0 + G . r, carrying the gradient G.
PairParticle particle_in_field(const Vec& r, double p0, const Vec& gradient, double boundary) {
  const double p = p0 + gradient.dot(r);
  const double rho = rest_density * (1.0 + p / (rest_density * sound_speed * sound_speed));
  PairParticle q{};
  q.pressure = p;
  q.density = rho;
  q.inverse_density = 1.0 / rho;
  q.mass = rest_density * 1e-4;
  q.volume = q.mass / rho;
  q.pressure_ratio = p / (rho * rho);
  q.boundary = boundary;
  q.pressure_gradient_x = boundary > 0.0 ? 0.0 : gradient.x();
  q.pressure_gradient_z = boundary > 0.0 ? 0.0 : gradient.y();
  return q;
}

PairGeometry geometry(const Vec& r_i, const Vec& r_j) {
  const Vec r = r_i - r_j;
  const double d = r.norm();
  const Vec g = -3.0 * r;  // any gradient along the pair line
  return {r.x(), r.y(), d, -r.x() / d, -r.y() / d, g.x(), g.y(), g.x(), g.y()};
}

}  // namespace

TEST_CASE("Reconstructed U* dissipation leaves any linear pressure field alone", "[riemann]") {
  const Vec r_i(0.30, 0.21), r_j(0.313, 0.204);
  const double rho_g = rest_density * 9.81;
  const PairGeometry g = geometry(r_i, r_j);
  // The scale: a 50 Pa jump that no linear field carries is dissipated, the same with either reference.
  PairParticle noisy = particle_in_field(r_i, 2000.0, Vec(0.0, -rho_g), 0.0);
  noisy.pressure += 50.0;
  const PairParticle still_j = particle_in_field(r_j, 2000.0, Vec(0.0, -rho_g), 0.0);
  const double noise_rate = density_rate(true, g, noisy, still_j);
  REQUIRE(std::abs(noise_rate) > 0.0);
  // (to 1e-3: the hydrostatic reference weighs g with the pair's mean density, this field with rho0)
  REQUIRE(noise_rate == Approx(density_rate(false, g, noisy, still_j)).epsilon(1e-3));
  // Still water, and the pressure under a standing wave's crest: the fluid decelerates at -0.5 g, so
  // the vertical gradient is half the hydrostatic one, with a horizontal part besides.
  for (const Vec& gradient : {Vec(0.0, -rho_g), Vec(-1800.0, -0.5 * rho_g)}) {
    const bool still = gradient.x() == 0.0;
    for (double wall : {0.0, 1.0}) {
      const PairParticle i = particle_in_field(r_i, 2000.0, gradient, 0.0);
      const PairParticle j = particle_in_field(r_j, 2000.0, gradient, wall);
      const double reconstructed = density_rate(true, g, i, j) / noise_rate;
      const double hydrostatic = density_rate(false, g, i, j) / noise_rate;
      std::printf("linear pressure field (%s, %s neighbour): U* density rate %.2e (reconstructed), %.2e "
                  "(hydrostatic reference) of a 50 Pa jump's\n",
                  still ? "still water" : "accelerating", wall > 0.0 ? "wall" : "fluid", reconstructed, hydrostatic);
      REQUIRE(std::abs(reconstructed) < 1e-10);
      if (still)
        REQUIRE(std::abs(hydrostatic) < 1e-2);  // rho0 g against the mean density's jump
      else
        REQUIRE(std::abs(hydrostatic) > 0.5);  // the hydrostatic reference diffuses the wave's pressure
    }
  }
}

TEST_CASE("The momentum pass's pressure gradient is exact for a linear field", "[riemann]") {
  const double dp = 0.01;
  SolverSettings settings;
  settings.sph.dp_m = dp;
  settings.sph.riemann_reconstruction = RiemannReconstruction::linear;
  settings.reference_depth_m = 0.4;
  const TaitEquationOfState eos{settings.physics.rest_density_kg_m3, settings.sound_speed()};
  const Vec gradient(1500.0, -7000.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.15 * dp, 0.15 * dp);
  ParticleFields particles;
  for (int a = 0; a < 30; ++a)
    for (int b = 0; b < 30; ++b) {
      const Vec r((a + 0.5) * dp + jitter(rng), (b + 0.5) * dp + jitter(rng));
      const double p = 2500.0 + gradient.dot(r);
      particles.add(r, Vec::Zero(), eos.density(p), settings.physics.rest_density_kg_m3 * dp * dp,
                    ParticleKind::fluid, 0);
    }
  Simulation simulation(settings, particles, Vec(-0.1, -0.1), Vec(0.4, 0.4));
  simulation.refresh_derived_state();
  const ParticleFields& p = simulation.particles();
  double worst_interior = 0.0, worst_edge = 0.0;
  int interior = 0, edge = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec r = p.position[k];
    const double error = (p.pressure_gradient[k] - gradient).norm() / gradient.norm();
    const double margin = std::min({r.x(), r.y(), 0.3 - r.x(), 0.3 - r.y()});
    if (margin > 0.045) {
      worst_interior = std::max(worst_interior, error);
      ++interior;
    } else if (margin > 0.02 && !p.gradient_correction[k].isIdentity()) {
      // Inside the support's reach of the block's edge, where CSPM still applies.
      worst_edge = std::max(worst_edge, error);
      ++edge;
    }
  }
  std::printf("momentum-pass pressure gradient of a linear field: worst error %.2e in the interior (%d particles), "
              "%.2e near the edge (%d)\n",
              worst_interior, interior, worst_edge, edge);
  REQUIRE(interior > 300);
  REQUIRE(edge > 100);
  REQUIRE(worst_interior < 1e-9);
  REQUIRE(worst_edge < 1e-9);
}
