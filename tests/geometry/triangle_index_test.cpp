// TriangleIndex and closestPointOnTriangle: exact agreement with brute force over the
// mesh suite, Voronoi regions, degenerate triangles, ties, threads, throughput.

#include "hatch/geometry/triangle_index.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "geometry/morton.h"
#include "geometry/triangle_index_access.h"
#include "brute_force.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

using test::Brute;
using test::bruteClosest;

Bounds boundsOf(const TriangleSoup& s) {
  Bounds b{s.positions[0], s.positions[0]};
  for (const Vec3& p : s.positions) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// Query points: on vertices, on edge midpoints, near the surface (both sides), inside
// the box and far outside it.
std::vector<Vec3> queryPoints(const TriangleSoup& s, int perKind, unsigned seed) {
  std::mt19937 rng(seed);
  const Bounds b = boundsOf(s);
  const double diag = b.diagonal();
  std::uniform_real_distribution<double> u(0.0, 1.0), sym(-1.0, 1.0);
  std::uniform_int_distribution<size_t> pickT(0, s.triangles.size() - 1);
  std::vector<Vec3> pts;
  for (int i = 0; i < perKind; ++i) {
    const Tri& f = s.triangles[pickT(rng)];
    const Vec3 &a = s.positions[f[0]], &c1 = s.positions[f[1]], &c2 = s.positions[f[2]];
    pts.push_back(a);                           // exactly on a vertex
    pts.push_back(0.5 * (a + c1));              // on an edge
    double x = u(rng), y = u(rng);
    if (x + y > 1) x = 1 - x, y = 1 - y;
    const Vec3 on = a + x * (c1 - a) + y * (c2 - a);
    const Vec3 n = (c1 - a).cross(c2 - a).normalized();
    pts.push_back(on + sym(rng) * 1e-3 * diag * (n.allFinite() ? n : Vec3::UnitX()));  // near
    const Vec3 inBox(b.lo.x() + u(rng) * (b.hi.x() - b.lo.x()), b.lo.y() + u(rng) * (b.hi.y() - b.lo.y()),
                     b.lo.z() + u(rng) * (b.hi.z() - b.lo.z()));
    pts.push_back(inBox);
    pts.push_back(b.center() + 3.0 * diag * Vec3(sym(rng), sym(rng), sym(rng)));  // far
  }
  return pts;
}

void expectAgrees(const TriangleSoup& s, const TriangleIndex& index, const std::vector<Vec3>& pts,
                  const std::string& name) {
  int mismatches = 0;
  for (const Vec3& p : pts) {
    const Brute ref = bruteClosest(s, p);
    const SurfacePoint got = index.closest(p);
    const bool same = got.triangle == ref.triangle && got.position == ref.position &&
                      got.distance == std::sqrt(ref.d2);
    if (!same && ++mismatches <= 3)
      ADD_FAILURE() << name << ": p = " << p.transpose() << " brute " << ref.triangle << " d "
                    << std::sqrt(ref.d2) << ", index " << got.triangle << " d " << got.distance;
  }
  EXPECT_EQ(mismatches, 0) << name << " over " << pts.size() << " points";
}

TEST(ClosestPointOnTriangle, VoronoiRegions) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  struct Case {
    Vec3 p, q, bary;
  };
  const std::vector<Case> cases = {
      {{-1, -1, 1}, a, {1, 0, 0}},           // vertex A
      {{3, -0.5, -2}, b, {0, 1, 0}},         // vertex B
      {{-0.5, 3, 0.5}, c, {0, 0, 1}},        // vertex C
      {{1, -1, 0.25}, {1, 0, 0}, {0.5, 0.5, 0}},  // edge AB
      {{-3, 0.5, 0}, {0, 0.5, 0}, {0.75, 0, 0.25}},  // edge AC
      {{2, 2, 1}, {1, 1, 0}, {0, 0.5, 0.5}},   // edge BC
      {{0.5, 0.25, -4}, {0.5, 0.25, 0}, {0.625, 0.25, 0.125}},  // face
  };
  for (const Case& k : cases) {
    Vec3 bary;
    const Vec3 q = closestPointOnTriangle(k.p, a, b, c, &bary);
    EXPECT_NEAR((q - k.q).norm(), 0.0, 1e-15) << k.p.transpose();
    EXPECT_NEAR((bary - k.bary).norm(), 0.0, 1e-15) << k.p.transpose();
  }
}

