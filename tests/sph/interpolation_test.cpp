// SPH particle approximations (paper section 3) on sampled surfaces with the 2D
// surface normalisation: the Shepard sum is ~1 and a linear field is reproduced.

#include <gtest/gtest.h>

#include <algorithm>

#include "hatch/geometry/triangle_index.h"
#include "hatch/sph/kernel.h"
#include "support/mesh_suite.h"
#include "sph_fixtures.h"

using namespace hatch;

namespace {

// sum_j f_j W(x_i - x_j) m_j / rho_j with rho_j = rho0 = 1, self included (brute force).
template <class F>
double interpolate(const ParticleSet& p, const Kernel& k, size_t i, F f) {
  double sum = 0.0;
  for (size_t j = 0; j < p.size(); ++j) sum += f(j) * k.value((p.position[i] - p.position[j]).norm()) * p.mass[j];
  return sum;
}

}  // namespace

TEST(Interpolation, ShepardSumIsNearOneOnASphere) {
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet p = test::vertexParticles(sphere, surface);
  ASSERT_EQ(p.size(), 2562u);
  for (KernelType type : {KernelType::M5, KernelType::Liu}) {
    const Kernel k(type, 1.3 * p.spacing, 2);
    double sum = 0.0, lo = 1e9, hi = -1e9;
    for (size_t i = 0; i < p.size(); ++i) {
      const double s = interpolate(p, k, i, [](size_t) { return 1.0; });
      sum += s;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const double mean = sum / p.size();
    EXPECT_NEAR(mean, 1.0, 0.02) << "kernel " << int(type);
    EXPECT_GT(lo, 0.9);
    EXPECT_LT(hi, 1.1);
  }
}

TEST(Interpolation, ThreeDimensionalConstantIsWrongOnASurface) {
  // SPH-NOTES: with the 3D constant the Shepard sum scales with 1/h; the 2D one does not.
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet p = test::vertexParticles(sphere, surface);
  const Kernel k3(KernelType::M5, 1.3 * p.spacing, 3);
  const double s = interpolate(p, k3, 0, [](size_t) { return 1.0; });
  EXPECT_GT(s, 3.0);
}

TEST(Interpolation, LinearFieldOnAFlatPatchAwayFromTheBoundary) {
  const TriangleSoup patch = test::flatPatch(40);
  const TriangleIndex surface(patch);
  const ParticleSet p = test::vertexParticles(patch, surface);
  auto field = [&](size_t j) { return 2.0 * p.position[j].x() - 3.0 * p.position[j].y() + 1.0; };
  for (KernelType type : {KernelType::M5, KernelType::Liu}) {
    const Kernel k(type, 1.3 * p.spacing, 2);
    double worst = 0.0;
    int interior = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.position[i];
      if (std::max(std::abs(x.x()), std::abs(x.y())) > 1.0 - 1.2 * k.support()) continue;
      ++interior;
      worst = std::max(worst, std::abs(interpolate(p, k, i, field) - field(i)));
    }
    EXPECT_GT(interior, 900);
    // The field spans [-4, 6]: M5 within 0.05% of the range, Liu (not a spline) within 0.2%.
    EXPECT_LT(worst, type == KernelType::M5 ? 0.005 : 0.02) << "kernel " << int(type);
  }
}
