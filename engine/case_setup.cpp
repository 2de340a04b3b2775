// Particle set-up of a tank with a water column (hydrostatic initial state).
#include "engine/case_setup.hpp"

#include "engine/equation_of_state.hpp"
#include "engine/piston_wavemaker.hpp"
#include "engine/probes.hpp"
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace flumelab {

namespace {

PistonSettings piston_settings(const SimulationConfig& c) {
  PistonSettings s;
  s.wave = make_linear_wave(c.wavemaker.period_s, c.wavemaker.height_m, c.water.depth_m, c.physics.gravity_m_s2);
  s.second_order = c.wavemaker.order == "second";
  s.ramp_periods = c.wavemaker.ramp_periods;
  s.generation_periods = c.wavemaker.generation_periods;
  s.absorption = c.wavemaker.absorption == "on";
  s.drift_correction_periods = c.wavemaker.drift_correction_periods;
  s.gauge_offset = c.wavemaker.absorption_gauge_offset_m;
  s.near_field_correction = c.wavemaker.absorption_near_field == "on";
  s.filter = c.wavemaker.absorption_filter == "broadband" ? PistonSettings::Filter::Broadband
                                                          : PistonSettings::Filter::FirstHarmonic;
  return s;
}

}  // namespace

double wavemaker_excursion(const SimulationConfig& config) {
  if (config.wavemaker.type != "piston") return 0.0;
  return PistonWavemaker(piston_settings(config), nullptr).largest_excursion();
}

void attach_case_motions(Simulation& simulation) {
  const SimulationConfig& c = simulation.config();
  if (c.wavemaker.type != "piston") return;
  const double offset = c.wavemaker.absorption_gauge_offset_m;
  Simulation* sim = &simulation;
  auto gauge = [sim, offset](double paddle_x) { return surface_elevation(*sim, paddle_x + offset, 0.0); };
  simulation.set_body_motion(1, std::make_unique<PistonWavemaker>(piston_settings(c), gauge));
}

int boundary_layer_count(const SimulationConfig& config) {
  if (config.sph.boundary_layers > 0) return config.sph.boundary_layers;
  return static_cast<int>(std::ceil(2.0 * config.sph.coefh - 1e-9));
}

double still_water_pressure(const SimulationConfig& config, double z) {
  const double rho0 = config.physics.rest_density_kg_m3, g = config.physics.gravity_m_s2;
  const TaitEquationOfState eos{rho0, config.sound_speed()};
  double pressure = rho0 * g * config.water.depth_m;
  if (z <= 0.0) return pressure;
  // Classical Runge-Kutta up the column; the integrand is smooth, 400 steps are exact to rounding.
  const int steps = 400;
  const double h = z / steps;
  auto slope = [&](double p) { return -g * eos.density(std::max(p, 0.0)); };
  for (int n = 0; n < steps; ++n) {
    const double k1 = slope(pressure), k2 = slope(pressure + 0.5 * h * k1), k3 = slope(pressure + 0.5 * h * k2),
                 k4 = slope(pressure + h * k3);
    pressure += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    if (pressure <= 0.0) return 0.0;  // above the surface
  }
  return pressure;
}

CaseParticles build_tank_case(const SimulationConfig& config) {
  CaseParticles out;
  ParticleFields& p = out.particles;
  const Real dp = config.sph.dp_m;
  const Real rho0 = config.physics.rest_density_kg_m3;
  const Real g = config.physics.gravity_m_s2;
  const Real depth = config.water.depth_m;
  const Real length = config.tank.length_m;
  const Real width = config.water.column_width_m > 0.0 ? config.water.column_width_m : config.water_end_x();
  const TaitEquationOfState eos{rho0, config.sound_speed()};
  const Real mass = rho0 * dp * dp;

  const int nx = static_cast<int>(std::floor(width / dp + 1e-9));
  const int nz = static_cast<int>(std::floor(depth / dp + 1e-9));
  const Real k = M_PI / length;
  const Real u0 = config.water.sloshing_velocity_m_s;
  // Row iz carries the weight of the rows above: p = rho0 g (d - (iz + 1/2) dp). Its density
  // follows from the EOS and its height from mass conservation, dz = dp rho0 / rho, so the
  // particle volumes m/rho tile the column exactly and the initial state is in equilibrium.
  Real row_bottom = 0.0;
  for (int iz = 0; iz < nz; ++iz) {
    const Real rho = eos.density(rho0 * g * (depth - (iz + 0.5) * dp));
    const Real dz = dp * rho0 / rho;
    const Real z = row_bottom + 0.5 * dz;
    row_bottom += dz;
    for (int ix = 0; ix < nx; ++ix) {
      const Vec r((ix + 0.5) * dp, z);
      Vec v = Vec::Zero();
      if (u0 > 0.0) {
        const Real c = std::cosh(k * depth);
        v = Vec(-u0 * std::sin(k * r.x()) * std::cosh(k * r.y()) / c, u0 * std::cos(k * r.x()) * std::sinh(k * r.y()) / c);
      }
      p.add(r, v, rho, mass, ParticleKind::fluid, 0);
    }
  }

  const int layers = boundary_layer_count(config);
  const int wall_cells = static_cast<int>(std::ceil(config.tank.height_m / dp - 1e-9));
  const int bed_cells = static_cast<int>(std::round(length / dp));
  const Real right = bed_cells * dp;  // right wall face (length rounded to the lattice)
  const bool piston = config.wavemaker.type == "piston";
  // The bed reaches under the paddle's largest excursion to the left.
  const int extra = piston ? static_cast<int>(std::ceil(wavemaker_excursion(config) / dp)) : 0;
  const ParticleKind left_kind = piston ? ParticleKind::moving_wall : ParticleKind::wall;
  const int left_body = piston ? 1 : 0;
  for (int layer = 0; layer < layers; ++layer) {
    const Real offset = (layer + 0.5) * dp;
    for (int ix = -layers - extra; ix < bed_cells + layers; ++ix)
      p.add(Vec((ix + 0.5) * dp, -offset), Vec::Zero(), rho0, mass, ParticleKind::wall, 0);
    for (int iz = 0; iz < wall_cells; ++iz) {
      const Real z = (iz + 0.5) * dp;
      p.add(Vec(-offset, z), Vec::Zero(), rho0, mass, left_kind, left_body);
      p.add(Vec(right + offset, z), Vec::Zero(), rho0, mass, ParticleKind::wall, 0);
    }
  }
  if (config.structure.type == "solid-caisson") {
    // Boundary layers just inside the caisson's front face and top; the inside stays empty.
    const Real face = config.water_end_x();
    const int columns = static_cast<int>(std::round((right - face) / dp));
    const int rows = static_cast<int>(std::round(config.structure.height_m / dp));
    for (int ix = 0; ix < columns; ++ix)
      for (int iz = 0; iz < rows; ++iz) {
        const bool near_face = ix < layers;
        const bool near_top = iz >= rows - layers;
        if (near_face || near_top)
          p.add(Vec(face + (ix + 0.5) * dp, (iz + 0.5) * dp), Vec::Zero(), rho0, mass, ParticleKind::wall, 0);
      }
  }
  const Real margin = (layers + 1) * dp;
  out.domain_min = Vec(-margin - extra * dp, -margin);
  out.domain_max = Vec(right + margin, std::max({config.tank.height_m, config.structure.height_m, depth}) * 1.5 + margin);
  return out;
}

}  // namespace flumelab
