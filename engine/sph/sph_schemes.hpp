// The two particle-interaction schemes as policy types: the paper's Riemann SPH (Zhang, Hu &
// Adams 2017 solver inside eqs. 2 and 7) and classic delta-SPH (Molteni & Colagrossi 2009).
// Each turns one pair into its contributions to the rates of particle i: small pure functions of
// scalars, so the pair loops (fluid_passes.hpp) vectorise over a particle's neighbours.
#pragma once
#include "engine/sph/sph_pair_terms.hpp"

#include <algorithm>

namespace flumelab {

// The state one particle brings to a pair. For boundary particles the velocity is the velocity
// they present to the fluid (prescribed, or mirrored for no-slip walls).
struct PairParticle {
  Real vx, vz;             // presented velocity (m/s)
  Real pressure;           // Pa
  Real density;            // kg/m^3
  Real inverse_density;    // 1 / rho
  Real mass;               // kg
  Real volume;             // m / rho
  Real pressure_ratio;     // p / rho^2
  Real boundary;           // 1 for a boundary particle, 0 for fluid
  Real pressure_gradient_x, pressure_gradient_z;  // Pa/m, of the last momentum pass (0 for boundary particles)
};

// Geometry of a pair: r_ij = r_i - r_j, e_ij = -r_ij / |r_ij|, and grad_i W_ij (CSPM-corrected
// where the correction is on; `raw` the uncorrected gradient).
struct PairGeometry {
  Real rx, rz, distance;
  Real ex, ez;
  Real gx, gz;
  Real raw_gx, raw_gz;
};

// One pair's part of dv_i/dt, split into the pressure (eq. 7) and viscous (eq. 8) terms.
struct MomentumTerm {
  Real pressure_x, pressure_z;
  Real viscous_x, viscous_z;
};

// One pair's part of d(rho_i)/dt (eq. 2) and of the specific internal-energy rate (eq. 10).
struct ContinuityTerm {
  Real density_rate;
  Real internal_energy_rate;
};

// The hydrostatic state that the dissipation terms must leave at rest: dp = -rho g dz, so the
// pressure jump of a pair at rest is rho_ij g . r_ij and its density jump that over c(rho_ij)^2
// (Tait: c^2 = c0^2 (rho/rho0)^(gamma-1)).
// A disabled reference has zero gravity, so both jumps vanish without a branch in the pair loops.
struct HydrostaticReference {
  Vec gravity = Vec::Zero();
  Real rest_density = 1000.0;
  Real sound_speed = 1.0;
  Real pressure_jump(Real rx, Real rz, Real mean_density) const {
    return mean_density * (gravity.x() * rx + gravity.y() * rz);
  }
  Real density_jump(Real rx, Real rz, Real mean_density) const {
    const Real ratio = mean_density / rest_density;
    const Real r2 = ratio * ratio;
    const Real c2 = sound_speed * sound_speed * r2 * r2 * r2;  // gamma = 7
    return -mean_density * (gravity.x() * rx + gravity.y() * rz) / c2;
  }
};

struct ViscosityParameters {
  Real alpha = 0.01;
  Real beta = 0.0;
  Real h = 0.0;
  Real sound_speed = 0.0;
};

// Eq. 8: -m_j Pi_ij grad (zero for separating pairs or with alpha = beta = 0).
inline void add_viscosity(const ViscosityParameters& nu, const PairGeometry& g, const PairParticle& i,
                          const PairParticle& j, MomentumTerm& term) {
  const Real pi_ij = monaghan_viscosity(i.vx - j.vx, i.vz - j.vz, g.rx, g.rz, g.distance, nu.h, nu.sound_speed,
                                        0.5 * (i.density + j.density), nu.alpha, nu.beta);
  term.viscous_x = -j.mass * pi_ij * g.gx;
  term.viscous_z = -j.mass * pi_ij * g.gz;
}

template <class Solver>
struct RiemannScheme {
  Solver solver;
  ViscosityParameters viscosity;
  HydrostaticReference hydrostatic;

