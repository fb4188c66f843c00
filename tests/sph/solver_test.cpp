// SphSolver properties: rest state, agreement with projected gravity on a sphere,
// staying on the surface, divergence detection, thread independence, neighbour
// skin, robustness on soups and non-manifold input, sloshing on long runs.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/sph/solver.h"
#include "support/mesh_suite.h"
#include "sph_fixtures.h"

using namespace hatch;

namespace {

const Vec3 kView(0, 0, -1);  // looking along -z: gravity along the view

double boundingRadius(const ParticleSet& p) {
  Vec3 lo = p.position[0], hi = p.position[0];
  for (const Vec3& x : p.position) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  return 0.5 * (hi - lo).norm();
}

// Every particle finite, on the surface (1e-6 of the bounding radius), in the box,
// with a valid triangle, a unit normal and a tangential velocity.
void expectOnSurface(const ParticleSet& in, const ParticleSet& out, const TriangleIndex& surface) {
  ASSERT_EQ(out.size(), in.size());
  const double R = boundingRadius(in);
  Vec3 lo = in.position[0], hi = in.position[0];
  for (const Vec3& x : in.position) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  int off = 0, bad = 0, outside = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3& x = out.position[i];
    if (!x.allFinite() || !out.velocity[i].allFinite() || !std::isfinite(out.density[i])) { ++bad; continue; }
    if (surface.closest(x).distance > 1e-6 * R) ++off;
    if ((x.array() < lo.array() - 1e-9 * R).any() || (x.array() > hi.array() + 1e-9 * R).any()) ++outside;
    EXPECT_GE(out.triangle[i], 0);
    EXPECT_LT(out.triangle[i], static_cast<int>(surface.size()));
    if (out.normal[i].norm() > 0) {
      EXPECT_NEAR(out.velocity[i].dot(out.normal[i]), 0.0, 1e-9 * (1 + out.velocity[i].norm()));
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(off, 0);
  EXPECT_EQ(outside, 0);
}

// Mean |cos(v_tan, g - (g.n) n)| where |g - (g.n) n| > minFraction |g|.
double meanAbsCosine(const ParticleSet& p, const Vec3& g, double minFraction, int* counted = nullptr) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3 gt = g - g.dot(p.normal[i]) * p.normal[i];
    if (gt.norm() < minFraction * g.norm() || p.velocity[i].norm() == 0.0) continue;
    sum += std::abs(p.velocity[i].dot(gt)) / (p.velocity[i].norm() * gt.norm());
    ++n;
  }
  if (counted) *counted = n;
  return n ? sum / n : 0.0;
}

SphParams viewParams(int steps = 20) {
  SphParams params;
  params.steps = steps;
  params.gravityDirection = kView;
  return params;
}

}  // namespace

TEST(SphSolver, FlatPatchWithNormalGravityStaysAtRest) {
  const TriangleSoup patch = test::flatPatch(24);
  const TriangleIndex surface(patch);
  const ParticleSet in = test::vertexParticles(patch, surface);
  for (double gravity : {0.0, 1.0}) {  // g along -z is normal to the patch: no tangential force
    SphParams params = viewParams(50);
    params.gravity = gravity;
    SphSolver solver(in, surface, params);
    solver.run();
    const ParticleSet& out = solver.particles();
    double vmax = 0, moved = 0, drho = 0;
    for (size_t i = 0; i < out.size(); ++i) {
      vmax = std::max(vmax, out.velocity[i].norm());
      moved = std::max(moved, (out.position[i] - in.position[i]).norm());
      drho = std::max(drho, std::abs(out.density[i] - params.rho0));
    }
    EXPECT_LT(vmax, 1e-12);
    EXPECT_LT(moved, 1e-12);
    EXPECT_LT(drho, 1e-12);
    EXPECT_EQ(solver.report().steps, 50);
  }
}

