// Particle shifting of delta+-SPH (Sun, Colagrossi, Marrone & Zhang 2017, CMAME 315), with the free
// surface treated by the eigenvalue of the kernel's moment matrix (Marrone et al. 2010) and its
// particles shifted along it (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231): pure
// formulas of a pair and of a particle; the loops that run them are in shifting_passes.hpp.
#pragma once
#include "engine/sph/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flumelab {

struct ShiftingParameters {
  Real coefficient = 2.0;        // A in dr = -A h U dt sum_j [1 + R (W/W(dp))^4] V_j grad W
  Real tensile_weight = 0.2;     // R (Sun et al. 2017)
  Real kernel_at_spacing = 1.0;  // W(dp), for the tensile term
  Real largest_fraction = 0.05;  // |dr| <= this times dp in one shift
  // lambda_min of the moment matrix below which a particle is on the free surface, and below which
  // it counts as near it when no surface particle lies in its support: both keep only the part of
  // their shift along the surface. Below splash_lambda a particle has too few neighbours for a
  // surface normal (a drop, a splash) and does not shift.
  Real surface_lambda = 0.55;
  Real interior_lambda = 0.9;
  Real splash_lambda = 0.2;
  // A fluid particle closer than this to a boundary particle does not shift (0: all shift). Within
  // the wall's reach the shifts' part along the wall lowers the still-water-level pressure on it (README).
  Real wall_gap = 0.0;  // m
};

// One pair's weight in the shifting sum, 1 + R (W_ij / W(dp))^4: the tensile-instability term that
// pushes pairs closer than dp apart (Sun et al. 2017, after Monaghan 2000).
inline Real shifting_pair_weight(const ShiftingParameters& s, Real kernel_value) {
  const Real q = kernel_value / s.kernel_at_spacing;
  const Real q2 = q * q;
  return 1.0 + s.tensile_weight * q2 * q2;
}

// The shift of one particle from its weighted gradient sum (gx, gz) = sum_j [..] V_j grad_i W_ij:
// dr = -A h U dt (gx, gz), at most largest_fraction dp long.
inline Vec shifting_displacement(const ShiftingParameters& s, Real h, Real speed, Real dt, Real dp, Real gx, Real gz,
                                Real wall_distance = std::numeric_limits<Real>::infinity()) {
  if (wall_distance < s.wall_gap) return Vec::Zero();
  Vec shift = -s.coefficient * h * speed * dt * Vec(gx, gz);
  const Real limit = s.largest_fraction * dp;
  const Real length = shift.norm();
  if (length > limit) shift *= limit / length;
  return shift;
}

// The smallest eigenvalue of the symmetric part of a 2 x 2 moment matrix sum_j V_j (r_j - r_i) (x)
// grad W: 1 in a full support, about 1/2 on a flat free surface, less in a splash.
inline Real moment_smallest_eigenvalue(Real m00, Real m01, Real m10, Real m11) {
  const Real off = 0.5 * (m01 + m10);
  const Real mean = 0.5 * (m00 + m11);
  const Real half_difference = 0.5 * (m00 - m11);
  return mean - std::sqrt(half_difference * half_difference + off * off);
}

// How a particle shifts near the free surface, from its own lambda and whether a free-surface
// particle lies within its support.
enum class ShiftBand { interior, near_surface, surface, splash };
inline ShiftBand shift_band(const ShiftingParameters& s, Real lambda, bool surface_neighbour) {
  if (lambda < s.splash_lambda) return ShiftBand::splash;
  if (lambda < s.surface_lambda) return ShiftBand::surface;
  if (surface_neighbour || lambda < s.interior_lambda) return ShiftBand::near_surface;
  return ShiftBand::interior;
}

// Near the surface only the part of the shift along it stays: dr - (dr . n) n.
inline Vec tangential_part(const Vec& shift, const Vec& normal) { return shift - shift.dot(normal) * normal; }

// The shift a particle of a band makes: all of dr inside the fluid; on and near the free surface
// only its part along the surface, which keeps the surface where it is and spaces its particles
// evenly along it (held in place, the surface row's particles close up in pairs under a steep
// wave: in five periods of the closed tank at dp = 0.02 m two came within 0.01 dp); none in a splash.
inline Vec band_shift(ShiftBand band, const Vec& shift, const Vec& normal) {
  switch (band) {
    case ShiftBand::interior: return shift;
    case ShiftBand::near_surface:
    case ShiftBand::surface: return tangential_part(shift, normal);
    case ShiftBand::splash: break;
  }
  return Vec::Zero();
}

}  // namespace flumelab
