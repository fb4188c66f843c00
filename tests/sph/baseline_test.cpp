// Baseline fields: projected gravity and max principal curvature directions.

#include <gtest/gtest.h>

#include <cmath>

#include "hatch/geometry/triangle_index.h"
#include "hatch/sph/solver.h"
#include "support/mesh_suite.h"
#include "sph_fixtures.h"

using namespace hatch;

TEST(ProjectedGravity, IsTangentAndCompletesGravity) {
  const TriangleSoup sphere = test::icosphere(3);
  const TriangleIndex surface(sphere);
  ParticleSet p = test::vertexParticles(sphere, surface);
  const Vec3 g = Vec3(1, -2, 0.5).normalized();
  computeProjectedGravityField(p, g);
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p.velocity[i].dot(p.normal[i]), 0.0, 1e-14);
    EXPECT_LT((p.velocity[i] + g.dot(p.normal[i]) * p.normal[i] - g).norm(), 1e-14);
  }
}

TEST(CurvatureField, FollowsTheTubeCirclesOfATorus) {
  // Torus around y: the larger principal curvature (1/r = 2.9) is along the minor circles.
  const TriangleSoup torus = test::torus(1.0, 0.35, 64, 32);
  const TriangleIndex surface(torus);
  ParticleSet p = test::vertexParticles(torus, surface);
  computeCurvatureField(p, torus);
  double sum = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const Vec3 around = Vec3::UnitY().cross(Vec3(x.x(), 0, x.z())).normalized();  // major circle
    const Vec3 tube = p.normal[i].cross(around).normalized();                      // minor circle
    ASSERT_NEAR(p.velocity[i].norm(), 1.0, 1e-9);
    EXPECT_NEAR(p.velocity[i].dot(p.normal[i]), 0.0, 1e-9);
    sum += std::abs(p.velocity[i].dot(tube));
  }
  EXPECT_GT(sum / p.size(), 0.95);
}

TEST(CurvatureField, WorksOnSoupsAndStaysFiniteOnNonManifoldInput) {
  // A soup is welded first, so it gives the same field as the mesh; a fin or
  // flipped faces degrade it (documented) but never produce NaN.
  for (const TriangleSoup& soup : {test::toSoup(test::torus()), test::nonManifold()}) {
    const TriangleIndex surface(soup);
    ParticleSet p = test::vertexParticles(soup, surface);
    computeCurvatureField(p, soup);
    int unit = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      ASSERT_TRUE(p.velocity[i].allFinite());
      EXPECT_NEAR(p.velocity[i].dot(p.normal[i]), 0.0, 1e-9);
      if (std::abs(p.velocity[i].norm() - 1.0) < 1e-9) ++unit;
    }
    EXPECT_GT(unit, static_cast<int>(0.9 * p.size()));
  }
}
