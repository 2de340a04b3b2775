// The loops over fluid particles and their neighbours that run the pair formulas of
// sph_schemes.hpp: the momentum pass (paper eqs. 7-8), the continuity pass (eqs. 2 and 10, with
// the CSPM moments of Chen & Beraun 1999) and the stand-alone CSPM pass. Each particle's Verlet
// list is summed in one branch-free, vectorised loop (entries beyond the support add exactly
// zero); every particle's sums run in a fixed order on one thread, so results do not depend on
// the thread count.
#pragma once
#include "engine/sph/kernel_correction.hpp"
#include "engine/sph/kernels.hpp"
#include "engine/sph/neighbour_search.hpp"
#include "engine/sph/sph_schemes.hpp"

#include <cmath>
#include <vector>

namespace flumelab {

// Read-only arrays the pair formulas need, as flat arrays of doubles: loads of neighbour j are
// then base + j * stride, which the vectoriser turns into gathers.
struct PassFields {
  const Real* velocity;         // (vx, vz) per particle: velocity presented in the pair terms
  const Real* own_velocity;     // (vx, vz): each particle's own velocity field (a wall's is its motion)
  const Real* density;
  const Real* pressure;
  const Real* mass;
  const Real* volume;           // m / rho
  const Real* inverse_density;  // 1 / rho
  const Real* pressure_ratio;   // p / rho^2
  const Real* boundary;         // 1 for boundary particles, 0 for fluid
  const Real* correction;       // CSPM matrices, 4 per particle column-major (identity where not applied)
  const Real* pressure_gradient;  // (x, z) per particle, of the last momentum pass
};

// Each component read through its own base pointer (x at base[2 i], z at (base + 1)[2 i]) so
// that every load is one plain gather. WithGradient: also the pressure gradient (the reconstructed
// Riemann dissipation); without, it is zero and costs no load.
template <bool WithGradient = false>
inline PairParticle pair_particle(const PassFields& f, long i) {
  const Real* vz = f.velocity + 1;
  const Real* gradient_z = f.pressure_gradient + 1;
  return {f.velocity[2 * i],
          vz[2 * i],
          f.pressure[i],
          f.density[i],
          f.inverse_density[i],
          f.mass[i],
          f.volume[i],
          f.pressure_ratio[i],
          f.boundary[i],
          WithGradient ? f.pressure_gradient[2 * i] : 0.0,
          WithGradient ? gradient_z[2 * i] : 0.0};
}

// The CSPM matrix of particle i, column-major.
struct CorrectionMatrix {
  Real m00, m10, m01, m11;
};
inline CorrectionMatrix correction_matrix(const Real* correction, long i) {
  const Real* c10 = correction + 1;
  const Real* c01 = correction + 2;
  const Real* c11 = correction + 3;
  return {correction[4 * i], c10[4 * i], c01[4 * i], c11[4 * i]};
}

// Pair geometry with the symmetric CSPM gradient 0.5 (L_i + L_j) grad W (exactly grad W when
// both matrices are the identity). L_i, L_j: column-major 2 x 2.
template <class Kernel>
inline PairGeometry pair_geometry(const Kernel& kernel, Real rx, Real rz, Real distance, const CorrectionMatrix& l_i,
                                  const CorrectionMatrix& l_j) {
  const Real factor = kernel.gradient_factor(distance);
  const Real raw_x = factor * rx, raw_z = factor * rz;
  const Real to_unit = -1.0 / distance;
  const Real m00 = 0.5 * (l_i.m00 + l_j.m00), m10 = 0.5 * (l_i.m10 + l_j.m10);
  const Real m01 = 0.5 * (l_i.m01 + l_j.m01), m11 = 0.5 * (l_i.m11 + l_j.m11);
  return {rx, rz, distance, rx * to_unit, rz * to_unit, m00 * raw_x + m01 * raw_z, m10 * raw_x + m11 * raw_z,
          raw_x, raw_z};
}

// Separation r_ij = r_i - r_j and distance of list entry j; positions are (x, z) pairs.
struct PairSeparation {
  Real rx, rz, distance;
};
inline PairSeparation pair_separation(const Real* xz, Real x_i, Real z_i, long j) {
  const Real* z = xz + 1;
  const Real rx = x_i - xz[2 * j], rz = z_i - z[2 * j];
  return {rx, rz, std::sqrt(rx * rx + rz * rz)};
}

// Momentum pass: acceleration, viscous power and wall power of every fluid particle; with
// PressureGradient also its pressure gradient L_i sum_j V_j (p_j - p_i) grad W_ij (exact for a
// linear field where CSPM is on), for the reconstructed Riemann dissipation of the continuity pass.
// CorrectedForce: the pair forces use the symmetric CSPM gradient; otherwise the plain one (the
// pressure gradient keeps L_i either way).
template <bool PressureGradient, bool CorrectedForce, class Kernel, class Scheme>
void compute_momentum(const Kernel& kernel, const Scheme& scheme, const NeighbourSearch& search, ParticleFields& p,
                      const PassFields& f, const Vec& gravity) {
  const long long n = static_cast<long long>(p.size());
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) continue;
    const PairParticle particle_i = pair_particle(f, i);
    const CorrectionMatrix l_i = correction_matrix(f.correction, i);
    const Real* xz = p.position.data()->data();
    const Real x_i = p.position[i].x(), z_i = p.position[i].y();
    Real pressure_x = 0.0, pressure_z = 0.0, viscous_x = 0.0, viscous_z = 0.0, wall_power = 0.0;
    Real gradient_x = 0.0, gradient_z = 0.0;
    Index list[NeighbourSearch::list_chunk];
    for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end;
         entry += NeighbourSearch::list_chunk) {
      const long count = NeighbourSearch::decode_list_chunk(i, entry, end, list);
      Real px = 0.0, pz = 0.0, vx = 0.0, vz = 0.0, power = 0.0, sx = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : px, pz, vx, vz, power, sx, sz)
      for (long m = 0; m < count; ++m) {
        const long j = list[m];
        const PairSeparation r = pair_separation(xz, x_i, z_i, j);
        PairGeometry g = pair_geometry(kernel, r.rx, r.rz, r.distance, l_i, correction_matrix(f.correction, j));
        if constexpr (!CorrectedForce) {
          g.gx = g.raw_gx;
          g.gz = g.raw_gz;
        }
        const PairParticle particle_j = pair_particle(f, j);
        const MomentumTerm term = scheme.momentum(g, particle_i, particle_j);
        px += term.pressure_x;
        pz += term.pressure_z;
        vx += term.viscous_x;
        vz += term.viscous_z;
        // Boundary particles receive the pair force's reaction: its power is the work of moving
        // walls (the boundary flag, 0 or 1, zeroes fluid neighbours exactly).
        const Real wall_x = particle_j.boundary * f.own_velocity[2 * j];
        const Real wall_z = particle_j.boundary * (f.own_velocity + 1)[2 * j];
        power += (term.pressure_x + term.viscous_x) * wall_x + (term.pressure_z + term.viscous_z) * wall_z;
        if constexpr (PressureGradient) {
          const Real difference = particle_j.volume * (particle_j.pressure - particle_i.pressure);
          sx += difference * g.raw_gx;
          sz += difference * g.raw_gz;
        }
      }
      gradient_x += sx;
      gradient_z += sz;
      pressure_x += px;
      pressure_z += pz;
      viscous_x += vx;
      viscous_z += vz;
      wall_power += power;
    }
    const Real mass = p.mass[i];
    p.acceleration[i] = Vec(pressure_x + viscous_x, pressure_z + viscous_z) + gravity;
    p.viscous_power[i] = mass * (p.velocity[i].x() * viscous_x + p.velocity[i].y() * viscous_z);
    p.wall_power[i] = mass * wall_power;
    if constexpr (PressureGradient)
      p.pressure_gradient[i] =
          Vec(l_i.m00 * gradient_x + l_i.m01 * gradient_z, l_i.m10 * gradient_x + l_i.m11 * gradient_z);
  }
}

