// The loops of particle shifting (particle_shifting.hpp): one pass over each fluid particle's
// Verlet list gathers the shifting sum, the moment matrix (free-surface eigenvalue), the colour
// gradient (surface normal) and the velocity gradient; a second marks particles on the free
// surface or with a surface neighbour and takes the normal part out of their shift; a third gives
// each particle the density change of its summation density under all the shifts,
// sum_j m_j (dr_i - dr_j) . grad_i W_ij (so a shift that packs particles closer raises their
// pressure, and one that moves a particle down alone gives it the density of its new depth); then
// every fluid particle moves and its velocity follows by a first-order Taylor step. Sums run in a
// fixed order per particle and the shifts are applied after all are known: bitwise the same on any
// thread count.
#pragma once
#include "engine/sph/kernel_correction.hpp"
#include "engine/sph/neighbour_search.hpp"
#include "engine/sph/particle_shifting.hpp"

#include <algorithm>
#include <vector>

namespace flumelab {

struct ShiftingScratch {
  std::vector<Vec> shift;               // dr of each fluid particle
  std::vector<Vec> surface_normal;      // outward unit normal estimate (zero inside the fluid)
  std::vector<Real> lambda;             // smallest eigenvalue of the moment matrix
  std::vector<Mat> velocity_gradient;   // row a: CSPM-corrected grad of velocity component a
  std::vector<ShiftBand> band;          // of each fluid particle's last shift
  std::vector<Real> density_change;     // of the summation density under the shifts
  std::size_t bytes() const {
    return shift.capacity() * sizeof(Vec) + surface_normal.capacity() * sizeof(Vec) + lambda.capacity() * sizeof(Real) +
           velocity_gradient.capacity() * sizeof(Mat) + band.capacity() * sizeof(ShiftBand) +
           density_change.capacity() * sizeof(Real);
  }
};

// Counts of the last shift, for diagnostics.
struct ShiftingSummary {
  std::size_t interior = 0, near_surface = 0, surface = 0;  // surface: splashes included
  Real largest = 0.0;   // m
};

// Pass 1: sums of every fluid particle. `volume` and `boundary` are the step's m/rho and boundary
// flags (1 for wall particles). speed: the reference speed U, dt: the time the shift stands for.
template <class Kernel>
void compute_shifting(const Kernel& kernel, const NeighbourSearch& search, const ParticleFields& p, const Real* volume,
                      const Real* boundary, const ShiftingParameters& s, const GradientCorrectionLimits& limits, Real h,
                      Real speed, Real dt, Real dp, ShiftingScratch& out) {
  const std::size_t n = p.size();
  out.shift.assign(n, Vec::Zero());
  out.surface_normal.assign(n, Vec::Zero());
  out.lambda.assign(n, 1.0);
  out.velocity_gradient.assign(n, Mat::Zero());
  const Real* xz = p.position.data()->data();
  const Real* v = p.velocity.data()->data();
  const Real far = 1e30;  // a distance no pair reaches
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) continue;
    const Real x_i = xz[2 * i], z_i = xz[2 * i + 1], u_i = v[2 * i], w_i = v[2 * i + 1];
    Real sx = 0, sz = 0, cx = 0, cz = 0, m00 = 0, m01 = 0, m10 = 0, m11 = 0;
    Real uxx = 0, uxz = 0, wxx = 0, wxz = 0, wall_distance = far;
    Index list[NeighbourSearch::list_chunk];
    for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end;
         entry += NeighbourSearch::list_chunk) {
      const long count = NeighbourSearch::decode_list_chunk(i, entry, end, list);
      Real a_sx = 0, a_sz = 0, a_cx = 0, a_cz = 0, a00 = 0, a01 = 0, a10 = 0, a11 = 0;
      Real a_uxx = 0, a_uxz = 0, a_wxx = 0, a_wxz = 0, a_wall = far;
#pragma omp simd reduction(+ : a_sx, a_sz, a_cx, a_cz, a00, a01, a10, a11, a_uxx, a_uxz, a_wxx, a_wxz) \
    reduction(min : a_wall)
      for (long m = 0; m < count; ++m) {
        const long j = list[m];
        const Real rx = x_i - xz[2 * j], rz = z_i - xz[2 * j + 1];
        const Real distance = std::sqrt(rx * rx + rz * rz);
        const Real factor = kernel.gradient_factor(distance);
        const Real gx = factor * rx, gz = factor * rz;  // grad_i W_ij
        const Real vj = volume[j];
        const Real weight = shifting_pair_weight(s, kernel.value(distance)) * vj;
        a_sx += weight * gx;
        a_sz += weight * gz;
        a_cx += vj * gx;
        a_cz += vj * gz;
        const MomentTerm moment = correction_moment_term(vj, rx, rz, gx, gz);
        a00 += moment.m00;
        a01 += moment.m01;
        a10 += moment.m10;
        a11 += moment.m11;
        // Velocity differences with fluid neighbours only: a wall counts as the particle's own
        // velocity (zero gradient across it), not as its own motion (a free-slip wall would drag).
        const Real fluid = 1.0 - boundary[j];
        const Real du = fluid * (v[2 * j] - u_i) * vj, dw = fluid * (v[2 * j + 1] - w_i) * vj;
        a_uxx += du * gx;
        a_uxz += du * gz;
        a_wxx += dw * gx;
        a_wxz += dw * gz;
        a_wall = std::min(a_wall, distance + fluid * far);  // nearest boundary particle
      }
      wall_distance = std::min(wall_distance, a_wall);
      sx += a_sx, sz += a_sz, cx += a_cx, cz += a_cz;
      m00 += a00, m01 += a01, m10 += a10, m11 += a11;
      uxx += a_uxx, uxz += a_uxz, wxx += a_wxx, wxz += a_wxz;
    }
    Mat moment;
    moment << m00, m01, m10, m11;
    const Mat correction = correction_from_moment(moment, limits);
    out.lambda[i] = moment_smallest_eigenvalue(m00, m01, m10, m11);
    const Vec colour = correction * Vec(cx, cz);
    const Real colour_length = colour.norm();
    if (colour_length > 1e-12) out.surface_normal[i] = -colour / colour_length;
    out.shift[i] = shifting_displacement(s, h, speed, dt, dp, sx, sz, wall_distance);
    Mat gradient;
    gradient.row(0) = (correction * Vec(uxx, uxz)).transpose();
    gradient.row(1) = (correction * Vec(wxx, wxz)).transpose();
    out.velocity_gradient[i] = gradient;
  }
}

