// Smoothing kernel constants: Morris (1996) M5 quartic spline and the Liu, Liu & Lam
// (2003) quartic (paper section 3, footnote 1; SPH-NOTES, "piecewise quartic").

#include "hatch/sph/kernel.h"

#include <numbers>
#include <string>

#include "hatch/core/error.h"

namespace hatch {

namespace {

// Normalisation constant before the 1/h^dim factor.
double kernelConstant(KernelType type, int dim) {
  constexpr double pi = std::numbers::pi;
  if (type == KernelType::M5) {
    if (dim == 1) return 1.0 / 24.0;
    if (dim == 2) return 96.0 / (1199.0 * pi);
    return 1.0 / (20.0 * pi);
  }
  if (dim == 1) return 1.0;
  if (dim == 2) return 15.0 / (7.0 * pi);
  return 315.0 / (208.0 * pi);
}

}  // namespace

Kernel::Kernel(KernelType type, double h, int dim) : type_(type), dim_(dim), h_(h) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw Error(Error::Kind::Usage, "",
                "SPH kernel: smoothing length must be positive and finite, got " + std::to_string(h));
  if (dim < 1 || dim > 3)
    throw Error(Error::Kind::Usage, "", "SPH kernel: dimension must be 1, 2 or 3, got " + std::to_string(dim));
  invH_ = 1.0 / h;
  support_ = (type == KernelType::M5 ? 2.5 : 2.0) * h;
  norm_ = kernelConstant(type, dim) * std::pow(invH_, dim);
}

}  // namespace hatch