// Continuity pass: density rate and internal-energy rate of every fluid particle; with CSPM on it
// also gathers the moment matrices of the current positions into `next_correction`, so the next
// step needs no separate correction pass. CorrectedGradient: the rates use the CSPM-corrected
// kernel gradient as the momentum pass does; otherwise the plain one, so that a particle's density
// changes with its neighbours' spacing (sum_j m_j W_ij) and a compacting arrangement raises the
// pressure (the corrected divergence does not see it; see sph.kernel_correction). WithGradient: the
// pair terms see the momentum pass's pressure gradients (the reconstructed Riemann dissipation).
template <bool CorrectedGradient, bool WithGradient, class Kernel, class Scheme>
void compute_continuity(const Kernel& kernel, const Scheme& scheme, const NeighbourSearch& search, ParticleFields& p,
                        const PassFields& f, bool kernel_correction, const GradientCorrectionLimits& limits,
                        std::vector<Mat>& next_correction) {
  next_correction.resize(p.size());
  const long long n = static_cast<long long>(p.size());
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) continue;
    const PairParticle particle_i = pair_particle<WithGradient>(f, i);
    const CorrectionMatrix l_i = correction_matrix(f.correction, i);
    const Real* xz = p.position.data()->data();
    const Real x_i = p.position[i].x(), z_i = p.position[i].y();
    Real density_rate = 0.0, energy_rate = 0.0, m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
    Index list[NeighbourSearch::list_chunk];
    for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end;
         entry += NeighbourSearch::list_chunk) {
      const long count = NeighbourSearch::decode_list_chunk(i, entry, end, list);
      Real rate = 0.0, energy = 0.0, a00 = 0.0, a01 = 0.0, a10 = 0.0, a11 = 0.0;
#pragma omp simd reduction(+ : rate, energy, a00, a01, a10, a11)
      for (long m = 0; m < count; ++m) {
        const long j = list[m];
        const PairSeparation r = pair_separation(xz, x_i, z_i, j);
        PairGeometry g = pair_geometry(kernel, r.rx, r.rz, r.distance, l_i, correction_matrix(f.correction, j));
        if constexpr (!CorrectedGradient) {
          g.gx = g.raw_gx;
          g.gz = g.raw_gz;
        }
        const PairParticle particle_j = pair_particle<WithGradient>(f, j);
        const ContinuityTerm term = scheme.template continuity<WithGradient>(g, particle_i, particle_j);
        rate += term.density_rate;
        energy += term.internal_energy_rate;
        // CSPM moment of the uncorrected gradient.
        const MomentTerm moment = correction_moment_term(particle_j.volume, g.rx, g.rz, g.raw_gx, g.raw_gz);
        a00 += moment.m00;
        a01 += moment.m01;
        a10 += moment.m10;
        a11 += moment.m11;
      }
      density_rate += rate;
      energy_rate += energy;
      m00 += a00;
      m01 += a01;
      m10 += a10;
      m11 += a11;
    }
    p.density_rate[i] = density_rate;
    p.internal_energy_rate[i] = p.mass[i] * energy_rate;
    if (kernel_correction) {
      Mat moment;
      moment << m00, m01, m10, m11;
      next_correction[i] = correction_from_moment(moment, limits);
    }
  }
}