// Pass 2 and the move: surface particles, and those with a surface particle in their support (or
// their own lambda below the interior band), shift along the surface only (band_shift); then
// positions, densities and velocities are updated. Returns what was done.
template <class Kernel>
ShiftingSummary apply_shifting(const Kernel& kernel, const NeighbourSearch& search, ParticleFields& p,
                               const ShiftingParameters& s, ShiftingScratch& scratch) {
  const std::size_t n = p.size();
  const Real support_squared = kernel.support * kernel.support;
  scratch.band.assign(n, ShiftBand::surface);
  const Real* xz = p.position.data()->data();
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) continue;
    bool surface_neighbour = false;
    if (scratch.lambda[i] >= s.surface_lambda) {
      const Real x_i = xz[2 * i], z_i = xz[2 * i + 1];
      for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end && !surface_neighbour;
           ++entry) {
        const long j = i + *entry;
        if (!is_fluid(p.kind[j]) || scratch.lambda[j] >= s.surface_lambda) continue;
        const Real rx = x_i - xz[2 * j], rz = z_i - xz[2 * j + 1];
        surface_neighbour = rx * rx + rz * rz < support_squared;
      }
    }
    scratch.band[i] = shift_band(s, scratch.lambda[i], surface_neighbour);
    scratch.shift[i] = band_shift(scratch.band[i], scratch.shift[i], scratch.surface_normal[i]);
  }
  // Pass 3: the change of each particle's summation density under all the shifts (walls do not
  // move), sum_j m_j (dr_i - dr_j) . grad_i W_ij. Particle masses are fixed, so the density must
  // follow the particles' spacing: without this a shift packs the water under the free surface while
  // its pressure stays put (in 40 periods of the section-2.2 wave at dp = 0.02 m the water's area
  // under the surface shrank 2 %). A particle shifted down alone gets the density of its new depth.
  scratch.density_change.assign(n, 0.0);
  const Real* shift = scratch.shift.data()->data();
  const Real* mass = p.mass.data();
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) continue;
    const Real x_i = xz[2 * i], z_i = xz[2 * i + 1], sx_i = shift[2 * i], sz_i = shift[2 * i + 1];
    Real total = 0.0;
    Index list[NeighbourSearch::list_chunk];
    for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end;
         entry += NeighbourSearch::list_chunk) {
      const long count = NeighbourSearch::decode_list_chunk(i, entry, end, list);
      Real sum = 0.0;
#pragma omp simd reduction(+ : sum)
      for (long m = 0; m < count; ++m) {
        const long j = list[m];
        const Real rx = x_i - xz[2 * j], rz = z_i - xz[2 * j + 1];
        const Real factor = kernel.gradient_factor(std::sqrt(rx * rx + rz * rz));
        sum += mass[j] * factor * ((sx_i - shift[2 * j]) * rx + (sz_i - shift[2 * j + 1]) * rz);
      }
      total += sum;
    }
    scratch.density_change[i] = total;
  }
  ShiftingSummary summary;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const Vec& dr = scratch.shift[i];
    if (scratch.band[i] == ShiftBand::interior) ++summary.interior;
    else if (scratch.band[i] == ShiftBand::near_surface) ++summary.near_surface;
    else ++summary.surface;  // on the surface or in a splash
    summary.largest = std::max(summary.largest, dr.norm());
    p.position[i] += dr;
    p.density[i] += scratch.density_change[i];
    p.velocity[i] += scratch.velocity_gradient[i] * dr;
  }
  return summary;
}

}  // namespace flumelab
