#pragma once
// SPH smoothing kernels W(r, h) and their radial derivatives (paper section 3,
// footnote 1: "a piecewise quartic smoothing kernel [9]").
//
// A small value type: the smoothing length lives in the object, never in a global,
// so solvers with different h coexist. Units: r and h in model units, W in
// 1/length^dim, dW/dr in 1/length^(dim+1).
//
// - M5: Morris (1996) quartic spline, support 2.5 h, q = r/h,
//   W = s/h^d [ (2.5-q)^4 - 5 (1.5-q)^4 + 10 (0.5-q)^4 ], each term only while positive,
//   s = 1/24 (1D), 96/(1199 pi) (2D), 1/(20 pi) (3D).
// - Liu: Liu, Liu & Lam (2003) quartic, support 2 h, R = r/h,
//   W = a_d (2/3 - 9/8 R^2 + 19/24 R^3 - 5/32 R^4), a_d = 1/h, 15/(7 pi h^2), 315/(208 pi h^3).
//   Slightly negative for 1.696 < R < 2 (a property of the published kernel).
//
// Particles sample a 2D surface, so the default dimension is 2 (SPH-NOTES,
// "Normalisation on a surface"): with mass = rho0 x area the Shepard sum is ~1.

#include <cmath>

#include "hatch/core/types.h"
#include "hatch/sph/solver.h"

namespace hatch {

class Kernel {
 public:
  // h > 0 (model units), dim in {1, 2, 3}. Throws Error(Usage) otherwise.
  Kernel(KernelType type, double h, int dim = 2);

  KernelType type() const { return type_; }
  int dimension() const { return dim_; }
  double h() const { return h_; }
  // Radius beyond which W and dW/dr are exactly zero (2.5 h for M5, 2 h for Liu).
  double support() const { return support_; }

  // W(r) for r >= 0; zero for r >= support().
  double value(double r) const {
    const double q = r * invH_;
    if (type_ == KernelType::M5) {
      if (q >= 2.5) return 0.0;
      double a = 2.5 - q, w = a * a * a * a;
      if (q < 1.5) { const double b = 1.5 - q; w -= 5.0 * b * b * b * b; }
      if (q < 0.5) { const double c = 0.5 - q; w += 10.0 * c * c * c * c; }
      return norm_ * w;
    }
    if (q >= 2.0) return 0.0;
    const double q2 = q * q;
    return norm_ * (2.0 / 3.0 - 9.0 / 8.0 * q2 + 19.0 / 24.0 * q2 * q - 5.0 / 32.0 * q2 * q2);
  }

  // dW/dr at r >= 0 (<= 0 inside the support for M5); zero for r >= support().
  double derivative(double r) const {
    const double q = r * invH_;
    if (type_ == KernelType::M5) {
      if (q >= 2.5) return 0.0;
      double a = 2.5 - q, d = -4.0 * a * a * a;
      if (q < 1.5) { const double b = 1.5 - q; d += 20.0 * b * b * b; }
      if (q < 0.5) { const double c = 0.5 - q; d -= 40.0 * c * c * c; }
      return norm_ * invH_ * d;
    }
    if (q >= 2.0) return 0.0;
    return norm_ * invH_ * (-9.0 / 4.0 * q + 19.0 / 8.0 * q * q - 5.0 / 8.0 * q * q * q);
  }

  // Gradient with respect to x_i of W(|x_ij|), x_ij = x_i - x_j: dW/dr x_ij / r
  // (zero at r = 0 and outside the support).
  Vec3 gradient(const Vec3& xij) const {
    const double r = xij.norm();
    if (r <= 0.0) return Vec3::Zero();
    return (derivative(r) / r) * xij;
  }

 private:
  KernelType type_;
  int dim_;
  double h_, invH_, support_, norm_;  // norm_ = s / h^dim (M5) or a_d (Liu)
};

}  // namespace hatch