// Random triangles (including slivers) and points: the answer is on the triangle, its
// barycentrics rebuild it, and no point of a dense sample of the triangle is closer.
TEST(ClosestPointOnTriangle, OptimalOnRandomTriangles) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  double worstGap = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 a(g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng));
    Vec3 c(g(rng), g(rng), g(rng));
    if (trial % 4 == 0) c = a + (0.3 + 0.1 * g(rng)) * (b - a) + 1e-7 * Vec3(g(rng), g(rng), g(rng));  // sliver
    const Vec3 p = 2.0 * Vec3(g(rng), g(rng), g(rng));
    Vec3 bary;
    const Vec3 q = closestPointOnTriangle(p, a, b, c, &bary);
    EXPECT_GE(bary.minCoeff(), -1e-12);
    EXPECT_NEAR(bary.sum(), 1.0, 1e-12);
    EXPECT_LT((bary[0] * a + bary[1] * b + bary[2] * c - q).norm(), 1e-12);
    const double d = (p - q).norm();
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; i + j <= 40; ++j) {
        const Vec3 s = a + (i / 40.0) * (b - a) + (j / 40.0) * (c - a);
        worstGap = std::max(worstGap, d - (p - s).norm());
      }
  }
  EXPECT_LT(worstGap, 1e-9) << "a sampled point of the triangle was closer than the answer";
}

