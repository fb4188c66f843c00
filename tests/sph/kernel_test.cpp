// Kernel properties: normalisation in 1D/2D/3D, derivative and gradient against
// finite differences, compact support, continuity of the M5 pieces.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hatch/core/error.h"
#include "hatch/sph/kernel.h"

using namespace hatch;

namespace {

// Composite Simpson of the radial integral of W over all of R^dim.
double integrate(const Kernel& k) {
  const int m = 20000;
  const double b = k.support(), dr = b / m;
  auto f = [&](double r) {
    const double w = k.value(r);
    if (k.dimension() == 1) return 2.0 * w;
    if (k.dimension() == 2) return 2.0 * std::numbers::pi * r * w;
    return 4.0 * std::numbers::pi * r * r * w;
  };
  double sum = f(0.0) + f(b);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * dr);
  return sum * dr / 3.0;
}

const KernelType kTypes[] = {KernelType::M5, KernelType::Liu};

}  // namespace

TEST(Kernel, IntegratesToOneInEveryDimension) {
  for (KernelType type : kTypes)
    for (int dim = 1; dim <= 3; ++dim)
      for (double h : {0.01, 0.7, 3.0}) {
        const Kernel k(type, h, dim);
        EXPECT_NEAR(integrate(k), 1.0, 1e-9) << "type " << int(type) << " dim " << dim << " h " << h;
      }
}

TEST(Kernel, SupportRadius) {
  EXPECT_DOUBLE_EQ(Kernel(KernelType::M5, 0.4).support(), 1.0);
  EXPECT_DOUBLE_EQ(Kernel(KernelType::Liu, 0.4).support(), 0.8);
  for (KernelType type : kTypes) {
    const Kernel k(type, 0.4);
    EXPECT_EQ(k.value(k.support()), 0.0);
    EXPECT_EQ(k.value(1.5 * k.support()), 0.0);
    EXPECT_EQ(k.derivative(k.support() * 1.01), 0.0);
    EXPECT_GT(k.value(0.0), 0.0);
    // Close to the edge the value goes smoothly to 0 (M5 as (2.5-q)^4, Liu as (2-R)^2).
    EXPECT_LT(std::abs(k.value(0.999 * k.support())), 1e-5 * k.value(0.0));
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  for (KernelType type : kTypes)
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(type, 0.8, dim);
      double scale = 0.0;
      for (int i = 0; i <= 1000; ++i) scale = std::max(scale, std::abs(k.derivative(i * k.support() / 1000)));
      for (int i = 1; i < 400; ++i) {
        const double r = i * k.support() / 400.0, e = 1e-6;
        const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
        EXPECT_NEAR(k.derivative(r), fd, 1e-6 * scale) << "r " << r;
      }
    }
}

TEST(Kernel, GradientMatchesNumericalGradient) {
  for (KernelType type : kTypes) {
    const Kernel k(type, 0.5, 2);
    const Vec3 samples[] = {{0.1, 0.2, -0.05}, {-0.6, 0.3, 0.2}, {0.01, -0.02, 0.9}, {0.7, 0.2, 0.1}};
    for (const Vec3& x : samples) {
      Vec3 fd;
      for (int d = 0; d < 3; ++d) {
        Vec3 e = Vec3::Zero();
        e[d] = 1e-6;
        fd[d] = (k.value((x + e).norm()) - k.value((x - e).norm())) / 2e-6;
      }
      EXPECT_LT((k.gradient(x) - fd).norm(), 1e-6 * std::max(1.0, fd.norm()));
      // Antisymmetric: grad_i W(x_ij) = -grad_j W(x_ji).
      EXPECT_LT((k.gradient(x) + k.gradient(-x)).norm(), 1e-15);
    }
    EXPECT_EQ(k.gradient(Vec3::Zero()).norm(), 0.0);
  }
}

TEST(Kernel, M5IsContinuousAcrossItsPieces) {
  const Kernel k(KernelType::M5, 1.0, 2);
  for (double b : {0.5, 1.5, 2.5}) {
    EXPECT_NEAR(k.value(b - 1e-9), k.value(b + 1e-9), 1e-8);
    EXPECT_NEAR(k.derivative(b - 1e-9), k.derivative(b + 1e-9), 1e-7);
  }
  // Monotone decreasing on the support.
  for (int i = 1; i <= 250; ++i) EXPECT_LE(k.derivative(i * 0.01), 0.0);
}

TEST(Kernel, RejectsInvalidArguments) {
  EXPECT_THROW(Kernel(KernelType::M5, 0.0), Error);
  EXPECT_THROW(Kernel(KernelType::M5, -1.0), Error);
  EXPECT_THROW(Kernel(KernelType::Liu, 1.0, 4), Error);
  try {
    Kernel(KernelType::M5, std::nan(""));
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
  }
}