TEST(SphSolver, FlatPatchConservesMomentumAndXsphSmooths) {
  // On a plane the tangent-plane gradients are antisymmetric, so the symmetric pressure
  // term (5) and XSPH exchange momentum pairwise: sum m v is conserved; XSPH averages
  // neighbouring velocities, so the velocity spread shrinks faster with it than without.
  // The pair terms are single precision (pair_terms.h): sum m v is conserved to float
  // rounding of the per-particle sums, ~1e-9 of sum m |v| here (a pair term that is not
  // antisymmetric would leave ~1e-3).
  const TriangleSoup patch = test::flatPatch(30);
  const TriangleIndex surface(patch);
  ParticleSet in = test::vertexParticles(patch, surface);
  unsigned state = 12345;
  auto uniform = [&]() { state = state * 1664525u + 1013904223u; return (state >> 8) / 16777216.0 - 0.5; };
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3& x = in.position[i];
    const bool inner = std::max(std::abs(x.x()), std::abs(x.y())) < 0.6;
    const Vec3 v(uniform(), uniform(), 0);
    in.velocity[i] = inner ? Vec3(0.05 * v) : Vec3(Vec3::Zero());
  }
  auto momentumAndSpread = [](const ParticleSet& p, Vec3& momentum) {
    momentum.setZero();
    double mass = 0;
    for (size_t i = 0; i < p.size(); ++i) { momentum += p.mass[i] * p.velocity[i]; mass += p.mass[i]; }
    double spread = 0;
    for (size_t i = 0; i < p.size(); ++i) spread += p.mass[i] * (p.velocity[i] - momentum / mass).squaredNorm();
    return spread;
  };
  Vec3 m0;
  const double spread0 = momentumAndSpread(in, m0);
  double scale = 0;  // sum m |v|
  for (size_t i = 0; i < in.size(); ++i) scale += in.mass[i] * in.velocity[i].norm();
  double spread[2];
  for (int withXsph = 0; withXsph < 2; ++withXsph) {
    SphParams params = viewParams(10);
    params.gravity = 0.0;
    params.soundSpeed = 1.0;  // |v| <= 0.035 c
    params.xsph = withXsph ? 0.5 : 0.0;
    SphSolver solver(in, surface, params);
    solver.run();
    Vec3 m1;
    spread[withXsph] = momentumAndSpread(solver.particles(), m1);
    EXPECT_LT((m1 - m0).norm(), 1e-7 * scale) << "xsph " << withXsph;
    std::printf("[ info ] xsph %d: momentum change %.3g of sum m|v|\n", withXsph, (m1 - m0).norm() / scale);
  }
  EXPECT_LT(spread[1], 0.5 * spread0);
  EXPECT_LT(spread[1], 0.7 * spread[0]);
}

TEST(SphSolver, SphereHeadOnFollowsProjectedGravity) {
  const TriangleSoup sphere = test::icosphere(5);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphSolver solver(in, surface, viewParams());
  solver.run();
  const ParticleSet& out = solver.particles();
  const SphReport r = solver.report();
  int counted = 0;
  const double mean = meanAbsCosine(out, kView, 0.2, &counted);
  EXPECT_GT(counted, static_cast<int>(0.8 * out.size()));
  EXPECT_GT(mean, 0.95);
  EXPECT_GT(r.alignment, 0.95);  // signed: the flow goes downhill
  EXPECT_FALSE(r.sloshing);
  // Continuity (3): v = g_tan t has surface divergence 2 |g| n_z / R, so after T = steps dt
  // the density at the poles has changed by |g| T^2 / R (pressure is still negligible).
  const double T = r.steps * r.dt, expected = r.gravity * T * T / 1.0;
  EXPECT_NEAR(r.maxDensityError, expected, 0.15 * expected);
  EXPECT_EQ(r.steps, 20);
  EXPECT_NEAR(r.smoothingLength, 1.3 * in.spacing, 1e-12);
  EXPECT_LE(r.dt, 0.25 * r.smoothingLength / r.soundSpeed * (1 + 1e-12));
  expectOnSurface(in, out, surface);
}

