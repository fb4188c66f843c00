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

#include <algorithm>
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
  // The constant in front of the polynomial: W = normalisation() poly(r / h)
  // (s / h^dim for M5, a_d for Liu).
  double normalisation() const { return norm_; }

  // W(r) for r >= 0; zero for r >= support(). Branch-free (each piece clamped at zero),
  // so the SPH loops stay free of unpredictable branches.
  double value(double r) const {
    return type_ == KernelType::M5 ? valueOf<KernelType::M5>(r) : valueOf<KernelType::Liu>(r);
  }
  // value(r) for a kernel type known at compile time (lets the SPH pair loops vectorise).
  template <KernelType T>
  double valueOf(double r) const {
    const double q = r * invH_;
    if constexpr (T == KernelType::M5) {
      const double a = clampZero(2.5 - q), b = clampZero(1.5 - q), c = clampZero(0.5 - q);
      const double a2 = a * a, b2 = b * b, c2 = c * c;
      return norm_ * (a2 * a2 - 5.0 * (b2 * b2) + 10.0 * (c2 * c2));
    } else {
      // (2/3 - 9/8 R^2 + 19/24 R^3 - 5/32 R^4) factored as (2-R)^2 (16 + 16R - 15R^2) / 96: exactly 0 at R = 2.
      const double R = 2.0 < q ? 2.0 : q, t = 2.0 - R;
      return norm_ * (t * t * (16.0 + R * (16.0 - 15.0 * R)) * (1.0 / 96.0));
    }
  }

  // dW/dr at r >= 0 (<= 0 inside the support for M5; 0 at r = 0); zero for r >= support().
  double derivative(double r) const {
    return type_ == KernelType::M5 ? derivativeOf<KernelType::M5>(r) : derivativeOf<KernelType::Liu>(r);
  }
  template <KernelType T>
  double derivativeOf(double r) const {
    const double q = r * invH_;
    if constexpr (T == KernelType::M5) {
      const double a = clampZero(2.5 - q), b = clampZero(1.5 - q), c = clampZero(0.5 - q);
      return norm_ * invH_ * (-4.0 * (a * a * a) + 20.0 * (b * b * b) - 40.0 * (c * c * c));
    } else {
      const double R = 2.0 < q ? 2.0 : q;
      return norm_ * invH_ * (R * (-9.0 / 4.0 + R * (19.0 / 8.0 - 5.0 / 8.0 * R)));  // 0 at R = 2
    }
  }

  // Gradient with respect to x_i of W(|x_ij|), x_ij = x_i - x_j: dW/dr x_ij / r
  // (zero at r = 0 and outside the support).
  Vec3 gradient(const Vec3& xij) const {
    const double r = xij.norm();
    if (r <= 0.0) return Vec3::Zero();
    return (derivative(r) / r) * xij;
  }

 private:
  // std::max(x, 0.0) written as a select so that loops over pairs vectorise.
  static double clampZero(double x) { return x < 0.0 ? 0.0 : x; }

  KernelType type_;
  int dim_;
  double h_, invH_, support_, norm_;  // norm_ = s / h^dim (M5) or a_d (Liu)
};

}  // namespace hatch
