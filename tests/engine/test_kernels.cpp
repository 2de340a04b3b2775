// Tier 1: kernel invariants (normalisation on a lattice, derivative, compact support).
#include "engine/sph/kernels.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

using namespace flumelab;

namespace {

template <class Kernel>
double lattice_sum(const Kernel& kernel, double dp, const Vec& offset) {
  double sum = 0.0;
  const int reach = static_cast<int>(kernel.support / dp) + 2;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const Vec r = Vec(i * dp, j * dp) - offset;
      sum += kernel.value(r.norm()) * dp * dp;
    }
  return sum;
}

// h/dp values and the largest |sum W V - 1| allowed: 1e-3 where the lattice quadrature resolves
// the kernel (Wendland C2 needs h/dp >= 2.15 for that; at the default 2.0 it is 1.2e-3).
template <class Kernel>
void check_kernel(const char* name, const std::vector<std::pair<double, double>>& cases) {
  const double dp = 0.01;
  for (const auto& [coefh, tolerance] : cases) {
    const Kernel kernel(coefh * dp);
    double worst = 0.0;
    for (const Vec& offset : {Vec(0, 0), Vec(0.3 * dp, 0.1 * dp), Vec(0.5 * dp, 0.5 * dp)})
      worst = std::max(worst, std::abs(lattice_sum(kernel, dp, offset) - 1.0));
    std::printf("%s h/dp = %.1f: max |sum W V - 1| = %.2e\n", name, coefh, worst);
    REQUIRE(worst < tolerance);
    // dW/dr by central differences, and zero outside the support.
    for (double r : {0.1, 0.5, 1.0, 1.5, 1.9}) {
      const double e = 1e-7 * kernel.h;
      const double fd = (kernel.value(r * kernel.h + e) - kernel.value(r * kernel.h - e)) / (2 * e);
      REQUIRE(kernel.derivative(r * kernel.h) == Approx(fd).epsilon(1e-6));
    }
    REQUIRE(kernel.value(kernel.support) == 0.0);
    REQUIRE(kernel.value(1.01 * kernel.support) == 0.0);
    REQUIRE(kernel.derivative(kernel.support) == 0.0);
  }
}

}  // namespace

TEST_CASE("Wendland C2 kernel is normalised on a lattice", "[kernel]") {
  check_kernel<WendlandC2Kernel>("Wendland C2", {{1.3, 2e-2}, {1.5, 1e-2}, {2.0, 1.5e-3}, {2.2, 1e-3}, {2.5, 1e-3}});
}

TEST_CASE("Wendland C4 kernel is normalised on a lattice", "[kernel]") {
  check_kernel<WendlandC4Kernel>("Wendland C4", {{2.0, 1.5e-3}, {2.2, 1e-3}, {2.5, 1e-3}});
}

TEST_CASE("Cubic spline kernel is normalised on a lattice", "[kernel]") {
  check_kernel<CubicSplineKernel>("cubic spline", {{1.3, 1.5e-3}, {1.5, 5e-3}, {2.0, 1e-3}, {2.5, 1e-3}});
}

TEST_CASE("Kernel gradient is antisymmetric and points from i to j", "[kernel]") {
  const WendlandC2Kernel kernel(0.013);
  const Vec r_ij(0.004, -0.007);
  const Vec g_ij = kernel_gradient(kernel, r_ij, r_ij.norm());
  const Vec g_ji = kernel_gradient(kernel, Vec(-r_ij), r_ij.norm());
  REQUIRE((g_ij + g_ji).norm() == 0.0);
  REQUIRE(g_ij.dot(-r_ij) > 0.0);  // towards j
  REQUIRE(kernel_gradient(kernel, Vec::Zero(), 0.0).norm() == 0.0);
}
