// The solver on particles from the real seeding stage, over the whole mesh suite
// (soups, non-manifold, shipped models) and the shared dragon / wuson models.

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/load.h"
#include "hatch/seed/seed.h"
#include "hatch/sph/solver.h"
#include "support/mesh_suite.h"

using namespace hatch;

namespace {

struct Outcome {
  double meanAbsCos = 0;  // vs projected gravity where |g_tan| > 0.2 |g|
  int lost = 0;           // non-finite, off the surface or without a triangle
};

Outcome runSeeded(const TriangleSoup& soup, int particles) {
  const TriangleIndex surface(soup);
  SeedParams sp;
  sp.particles = particles;
  const ParticleSet in = seedParticles(soup, surface, sp);
  SphParams params;
  params.gravityDirection = Vec3(0.3, -0.4, -1).normalized();
  SphSolver solver(in, surface, params);
  solver.run();
  const ParticleSet& out = solver.particles();
  EXPECT_EQ(out.size(), in.size());
  Vec3 lo = in.position[0], hi = in.position[0];
  for (const Vec3& x : in.position) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double R = 0.5 * (hi - lo).norm();
  Outcome o;
  double sum = 0;
  int counted = 0;
  const Vec3 g = params.gravityDirection;
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3& x = out.position[i];
    if (!x.allFinite() || !out.velocity[i].allFinite() || out.triangle[i] < 0 ||
        surface.closest(x).distance > 1e-6 * R) {
      ++o.lost;
      continue;
    }
    const Vec3 gt = g - g.dot(out.normal[i]) * out.normal[i];
    if (gt.norm() < 0.2 || out.velocity[i].norm() == 0) continue;
    sum += std::abs(out.velocity[i].dot(gt)) / (gt.norm() * out.velocity[i].norm());
    ++counted;
  }
  o.meanAbsCos = counted ? sum / counted : 0;
  return o;
}

}  // namespace

TEST(SeededSolver, WholeMeshSuite) {
  for (const test::NamedMesh& m : test::meshSuite()) {
    SCOPED_TRACE(m.name);
    const Outcome o = runSeeded(m.soup, 3000);
    EXPECT_EQ(o.lost, 0);
    EXPECT_GT(o.meanAbsCos, 0.85);
    RecordProperty(m.name + "_meanAbsCos", std::to_string(o.meanAbsCos));
  }
}

TEST(SeededSolver, SharedNonManifoldAndSoupModels) {
  for (const char* file : {"dragon_nonmanifold.ply", "wuson_soup.ply"}) {
    SCOPED_TRACE(file);
    // wuson ships in data/; the dragon is research-licensed and only in ../shared/data when present.
    std::string path = test::dataPath(file);
    if (path.empty()) path = test::sharedDataPath(file);
    if (path.empty()) {
      std::printf("[ skipped ] %s not found\n", file);
      continue;
    }
    const Outcome o = runSeeded(loadMesh(path), 15000);
    EXPECT_EQ(o.lost, 0);
    EXPECT_GT(o.meanAbsCos, 0.85);
  }
}

TEST(SeededSolver, GeneratedSoupAndNonManifoldFixtures) {
  for (const TriangleSoup& soup : {test::nonManifold(), test::toSoup(test::icosphere(3))}) {
    const Outcome o = runSeeded(soup, 5000);
    EXPECT_EQ(o.lost, 0);
    EXPECT_GT(o.meanAbsCos, 0.9);
  }
}