  // Paper eq. 7 with P*, plus eq. 8 (P* does not depend on the hydrostatic reference).
  MomentumTerm momentum(const PairGeometry& g, const PairParticle& i, const PairParticle& j) const {
    const InterfaceState star = solver.solve(RiemannSide{i.vx * g.ex + i.vz * g.ez, i.pressure},
                                             RiemannSide{j.vx * g.ex + j.vz * g.ez, j.pressure}, 0.0);
    const Real factor = riemann_pressure_factor(j.mass, i.inverse_density, j.inverse_density, star.pressure);
    MomentumTerm term{factor * g.gx, factor * g.gz, 0.0, 0.0};
    add_viscosity(viscosity, g, i, j, term);
    return term;
  }

  // Paper eq. 2 with U*, and eq. 10. Reconstructed: U*'s pressure jump is taken relative to the
  // linear field of the pair's pressure gradients (reconstructed_pressure_jump; a wall particle
  // stands in with the fluid particle's gradient), otherwise relative to the hydrostatic jump.
  template <bool Reconstructed = false>
  ContinuityTerm continuity(const PairGeometry& g, const PairParticle& i, const PairParticle& j) const {
    const Real u_i = i.vx * g.ex + i.vz * g.ez, u_j = j.vx * g.ex + j.vz * g.ez;
    Real equilibrium;
    if constexpr (Reconstructed) {
      const Real gradient_j_x = j.pressure_gradient_x + j.boundary * (i.pressure_gradient_x - j.pressure_gradient_x);
      const Real gradient_j_z = j.pressure_gradient_z + j.boundary * (i.pressure_gradient_z - j.pressure_gradient_z);
      equilibrium = reconstructed_pressure_jump(i.pressure_gradient_x, i.pressure_gradient_z, gradient_j_x,
                                                gradient_j_z, g.rx, g.rz);
    } else {
      equilibrium = hydrostatic.pressure_jump(g.rx, g.rz, 0.5 * (i.density + j.density));
    }
    const InterfaceState star = solver.solve(RiemannSide{u_i, i.pressure}, RiemannSide{u_j, j.pressure}, equilibrium);
    const PlaneVelocity v_star = interface_velocity(i.vx, i.vz, j.vx, j.vz, g.ex, g.ez, star.velocity);
    return {riemann_continuity_term(i.density, j.volume, i.vx - v_star.x, i.vz - v_star.z, g.gx, g.gz),
            internal_energy_rate_term(j.mass, i.pressure_ratio, j.pressure_ratio, i.vx - j.vx, i.vz - j.vz, g.gx,
                                      g.gz)};
  }
};

struct DeltaSphScheme {
  Real delta = 0.1;
  Real h = 0.0;
  Real sound_speed = 0.0;
  ViscosityParameters viscosity;
  HydrostaticReference hydrostatic;

  MomentumTerm momentum(const PairGeometry& g, const PairParticle& i, const PairParticle& j) const {
    const Real factor = symmetric_pressure_factor(j.mass, i.pressure_ratio, j.pressure_ratio);
    MomentumTerm term{factor * g.gx, factor * g.gz, 0.0, 0.0};
    add_viscosity(viscosity, g, i, j, term);
    return term;
  }

  // (The reconstruction of the Riemann scheme's dissipation has no counterpart here.)
  template <bool Reconstructed = false>
  ContinuityTerm continuity(const PairGeometry& g, const PairParticle& i, const PairParticle& j) const {
    const Real vx = i.vx - j.vx, vz = i.vz - j.vz;
    const Real rest_jump = hydrostatic.density_jump(g.rx, g.rz, 0.5 * (i.density + j.density));
    // Density diffusion between fluid particles only (walls carry extrapolated densities).
    const Real diffusion = (1.0 - j.boundary) * molteni_colagrossi_diffusion(delta, h, sound_speed, i.density,
                                                                             j.density, rest_jump, g.rx, g.rz,
                                                                             j.volume, g.gx, g.gz);
    return {divergence_continuity_term(i.density, j.volume, vx, vz, g.gx, g.gz) + diffusion,
            internal_energy_rate_term(j.mass, i.pressure_ratio, j.pressure_ratio, vx, vz, g.gx, g.gz)};
  }
};

}  // namespace flumelab
