// Smoothing kernels in 2D: Wendland C2 and C4 (Wendland 1995; Dehnen & Aly 2012) and the cubic B-spline
// (Monaghan & Lattanzio 1985).
#pragma once
#include "engine/sph/types.hpp"

#include <cmath>

namespace flumelab {

// W(r) = alpha_d (1 - q/2)^4 (2q + 1), q = r/h, support 2h, alpha_d = 7 / (4 pi h^2).
struct WendlandC2Kernel {
  Real h;
  Real support;
  Real factor;
  Real inverse_h;
  Real gradient_scale;  // -5 factor / h^2
  explicit WendlandC2Kernel(Real smoothing_length)
      : h(smoothing_length), support(2.0 * smoothing_length),
        factor(7.0 / (4.0 * M_PI * smoothing_length * smoothing_length)), inverse_h(1.0 / smoothing_length),
        gradient_scale(-5.0 * factor / (smoothing_length * smoothing_length)) {}
  Real value(Real r) const {
    const Real q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    const Real a2 = a * a;
    return factor * a2 * a2 * (2.0 * q + 1.0);
  }
  // dW/dr (negative inside the support).
  Real derivative(Real r) const {
    const Real q = r / h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    return -5.0 * factor * q * a * a * a / h;
  }
  // (dW/dr) / r, so that grad_i W = gradient_factor(r) r_ij without dividing by r.
  Real gradient_factor(Real r) const {
    const Real q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    return gradient_scale * a * a * a;
  }
};

// W(r) = alpha_d (1 - q/2)^6 (35 q^2 / 12 + 3 q + 1), q = r/h, support 2h, alpha_d = 9 / (4 pi h^2):
// smoother than C2 and steadier against pairing with many neighbours (Dehnen & Aly 2012).
struct WendlandC4Kernel {
  Real h;
  Real support;
  Real factor;
  Real inverse_h;
  Real gradient_scale;  // -(7/3) factor / h^2
  explicit WendlandC4Kernel(Real smoothing_length)
      : h(smoothing_length), support(2.0 * smoothing_length),
        factor(9.0 / (4.0 * M_PI * smoothing_length * smoothing_length)), inverse_h(1.0 / smoothing_length),
        gradient_scale(-(7.0 / 3.0) * factor / (smoothing_length * smoothing_length)) {}
  Real value(Real r) const {
    const Real q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    const Real a2 = a * a;
    return factor * a2 * a2 * a2 * ((35.0 / 12.0) * q * q + 3.0 * q + 1.0);
  }
  Real derivative(Real r) const {
    const Real q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    const Real a2 = a * a;
    return -(7.0 / 3.0) * factor * a2 * a2 * a * q * (2.0 + 5.0 * q) / h;
  }
  Real gradient_factor(Real r) const {
    const Real q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    const Real a2 = a * a;
    return gradient_scale * a2 * a2 * a * (2.0 + 5.0 * q);
  }
};

// Cubic B-spline, support 2h, alpha_d = 10 / (7 pi h^2).
struct CubicSplineKernel {
  Real h;
  Real support;
  Real factor;
  explicit CubicSplineKernel(Real smoothing_length)
      : h(smoothing_length), support(2.0 * smoothing_length),
        factor(10.0 / (7.0 * M_PI * smoothing_length * smoothing_length)) {}
  Real value(Real r) const {
    const Real q = r / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return factor * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const Real b = 2.0 - q;
    return factor * 0.25 * b * b * b;
  }
  Real derivative(Real r) const {
    const Real q = r / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return factor * (-3.0 * q + 2.25 * q * q) / h;
    const Real b = 2.0 - q;
    return -factor * 0.75 * b * b / h;
  }
  Real gradient_factor(Real r) const {
    const Real q = r / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return factor * (-3.0 + 2.25 * q) / (h * h);
    const Real b = 2.0 - q;
    return -factor * 0.75 * b * b / (h * r);
  }
};

// Gradient of W with respect to r_i for the pair separation r_ij = r_i - r_j.
template <class Kernel>
inline Vec kernel_gradient(const Kernel& kernel, const Vec& r_ij, Real distance) {
  return kernel.gradient_factor(distance) * r_ij;
}

}  // namespace flumelab
