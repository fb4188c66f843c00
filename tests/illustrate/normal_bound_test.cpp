// NormalBound (src/illustrate/normal_bound.h): its tone bounds hold for the smoothed
// normal CrossField::normalAt computes, and they bound often enough to matter.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

#include "hatch/illustrate/cross_field.h"
#include "hatch/illustrate/tone.h"
#include "hatch/mesh/weld.h"
#include "illustrate/normal_bound.h"
#include "mesh_suite.h"
#include "scene.h"

namespace hatch::test {
namespace {

TEST(NormalBound, BoundsTheSmoothedNormalsToneOverTheSuite) {
  const Vec3 views[] = {Vec3(0, 0, -1), Vec3(0.6, -0.3, 0.74).normalized(), Vec3(-1, 1, 1).normalized()};
  const Vec3 lights[] = {Vec3(0.2, 0.3, -1).normalized(), Vec3(1, -1, 0.5).normalized()};
  int bounded = 0, tried = 0;  // at the finest cells
  for (const NamedMesh& m : meshSuite()) {
    SCOPED_TRACE(m.name);
    const TriangleIndex index(m.soup);
    const ParticleSet ps = sampleParticles(m.soup, index, 3000, Vec3(0.3, -0.2, -1.0).normalized());
    ASSERT_GT(ps.size(), 100u);
    const double spacing = ps.spacing > 0.0 ? ps.spacing : 0.02 * computeBounds(m.soup).diagonal();
    for (double cell : {0.5, 1.5, 3.0}) {
      const CrossField field(ps, index, NormalSource::Triangle, 12, true);
      detail::NormalBound bound(field, cell * spacing);
      std::mt19937_64 rng(11);
      std::uniform_int_distribution<int> tri(0, static_cast<int>(m.soup.triangles.size()) - 1);
      std::uniform_real_distribution<double> uni(0.0, 1.0);
      for (int k = 0; k < 3000; ++k) {
        const Tri& f = m.soup.triangles[tri(rng)];
        double a = uni(rng), b = uni(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vec3 p = m.soup.positions[f[0]] + a * (m.soup.positions[f[1]] - m.soup.positions[f[0]]) +
                       b * (m.soup.positions[f[2]] - m.soup.positions[f[0]]);
        const SurfacePoint sp = index.closest(p);
        const Vec3 n = field.normalAt(sp.position, sp.triangle);
        const Vec3& view = views[k % 3];
        const Vec3* light = k % 4 == 0 ? nullptr : &lights[k % 2];
        tried += cell == 0.5;
        detail::ToneBound tb;
        if (!bound.toneBound(sp.position, index.normal(sp.triangle), view, light, tb)) continue;
        bounded += cell == 0.5;
        const Vec3 facing = orientTowardViewer(n, view);
        const double viewCos = viewCosine(view, facing);
        ASSERT_GE(viewCos, tb.view) << "point " << k;
        ASSERT_GE(light ? viewCosine(*light, facing) : viewCos, tb.light) << "point " << k;
        ASSERT_LE(tb.view, 1.0);
      }
    }
  }
  EXPECT_GT(bounded, tried / 5);  // about half the surface faces each view
}

TEST(NormalBound, WithoutSmoothingTheBoundIsTheTrianglesTone) {
  const TriangleSoup soup = icosphere(3);
  const TriangleIndex index(soup);
  const ParticleSet ps = sampleParticles(soup, index, 2000, Vec3(0, -1, 0));
  const CrossField field(ps, index, NormalSource::Triangle, 12, false);
  detail::NormalBound bound(field, 0.05);
  const Vec3 view(0, 0, -1);
  for (int t = 0; t < static_cast<int>(soup.triangles.size()); ++t) {
    const Vec3 nt = index.normal(t);
    detail::ToneBound tb;
    const bool facing = -view.dot(nt) > 1e-6;
    ASSERT_EQ(bound.toneBound(soup.positions[soup.triangles[t][0]], nt, view, nullptr, tb), facing);
    if (facing) {
      EXPECT_NEAR(tb.view, viewCosine(view, nt), 1e-8);
    }
  }
}

}  // namespace
}  // namespace hatch::test