TEST(SphSolver, LiuKernelAlsoFollowsProjectedGravity) {
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphParams params = viewParams();
  params.kernel = KernelType::Liu;
  SphSolver solver(in, surface, params);
  solver.run();
  EXPECT_GT(meanAbsCosine(solver.particles(), kView, 0.2), 0.95);
  expectOnSurface(in, solver.particles(), surface);
}

TEST(SphSolver, TooLargeTimeStepThrowsNeverGarbage) {
  const TriangleSoup sphere = test::icosphere(3);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphSolver reference(in, surface, viewParams());
  const double dt0 = reference.report().dt;
  bool threw = false;
  for (double factor : {1.0, 3.0, 10.0, 30.0, 100.0, 1000.0}) {
    SphParams params = viewParams(100);
    params.dt = factor * dt0;
    params.soundSpeed = reference.report().soundSpeed;
    SphSolver solver(in, surface, params);
    try {
      solver.run();
      EXPECT_LT(factor, 1000.0) << "dt = 1000 x CFL must not pass";
      // Passed: the state must be sane and the field still the flow of gravity.
      expectOnSurface(in, solver.particles(), surface);
      EXPECT_LT(solver.report().maxDensityError, 2.0);
      EXPECT_GT(meanAbsCosine(solver.particles(), kView, 0.2), 0.8) << "dt = " << factor << " x CFL";
      if (factor == 1.0) {
        EXPECT_LT(solver.report().maxDensityError, 0.1);
      }
    } catch (const Error& e) {
      threw = true;
      EXPECT_EQ(e.kind(), Error::Kind::Runtime);
      EXPECT_NE(std::string(e.what()).find("SPH solver diverged at step"), std::string::npos) << e.what();
      EXPECT_GT(factor, 1.0) << e.what();
    }
  }
  EXPECT_TRUE(threw);
}

TEST(SphSolver, BitIdenticalForOneAndTwoThreads) {
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphParams params = viewParams(30);
  params.sphNormals = true;
  auto runWith = [&](int threads) {
    omp_set_num_threads(threads);
    SphSolver solver(in, surface, params);
    solver.run();
    return solver.particles();
  };
  const int saved = omp_get_max_threads();
  const ParticleSet a = runWith(1), b = runWith(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << i;
    ASSERT_EQ(a.density[i], b.density[i]) << i;
    ASSERT_EQ(a.pressure[i], b.pressure[i]) << i;
    ASSERT_EQ(a.triangle[i], b.triangle[i]) << i;
    ASSERT_EQ(a.sphNormal[i], b.sphNormal[i]) << i;
  }
}

TEST(SphSolver, NeighbourSkinGivesTheSameResultWithFewerRebuilds) {
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphParams everyStep = viewParams(40), skinned = viewParams(40);  // skinned: the default skin
  everyStep.neighbourSkin = 0.0;
  ASSERT_GT(skinned.neighbourSkin, 0.0);
  SphSolver a(in, surface, everyStep), b(in, surface, skinned);
  a.run();
  b.run();
  EXPECT_EQ(a.report().neighbourRebuilds, 40);
  EXPECT_LT(b.report().neighbourRebuilds, 10);
  // Pairs are taken by whole blocks of particles, a pair's lane is its place in the block
  // (pair_terms.h), and pairs beyond the support add exact zeros: identical sums.
  for (size_t i = 0; i < in.size(); ++i) {
    ASSERT_EQ(a.particles().velocity[i], b.particles().velocity[i]) << i;
    ASSERT_EQ(a.particles().density[i], b.particles().density[i]) << i;
  }
}

TEST(SphSolver, SphNormalPointsToTheConcaveSide) {
  const TriangleSoup sphere = test::icosphere(4);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphParams params = viewParams(1);
  params.sphNormals = true;
  SphSolver solver(in, surface, params);
  solver.run();
  const ParticleSet& out = solver.particles();
  ASSERT_EQ(out.sphNormal.size(), out.size());
  double sum = 0;
  for (size_t i = 0; i < out.size(); ++i) sum += out.sphNormal[i].normalized().dot(out.position[i].normalized());
  EXPECT_LT(sum / out.size(), -0.99);  // eq. (7) on a sphere: towards the centre
}

