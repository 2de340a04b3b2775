// Pure SPH formulas of one particle pair (i, j), in scalar components so that the pair loops of
// fluid_passes.hpp vectorise. Conventions: r_ij = r_i - r_j, g = grad_i W_ij (possibly
// CSPM-corrected), e_ij = -r_ij/|r_ij|.
#pragma once
#include "engine/sph/riemann_solver.hpp"
#include "engine/sph/types.hpp"

namespace flumelab {

// Riemann problem along the pair line: left state i, right state j (paper eqs. 2 and 7).
// equilibrium_jump = rho g . r_ij when the hydrostatic correction is on (else 0).
template <class Solver>
inline InterfaceState pair_interface_state(const Solver& solver, const Vec& e_ij, const Vec& v_i, Real p_i,
                                           const Vec& v_j, Real p_j, Real equilibrium_jump) {
  return solver.solve(RiemannSide{v_i.dot(e_ij), p_i}, RiemannSide{v_j.dot(e_ij), p_j}, equilibrium_jump);
}

// The pressure jump p_i - p_j that the linear field of the two particles' gradients carries across
// the pair, 0.5 (grad p_i + grad p_j) . r_ij: what is left of p_i - p_j after each side's state is
// carried to the mid point along its own gradient (MUSCL-type reconstruction, van Leer 1979). It
// equals the hydrostatic jump rho g . r_ij in still water and follows the pressure of an
// accelerating fluid as well (the dynamic pressure of a wave), so dissipation driven by the rest of
// the jump leaves every linear pressure field alone.
inline Real reconstructed_pressure_jump(Real gradient_i_x, Real gradient_i_z, Real gradient_j_x, Real gradient_j_z,
                                        Real rx, Real rz) {
  return 0.5 * ((gradient_i_x + gradient_j_x) * rx + (gradient_i_z + gradient_j_z) * rz);
}

// Interface velocity vector v*: the Riemann value U* along e_ij, the mean velocity across it.
struct PlaneVelocity {
  Real x, z;
};
inline PlaneVelocity interface_velocity(Real vix, Real viz, Real vjx, Real vjz, Real ex, Real ez,
                                        Real interface_normal_velocity) {
  const Real mean_x = 0.5 * (vix + vjx), mean_z = 0.5 * (viz + vjz);
  const Real along = interface_normal_velocity - (mean_x * ex + mean_z * ez);
  return {mean_x + along * ex, mean_z + along * ez};
}
inline Vec interface_velocity(const Vec& v_i, const Vec& v_j, const Vec& e_ij, Real interface_normal_velocity) {
  const PlaneVelocity v =
      interface_velocity(v_i.x(), v_i.y(), v_j.x(), v_j.y(), e_ij.x(), e_ij.y(), interface_normal_velocity);
  return Vec(v.x, v.z);
}

// Paper eq. 2: one pair's part of d(rho_i)/dt = 2 rho_i sum_j V_j (v_i - v*) . grad,
// with (dvx, dvz) = v_i - v*.
inline Real riemann_continuity_term(Real rho_i, Real volume_j, Real dvx, Real dvz, Real gx, Real gz) {
  return 2.0 * rho_i * volume_j * (dvx * gx + dvz * gz);
}

// Paper eq. 7 (with the factor 2 of Zhang et al. 2017 that makes P* = p for equal states):
// dv_i/dt gets this factor times grad, -2 m_j P* / (rho_i rho_j).
inline Real riemann_pressure_factor(Real m_j, Real inverse_rho_i, Real inverse_rho_j, Real p_star) {
  return -2.0 * m_j * p_star * inverse_rho_i * inverse_rho_j;
}

// Classic symmetric pressure term (paper eq. 9 without viscosity), ratio = p / rho^2:
// dv_i/dt gets -m_j (ratio_i + ratio_j) grad.
inline Real symmetric_pressure_factor(Real m_j, Real ratio_i, Real ratio_j) { return -m_j * (ratio_i + ratio_j); }

// Continuity, velocity-divergence form: rho_i V_j (v_i - v_j) . grad.
inline Real divergence_continuity_term(Real rho_i, Real volume_j, Real vx, Real vz, Real gx, Real gz) {
  return rho_i * volume_j * (vx * gx + vz * gz);
}

// Monaghan (1992) artificial viscosity Pi_ij (paper eq. 8); zero for separating pairs.
// (vx, vz) = v_i - v_j, (rx, rz) = r_ij.
inline Real monaghan_viscosity(Real vx, Real vz, Real rx, Real rz, Real distance, Real h, Real mean_sound_speed,
                               Real mean_density, Real alpha, Real beta) {
  const Real vr = vx * rx + vz * rz;
  const Real phi = h * vr / (distance * distance + 0.01 * h * h);
  const Real pi = (-alpha * mean_sound_speed * phi + beta * phi * phi) / mean_density;
  return vr < 0.0 ? pi : 0.0;
}

// Molteni & Colagrossi (2009) density diffusion: delta h c0 sum_j psi_ij . grad V_j,
// psi_ij = 2 (rho_j - rho_i - hydrostatic_jump) (r_j - r_i) / |r_ij|^2. hydrostatic_jump is the
// density difference rho_j - rho_i of the state at rest, -rho0 g . r_ij / c0^2 (Fourtakas et
// al. 2019), or 0 for the original term.
inline Real molteni_colagrossi_diffusion(Real delta, Real h, Real c0, Real rho_i, Real rho_j, Real hydrostatic_jump,
                                         Real rx, Real rz, Real volume_j, Real gx, Real gz) {
  const Real r2 = rx * rx + rz * rz + 0.01 * h * h;
  return delta * h * c0 * volume_j * 2.0 * (rho_j - rho_i - hydrostatic_jump) * -(rx * gx + rz * gz) / r2;
}

// Paper eq. 10 (without the dissipation term psi): one pair's part of de_i/dt; ratio = p / rho^2,
// (vx, vz) = v_i - v_j.
inline Real internal_energy_rate_term(Real m_j, Real ratio_i, Real ratio_j, Real vx, Real vz, Real gx, Real gz) {
  return 0.5 * m_j * (ratio_i + ratio_j) * (vx * gx + vz * gz);
}

}  // namespace flumelab
