// Tier 1: the free-surface treatment of delta+ shifting (Sun et al. 2017; Lind et al. 2012): the
// moment matrix's smallest eigenvalue sorts a particle of a square lattice into its band, and each
// band keeps the part of the shift that it may make.
#include "engine/sph/kernel_correction.hpp"
#include "engine/sph/kernels.hpp"
#include "engine/sph/particle_shifting.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace flumelab;

namespace {

// lambda_min of sum_j V_j (r_j - r_i) (x) grad W over the lattice points (a dp, b dp) with
// b <= top_row (the particle at the origin, the free surface top_row rows above it) and, when
// only_nearest, only its four nearest neighbours (a particle alone in a splash).
double lattice_lambda(int top_row, bool only_nearest = false) {
  const double dp = 0.01;
  const WendlandC2Kernel kernel(2.0 * dp);
  double m00 = 0, m01 = 0, m10 = 0, m11 = 0;
  for (int a = -5; a <= 5; ++a)
    for (int b = -5; b <= top_row; ++b) {
      if ((a == 0 && b == 0) || (only_nearest && std::abs(a) + std::abs(b) != 1)) continue;
      const double rx = -a * dp, rz = -b * dp;  // r_ij = r_i - r_j
      const double r = std::hypot(rx, rz);
      const double factor = kernel.gradient_factor(r);
      const MomentTerm t = correction_moment_term(dp * dp, rx, rz, factor * rx, factor * rz);
      m00 += t.m00, m01 += t.m01, m10 += t.m10, m11 += t.m11;
    }
  return moment_smallest_eigenvalue(m00, m01, m10, m11);
}

}  // namespace

TEST_CASE("Shifting bands: the moment matrix's eigenvalue finds the free surface of a lattice", "[shifting]") {
  const ShiftingParameters s;
  const double inside = lattice_lambda(5), below_surface = lattice_lambda(1), on_surface = lattice_lambda(0);
  const double splash = lattice_lambda(5, true);
  std::printf("lambda_min: full support %.4f, a row under the surface %.4f, on it %.4f, 4 neighbours %.4f\n",
              inside, below_surface, on_surface, splash);
  CHECK(inside == Approx(1.0).margin(0.01));  // the kernel's moment is the identity in a full support
  CHECK(shift_band(s, inside, false) == ShiftBand::interior);
  CHECK(shift_band(s, inside, true) == ShiftBand::near_surface);  // a surface particle in its support
  CHECK(shift_band(s, below_surface, false) == ShiftBand::near_surface);
  CHECK(on_surface == Approx(0.5).margin(0.05));  // half a support
  CHECK(shift_band(s, on_surface, false) == ShiftBand::surface);
  CHECK(shift_band(s, splash, false) == ShiftBand::splash);
}

TEST_CASE("Shifting bands: on and next to the free surface only the part along it stays", "[shifting]") {
  const Vec normal = Vec(0.6, 0.8);  // outward unit normal of a tilted surface
  const Vec along(-0.8, 0.6);
  const Vec shift = 3e-4 * normal + 2e-4 * along;
  CHECK((band_shift(ShiftBand::interior, shift, normal) - shift).norm() == 0.0);
  for (ShiftBand band : {ShiftBand::surface, ShiftBand::near_surface}) {
    const Vec kept = band_shift(band, shift, normal);
    CHECK(std::abs(kept.dot(normal)) < 1e-18);                  // the surface stays where it is
    CHECK(kept.dot(along) == Approx(2e-4).epsilon(1e-12));    // its particles still spread along it
  }
  CHECK(band_shift(ShiftBand::splash, shift, normal).norm() == 0.0);
}

TEST_CASE("Shifting wall gap: a particle nearer a boundary particle than the gap does not shift", "[shifting]") {
  ShiftingParameters s;
  const double dp = 0.01, h = 2.0 * dp, speed = 0.5, dt = 4e-4;
  const double gx = -30.0, gz = 12.0;  // a weighted gradient sum, 1/m
  const Vec free = shifting_displacement(s, h, speed, dt, dp, gx, gz);
  std::printf("shift without a wall gap: (%.3e, %.3e) m\n", free.x(), free.y());
  REQUIRE(free.norm() > 0.0);
  CHECK((shifting_displacement(s, h, speed, dt, dp, gx, gz, 0.5 * dp) - free).norm() == 0.0);  // gap 0: all shift
  s.wall_gap = 2.5 * dp;  // the two rows next to a wall hold still
  CHECK(shifting_displacement(s, h, speed, dt, dp, gx, gz, 1.0 * dp).norm() == 0.0);
  CHECK(shifting_displacement(s, h, speed, dt, dp, gx, gz, 2.0 * dp).norm() == 0.0);
  CHECK((shifting_displacement(s, h, speed, dt, dp, gx, gz, 3.0 * dp) - free).norm() == 0.0);
  CHECK((shifting_displacement(s, h, speed, dt, dp, gx, gz) - free).norm() == 0.0);  // no wall in reach
}
