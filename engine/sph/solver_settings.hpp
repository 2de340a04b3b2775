// The solver's own settings: the SPH method, the physical constants and the damping zone. The
// choices are enums here; the case layer reads them from presets (string enums) and hands the
// solver nothing else (no picture, analysis or probe settings).
#pragma once
#include "engine/sph/types.hpp"

namespace flumelab {

enum class Scheme { riemann, delta_sph };               // paper's Riemann SPH | Molteni-Colagrossi delta-SPH
enum class KernelType { wendland, wendland_c4, cubic_spline };
enum class RiemannLimiter { low_dissipation, none };     // Zhang, Hu & Adams (2017) limiter | full dissipation
// CSPM in the momentum equation | in both | only in the pressure gradient that the reconstructed
// Riemann dissipation reads (plain gradients in both equations) | off
enum class KernelCorrection { momentum, both, gradient, none };
enum class WallCondition { free_slip, no_slip };
enum class ParticleShifting { none, delta_plus };      // off | Sun et al. (2017) with the free surface treated
// What the Riemann U* dissipation leaves alone: the hydrostatic jump (with hydrostatic_correction) |
// any linear pressure field, each side's state carried to the pair's mid point along its own CSPM
// pressure gradient (MUSCL-type reconstruction, van Leer 1979).
enum class RiemannReconstruction { none, linear };

// The defaults are the validated wave method (README "Decisions"): every wave preset, the structure
// presets and the bench flume run it; `flumelab validate --method paper` runs the paper's instead.
struct SphSettings {
  Scheme scheme = Scheme::riemann;
  KernelType kernel = KernelType::wendland;
  Real dp_m = 0.01;                         // initial particle spacing
  Real coefh = 2.0;                         // h = coefh * dp
  Real coefsound = 10.0;                    // c0 = coefsound * sqrt(g * reference depth)
  Real cfl = 0.4;                           // acoustic Courant number (0.4 h/c = 0.8 dp/c at h = 2 dp)
  RiemannLimiter riemann_limiter = RiemannLimiter::low_dissipation;
  Real riemann_limiter_eta = 0.0;           // Zhang et al. (2017) use 3; any eta > 0 damps steep standing waves (README)
  Real riemann_velocity_dissipation = 0.35; // weight of the pressure jump in U* (density diffusion); 1 = full
  RiemannReconstruction riemann_reconstruction = RiemannReconstruction::none;
  KernelCorrection kernel_correction = KernelCorrection::momentum;
  int density_filter_interval = 30;         // steps between Shepard filters; 0 = off
  Real artificial_viscosity_alpha = 0.0;     // the paper's 0.01 damps these waves by a third in 10 s
  Real artificial_viscosity_beta = 0.0;
  Real delta_sph_coefficient = 0.1;
  bool hydrostatic_correction = true;       // dissipation terms leave hydrostatics at rest
  WallCondition wall_condition = WallCondition::free_slip;
  int boundary_layers = 0;                  // 0 = enough layers to fill the kernel support
  // Shifting with the two rows next to each wall held keeps the closed tank's forty periods and its
  // still-water-level wall pressure both (README "Decisions", stop 45).
  ParticleShifting shifting = ParticleShifting::delta_plus;
  Real shifting_coefficient = 3.0;          // A in dr = -A h U dt sum [1 + R (W/W(dp))^4] V grad W
  int shifting_interval = 1;                // steps between shifts (each stands for that many steps' dt)
  Real shifting_wall_gap = 2.5;             // in dp: fluid particles nearer a boundary particle do not shift

  Real smoothing_length() const { return coefh * dp_m; }
};

struct PhysicsSettings {
  Real gravity_m_s2 = 9.81;
  Real rest_density_kg_m3 = 1000.0;
};

// Passive damping zone (a numerical beach): the velocity is relaxed at a rate ramped
// quadratically from start_x_m to strength_per_s at end_x_m.
struct DampingZone {
  Real start_x_m = 0.0;               // 0 = no damping zone
  Real end_x_m = 0.0;
  Real strength_per_s = 20.0;
  bool active() const { return end_x_m > start_x_m && start_x_m > 0.0; }
};

struct SolverSettings {
  SphSettings sph;
  PhysicsSettings physics;
  DampingZone damping;
  Real reference_depth_m = 0.4;       // the depth of the artificial sound speed c0 = coefsound sqrt(g d)

  Real sound_speed() const;
  Real smoothing_length() const { return sph.smoothing_length(); }
};

// Layers of boundary particles that fill the kernel support 2h (or sph.boundary_layers when set).
int boundary_layer_count(const SphSettings& sph);

}  // namespace flumelab
