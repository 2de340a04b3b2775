// Builds the particles of a case from its config: a tank (bed and two side walls of boundary
// particles) holding a water column at rest in hydrostatic equilibrium.
#pragma once
#include "engine/particle_fields.hpp"
#include "engine/simulation_config.hpp"

namespace flumelab {

struct CaseParticles {
  ParticleFields particles;
  Vec domain_min;   // every particle must stay inside [domain_min, domain_max]
  Vec domain_max;
};

// Number of boundary layers that fills the kernel support (2h), or the preset's choice.
int boundary_layer_count(const SimulationConfig& config);

// Fluid in rows of dp columns, mass rho0 dp^2: row iz carries the weight of the rows above, p = rho0 g
// (d - (iz + 1/2) dp), its density follows from the inverse Tait EOS and its height from mass
// conservation (dz = dp rho0 / rho), so the column starts in equilibrium; optional first-mode sloshing
// velocity u = -U sin(kx) cosh(kz)/cosh(kd), w = U cos(kx) sinh(kz)/cosh(kd), k = pi/length.
// With wavemaker.type = "piston" the left wall is body 1 (moving wall particles) and the bed
// reaches under the paddle's largest excursion; with structure.type = "solid-caisson" the
// water ends at the caisson face and the caisson is filled with boundary layers on its faces.
CaseParticles build_tank_case(const SimulationConfig& config);

// The pressure of that still water at height z above the bed (Pa): the weight of the water above z in
// the weakly compressible column (dp/dz = -rho(p) g with the Tait EOS, p = rho0 g d at the bed), 0 at
// and above its surface. The column is g d^2 / (2 c0^2) shorter than water.depth_m (2 mm at d = 0.4 m,
// c0 = 10 sqrt(g d)), so at mid-depth this is rho0 g (d - z) less 15 Pa: what a wall probe there
// reads before the waves arrive, and the zero of its wave pressure.
double still_water_pressure(const SimulationConfig& config, double z);

class Simulation;
// Attaches the case's prescribed motions (the piston wavemaker with its absorption gauge).
void attach_case_motions(Simulation& simulation);

// Largest paddle excursion |X| the geometry must allow for (0 without a wavemaker).
double wavemaker_excursion(const SimulationConfig& config);

}  // namespace flumelab