TEST(ClosestPointOnTriangle, DegenerateTriangles) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), p(0.5, 2, 0);
  Vec3 bary;
  // Repeated corner: the segment ab.
  Vec3 q = closestPointOnTriangle(p, a, a, b, &bary);
  EXPECT_NEAR((q - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(bary.allFinite());
  EXPECT_NEAR(bary.sum(), 1.0, 1e-15);
  // All corners equal: the point itself.
  q = closestPointOnTriangle(p, b, b, b, &bary);
  EXPECT_EQ(q, b);
  EXPECT_TRUE(bary.allFinite());
  // Collinear, c beyond b: the segment a..c.
  const Vec3 c(3, 0, 0);
  q = closestPointOnTriangle(Vec3(2.5, -1, 1), a, b, c, &bary);
  EXPECT_NEAR((q - Vec3(2.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((bary[0] * a + bary[1] * b + bary[2] * c - q).norm(), 0.0, 1e-15);
  q = closestPointOnTriangle(Vec3(-2, 0, 0), a, b, c, &bary);
  EXPECT_EQ(q, a);
}

TEST(TriangleIndex, AgreesWithBruteForceOnMeshSuite) {
  for (const auto& m : test::meshSuite()) {
    const TriangleIndex index(m.soup);
    ASSERT_EQ(index.size(), m.soup.triangles.size()) << m.name;
    const int perKind = m.soup.triangles.size() > 5000 ? 60 : 200;
    expectAgrees(m.soup, index, queryPoints(m.soup, perKind, 11), m.name);
  }
}

// As documented: a NaN query gets no triangle; an infinite one, a triangle at infinite distance.
// The build splits the top of the hierarchy into tasks: the same layout for any thread count.
TEST(TriangleIndex, LayoutDoesNotDependOnTheThreadCount) {
  const TriangleSoup sphere = test::icosphere(6);  // 81920 triangles: tasks down to the parallel depth
  std::uint64_t layout[3];
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    layout[threads - 1] = detail::TriangleIndexAccess::layoutHash(TriangleIndex(sphere));
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(layout[0], layout[1]);
  EXPECT_EQ(layout[0], layout[2]);
  EXPECT_NE(layout[0], detail::TriangleIndexAccess::layoutHash(TriangleIndex(test::icosphere(5))));
}

TEST(TriangleIndex, NonFiniteQueries) {
  const TriangleSoup s = test::icosphere(1);
  const TriangleIndex index(s);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (int hint : {-1, 0, 7}) {
    EXPECT_EQ(index.closest(Vec3(nan, 0, 0), hint).triangle, -1) << hint;
    const SurfacePoint far = index.closest(Vec3(inf, 0, 0), hint);
    EXPECT_GE(far.triangle, 0) << hint;
    EXPECT_EQ(far.distance, inf) << hint;
  }
}

TEST(TriangleIndex, PointsOnVerticesAndEdgesAreAtDistanceZero) {
  for (const auto& m : test::meshSuite()) {
    const TriangleIndex index(m.soup);
    for (size_t t = 0; t < m.soup.triangles.size(); t += 1 + m.soup.triangles.size() / 300) {
      const Tri& f = m.soup.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const Vec3& v = m.soup.positions[f[k]];
        const SurfacePoint sp = index.closest(v);
        EXPECT_EQ(sp.distance, 0.0) << m.name;
        EXPECT_EQ(sp.position, v) << m.name;
        EXPECT_LE(sp.triangle, static_cast<int>(t)) << m.name << ": a lower index touching the vertex wins";
      }
    }
  }
}

// Degenerate triangles mixed with good ones, and exact duplicates: ties go to the lowest index.
TEST(TriangleIndex, DegenerateAndDuplicateTriangles) {
  TriangleSoup s = test::icosphere(2);
  const int n = static_cast<int>(s.triangles.size());
  for (int t = 0; t < n; t += 7) s.triangles.push_back(s.triangles[t]);  // duplicates after originals
  for (int t = 0; t < n; t += 5) {
    const Tri f = s.triangles[t];
    s.triangles.insert(s.triangles.begin(), Tri{f[0], f[0], f[1]});  // repeated corner, in front
  }
  const int base = static_cast<int>(s.positions.size());
  s.positions.push_back(Vec3(0, 0, 0));
  s.positions.push_back(Vec3(0.1, 0, 0));
  s.positions.push_back(Vec3(0.3, 0, 0));
  s.triangles.push_back({base, base + 1, base + 2});  // collinear, inside the sphere
  s.triangles.push_back({base + 1, base + 1, base + 1});  // a point
  const TriangleIndex index(s);
  expectAgrees(s, index, queryPoints(s, 300, 5), "degenerate+duplicates");
  EXPECT_EQ(index.normal(static_cast<int>(s.triangles.size()) - 1), Vec3::Zero());
  EXPECT_EQ(index.normal(static_cast<int>(s.triangles.size()) - 2), Vec3::Zero());
  const SurfacePoint sp = index.closest(Vec3(0.2, 1e-3, 0));
  EXPECT_EQ(sp.triangle, static_cast<int>(s.triangles.size()) - 2);
  EXPECT_NEAR(sp.distance, 1e-3, 1e-15);
}

TEST(TriangleIndex, NormalIsRightHandedUnit) {
  const TriangleSoup s = test::icosphere(1);
  const TriangleIndex index(s);
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const Tri& f = s.triangles[t];
    const Vec3 c = (s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]) / 3.0;
    const Vec3 n = index.normal(static_cast<int>(t));
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_GT(n.dot(c.normalized()), 0.95);  // icosphere faces wind outward
  }
  EXPECT_EQ(index.normal(-1), Vec3::Zero());
  EXPECT_EQ(index.normal(static_cast<int>(s.triangles.size())), Vec3::Zero());
}

TEST(TriangleIndex, EmptyAndInvalidInput) {
  const TriangleIndex empty{TriangleSoup{}};
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(empty.closest(Vec3(1, 2, 3)).triangle, -1);
  TriangleSoup bad = test::icosphere(0);
  bad.triangles.push_back({0, 1, 99});
  EXPECT_THROW(TriangleIndex{bad}, Error);
  const TriangleIndex ok(test::icosphere(0));
  EXPECT_EQ(ok.closest(Vec3(std::nan(""), 0, 0)).triangle, -1);
}

TEST(TriangleIndex, HintGivesTheSameAnswer) {
  const TriangleSoup s = test::toSoup(test::torus());
  const TriangleIndex index(s);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(-5, static_cast<int>(s.triangles.size()) + 5);
  for (const Vec3& p : queryPoints(s, 200, 9)) {
    const SurfacePoint a = index.closest(p), b = index.closest(p, pick(rng));
    EXPECT_EQ(a.triangle, b.triangle);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.distance, b.distance);
  }
}