TEST(SphSolver, LongRunSloshingIsDetected) {
  const TriangleSoup sphere = test::icosphere(3);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphSolver solver(in, surface, viewParams(400));
  double best = -1;
  solver.run([&](int) { best = std::max(best, solver.report().alignment); });
  const SphReport r = solver.report();
  EXPECT_GT(best, 0.9);
  EXPECT_TRUE(r.sloshing) << "final alignment " << r.alignment;
  EXPECT_GT(r.sloshingStep, 20);
  expectOnSurface(in, solver.particles(), surface);
}

TEST(SphSolver, SoupsAndNonManifoldInputLoseNoParticle) {
  const std::pair<const char*, TriangleSoup> cases[] = {
      {"nonManifold", test::nonManifold()}, {"soup", test::toSoup(test::icosphere(3))},
      {"torus", test::torus()}, {"uneven", test::unevenSphere()}};
  for (const auto& [name, soup] : cases) {
    SCOPED_TRACE(name);
    const TriangleIndex surface(soup);
    const ParticleSet in = test::vertexParticles(soup, surface);
    SphSolver solver(in, surface, viewParams());
    solver.run();
    expectOnSurface(in, solver.particles(), surface);
    EXPECT_GT(meanAbsCosine(solver.particles(), kView, 0.2), 0.9);
  }
}

TEST(SphSolver, RejectsInvalidParameters) {
  const TriangleSoup sphere = test::icosphere(2);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  auto expectUsage = [&](SphParams params, const ParticleSet& p) {
    try {
      SphSolver solver(p, surface, params);
      FAIL() << "no throw";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Usage) << e.what();
    }
  };
  SphParams p = viewParams();
  p.smoothing = 0; expectUsage(p, in);
  p = viewParams(); p.rho0 = -1; expectUsage(p, in);
  p = viewParams(); p.xsph = 2; expectUsage(p, in);
  p = viewParams(); p.steps = -1; expectUsage(p, in);
  p = viewParams(); p.gravityDirection = Vec3::Zero(); expectUsage(p, in);
  ParticleSet noMass = in;
  noMass.mass.clear();
  expectUsage(viewParams(), noMass);
}

TEST(SphSolver, EmptyParticleSetIsANoOp) {
  const TriangleSoup sphere = test::icosphere(1);
  const TriangleIndex surface(sphere);
  SphSolver solver(ParticleSet{}, surface, viewParams());
  solver.run();
  EXPECT_EQ(solver.particles().size(), 0u);
  EXPECT_EQ(solver.report().steps, 20);
}

TEST(SphSolver, Rho0ScalesOutAndTheCallersOrderIsKept) {
  // With m = rho0 x area and p = c^2 (rho - rho0) the motion does not depend on rho0. A
  // power of two scales every product exactly, so the motion must be bit-identical (any
  // other rho0 differs by rounding, which can move a particle sitting on an edge onto the
  // neighbouring facet and so change its n_T).
  const TriangleSoup sphere = test::icosphere(3);
  const TriangleIndex surface(sphere);
  const ParticleSet in = test::vertexParticles(sphere, surface);
  SphParams params = viewParams(10);
  SphSolver unit(in, surface, params);
  params.rho0 = 1024.0;
  SphSolver heavy(in, surface, params);
  unit.run();
  heavy.run();
  const ParticleSet &a = unit.particles(), &b = heavy.particles();
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(b.mass[i], 1024.0 * in.mass[i]);
    EXPECT_LT((b.position[i] - in.position[i]).norm(), b.smoothingLength);
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
    EXPECT_EQ(b.density[i], 1024.0 * a.density[i]) << i;
  }
}