// Stand-alone CSPM pass (start of a run): the correction matrix of every fluid particle.
template <class Kernel>
void compute_gradient_corrections(const Kernel& kernel, const NeighbourSearch& search, ParticleFields& p,
                                  const std::vector<Real>& volume, const GradientCorrectionLimits& limits) {
  const long long n = static_cast<long long>(p.size());
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    if (!is_fluid(p.kind[i])) {
      p.gradient_correction[i] = Mat::Identity();
      continue;
    }
    const Real* xz = p.position.data()->data();
    const Real x_i = p.position[i].x(), z_i = p.position[i].y();
    Real m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
    Index list[NeighbourSearch::list_chunk];
    for (const auto *entry = search.list_begin(i), *end = search.list_end(i); entry < end;
         entry += NeighbourSearch::list_chunk) {
      const long count = NeighbourSearch::decode_list_chunk(i, entry, end, list);
      Real a00 = 0.0, a01 = 0.0, a10 = 0.0, a11 = 0.0;
#pragma omp simd reduction(+ : a00, a01, a10, a11)
      for (long m = 0; m < count; ++m) {
        const long j = list[m];
        const PairSeparation r = pair_separation(xz, x_i, z_i, j);
        const Real factor = kernel.gradient_factor(r.distance);
        const MomentTerm moment = correction_moment_term(volume[j], r.rx, r.rz, factor * r.rx, factor * r.rz);
        a00 += moment.m00;
        a01 += moment.m01;
        a10 += moment.m10;
        a11 += moment.m11;
      }
      m00 += a00;
      m01 += a01;
      m10 += a10;
      m11 += a11;
    }
    Mat moment;
    moment << m00, m01, m10, m11;
    p.gradient_correction[i] = correction_from_moment(moment, limits);
  }
}

}  // namespace flumelab