TEST(TriangleIndex, ParallelQueriesMatchSerial) {
  const TriangleSoup s = test::nonManifold();
  const TriangleIndex index(s);
  const std::vector<Vec3> pts = queryPoints(s, 2000, 13);
  std::vector<SurfacePoint> serial(pts.size()), parallel(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) serial[i] = index.closest(pts[i]);
#pragma omp parallel for schedule(dynamic, 64) num_threads(4)
  for (long i = 0; i < static_cast<long>(pts.size()); ++i) parallel[i] = index.closest(pts[i]);
  for (size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(serial[i].triangle, parallel[i].triangle);
    ASSERT_EQ(serial[i].position, parallel[i].position);
  }
}

// Throughput on a 327,680-triangle sphere: near-surface queries (what the SPH solver
// asks) and points anywhere in the box. Spot-checks against brute force too.
TEST(TriangleIndex, ThroughputOn300kTriangles) {
  const TriangleSoup s = test::icosphere(7);
  ASSERT_GE(s.triangles.size(), 300000u);
  auto t0 = std::chrono::steady_clock::now();
  const TriangleIndex index(s);
  const double buildS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> near(400000), box(100000);
  for (Vec3& p : near) p = Vec3(u(rng), u(rng), u(rng)).normalized() * (1.0 + 0.002 * u(rng));
  for (Vec3& p : box) p = Vec3(u(rng), u(rng), u(rng));
  auto rate = [&](const std::vector<Vec3>& pts) {
    double sum = 0.0;
    auto start = std::chrono::steady_clock::now();
    for (const Vec3& p : pts) sum += index.closest(p).distance;
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GT(sum, 0.0);
    return pts.size() / sec;
  };
  const double nearRate = rate(near), boxRate = rate(box);
  // The solver's pattern: particles in a space-filling-curve order (seed's output order).
  auto key = [&](const Vec3& p) {
    const Vec3 q = (p + Vec3::Constant(1.01)) * (2097151.0 / 2.02);
    return detail::mortonKey(std::uint64_t(q.x()), std::uint64_t(q.y()), std::uint64_t(q.z()));
  };
  std::vector<Vec3> ordered = near;
  std::sort(ordered.begin(), ordered.end(), [&](const Vec3& a, const Vec3& b) { return key(a) < key(b); });
  const double orderedRate = rate(ordered);
  std::printf("[ perf ] 327,680 triangles: build %.3f s; queries/s (1 thread): near-surface random order %.0f, "
              "Z-order %.0f, anywhere in the box %.0f\n", buildS, nearRate, orderedRate, boxRate);
  // Speed is reported, never asserted (shared machine): see scripts/bench.sh.
  for (int i = 0; i < 20; ++i) {
    const Brute ref = bruteClosest(s, near[i]);
    EXPECT_EQ(index.closest(near[i]).triangle, ref.triangle);
  }
}

}  // namespace
}  // namespace hatch
