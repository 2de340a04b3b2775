// Energy budget of the fluid: kinetic, potential and internal (Tait state function, and the
// time integral of the paper's eq. 10), artificial-viscosity dissipation and moving-wall work.
#pragma once
#include "engine/sph/equation_of_state.hpp"
#include "engine/sph/types.hpp"

namespace flumelab {

struct EnergyBudget {
  Real kinetic = 0.0;             // J/m, sum 1/2 m v^2
  Real potential = 0.0;           // J/m, sum m g z
  Real internal = 0.0;            // J/m, sum m e(rho), e from the Tait equation of state
  Real internal_eq10 = 0.0;       // J/m, time integral of sum m de/dt (paper eq. 10)
  Real viscous_dissipation = 0.0; // J/m, time integral of -sum m v . a_visc (>= 0)
  Real wall_work = 0.0;           // J/m, work done on the fluid by boundary particles
  // What the steps' two jumps outside the rates changed in kinetic + potential + internal (sums
  // over the run, J/m): the density filter's new densities, and particle shifting's moves with the
  // fields carried along them.
  Real filter_change = 0.0;
  Real shifting_change = 0.0;
  // kinetic + potential + internal - wall_work: constant for an ideal scheme without viscosity.
  Real mechanical_total() const { return kinetic + potential + internal - wall_work; }
  // The same less the filter's and the shifting's jumps: what the pair terms' rates changed.
  Real rates_total() const { return mechanical_total() - filter_change - shifting_change; }
};

// One fluid particle's share of the budget (J/m): kinetic 1/2 m v^2, potential -m g . r (g points
// down, so m g z), internal m e(rho).
inline Real particle_kinetic_energy(Real mass, const Vec& velocity) { return 0.5 * mass * velocity.squaredNorm(); }
inline Real particle_potential_energy(Real mass, const Vec& gravity, const Vec& position) {
  return -mass * gravity.dot(position);
}
inline Real particle_internal_energy(Real mass, const TaitEquationOfState& eos, Real density) {
  return mass * eos.specific_internal_energy(density);
}

// Where the fluid's mechanical energy goes at one instant (W per metre width), from the state of
// the last continuity pass. The pressure force's power sum m_i v_i . a_i and the compression rate
// sum m_i (p_i / rho_i^2) drho_i/dt change kinetic + potential (with gravity's power) and internal
// energy. With the plain kernel gradient in both and the particles' own pressures and velocities
// (P* and U* without dissipation) the fluid pairs' two parts cancel exactly; everything else is
// named here:
struct EnergyExchange {
  Real pressure_power = 0.0;            // sum m_i v_i . a_pressure, the scheme's pair force (CSPM where on)
  Real plain_fluid_pressure_power = 0.0;  // the same from fluid neighbours with the plain gradient
  Real plain_fluid_compression = 0.0;   // sum m_i (p_i / rho_i^2) rho_i sum_fluid V_j (v_i - v_j) . grad W
  Real plain_wall_pressure_power = 0.0; // the plain pressure force from boundary neighbours
  Real plain_wall_compression = 0.0;    // the plain compression from boundary neighbours (their presented velocity)
  Real compression = 0.0;               // sum m_i (p_i / rho_i^2) drho_i/dt of the continuity pass

  // What the kernel correction adds: the scheme's pressure power less the plain one.
  Real kernel_correction() const { return pressure_power - plain_fluid_pressure_power - plain_wall_pressure_power; }
  // What the walls exchange (static walls: zero in the continuum, not in the discrete sums).
  Real walls() const { return plain_wall_pressure_power + plain_wall_compression; }
  // What the continuity equation's dissipation (U*'s pressure jump, delta-SPH's diffusion) removes.
  Real density_dissipation() const { return compression - plain_fluid_compression - plain_wall_compression; }
  // The rate of change of the mechanical energy (between density filters and shifts).
  Real total() const { return pressure_power + compression; }
};

}  // namespace flumelab
