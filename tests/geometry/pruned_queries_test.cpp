// The pruned queries against brute force: closest(), closestAmong() (any order, any `first`,
// with and without `from`), near() and SurfaceTracker agree bit for bit with a loop over all
// triangles at the points where a wrong pruning rule would show: on and just off vertices and
// edges, just outside an edge or a corner in the triangle's plane, on creases, soups, slivers
// and degenerate triangles, over the mesh suite.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "hatch/geometry/surface_tracker.h"
#include "geometry/triangle_index_access.h"
#include "brute_force.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

using test::bruteClosest;
using Ref = test::Brute;

// The brute-force answer, and the normal of its triangle.
bool matches(const SurfacePoint& got, const Ref& want, const TriangleIndex& index) {
  return got.triangle == want.triangle && got.position == want.position && got.distance == std::sqrt(want.d2) &&
         got.normal == index.normal(want.triangle);
}

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec3 v(g(rng), g(rng), g(rng));
  return v / v.norm();
}

double diagonalOf(const TriangleSoup& s) {
  Vec3 lo = s.positions[0], hi = s.positions[0];
  for (const Vec3& p : s.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  return (hi - lo).norm();
}

// Points where a pruning rule that is too bold would drop the answer: for sampled triangles,
// at a corner or on an edge, moved off by 0 to 0.3 x diag, in any direction or in the
// triangle's plane away from it (outside an edge, outside a corner), or along the normal.
std::vector<Vec3> testPoints(const TriangleSoup& s, int triangles, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double diag = diagonalOf(s);
  const double offsets[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 1e-2, 0.3};
  std::vector<Vec3> pts;
  for (int i = 0; i < triangles; ++i) {
    const Tri& f = s.triangles[rng() % s.triangles.size()];
    const Vec3 c[3] = {s.positions[f[0]], s.positions[f[1]], s.positions[f[2]]};
    const int k = static_cast<int>(rng() % 3);
    const Vec3 &a = c[k], &b = c[(k + 1) % 3], &o = c[(k + 2) % 3];
    const Vec3 n = (b - a).cross(o - a);
    const Vec3 normal = n.norm() > 0.0 ? Vec3(n / n.norm()) : randomUnit(rng);
    Vec3 out = (b - a).cross(normal);  // in-plane, away from the triangle across edge ab
    out = out.norm() > 0.0 ? Vec3(out / out.norm()) : randomUnit(rng);
    const Vec3 corner = (a - 0.5 * (b + o));  // in-plane-ish, away from the triangle at a
    const Vec3 away = corner.norm() > 0.0 ? Vec3(corner / corner.norm()) : randomUnit(rng);
    const Vec3 onEdge = a + u(rng) * (b - a);
    const double e = offsets[rng() % 8] * diag * (0.5 + u(rng));
    pts.push_back(a + e * randomUnit(rng));
    pts.push_back(onEdge + e * randomUnit(rng));
    pts.push_back(onEdge + e * out + 0.1 * e * (u(rng) - 0.5) * normal);
    pts.push_back(a + e * away + 0.1 * e * (u(rng) - 0.5) * normal);
    pts.push_back(a + 0.3 * (b - a) + 0.3 * (o - a) + e * (u(rng) < 0.5 ? -1.0 : 1.0) * normal);
  }
  return pts;
}

// A soup of slivers and degenerate triangles around a sphere: angles at a of sin ~1e-2
// to 1e-9 (either side of the plane pruning's 1e-4 cut and of the kernel's 1e-8), needles, caps,
// repeated corners, collinear corners, duplicates.
TriangleSoup sliverSoup() {
  TriangleSoup s = test::toSoup(test::icosphere(2));
  std::mt19937 rng(17);
  const size_t base = s.triangles.size();
  for (size_t t = 0; t < base; t += 3) {
    const Tri f = s.triangles[t];
    const Vec3 a = s.positions[f[0]], b = s.positions[f[1]], c = s.positions[f[2]];
    const double thin = std::pow(10.0, -2.0 - static_cast<double>(rng() % 8));
    const int v = static_cast<int>(s.positions.size());
    s.positions.push_back(a + 0.4 * (b - a) + thin * (c - a));  // needle a-b with a tiny lift
    s.positions.push_back(0.5 * (a + b) + thin * (c - 0.5 * (a + b)));  // cap: angle near pi at it
    s.positions.push_back(a + 2.0 * (b - a));                           // collinear beyond b
    s.triangles.push_back({f[0], f[1], v});
    s.triangles.push_back({f[0], v + 1, f[1]});
    s.triangles.push_back({v + 1, f[0], f[1]});
    s.triangles.push_back({f[0], f[1], v + 2});
    s.triangles.push_back({f[2], f[2], f[0]});
    s.triangles.push_back(f);  // duplicate: the lower index wins ties
  }
  return s;
}

// Every query over the mesh suite plus slivers: closest(), closestAmong() in three orders
// with three kinds of `first`, closestAmong() with `from` distances of a nearby point, and
// near() at radii equal to distances that occur, all against brute force.
// The tracker keeps its lists' distances as floats: each the largest float not above it.
TEST(PrunedQueries, FloatBelowIsTheLargestFloatNotAbove) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  for (int i = 0; i < 100000; ++i) {
    const double d = i == 0 ? 0.0 : i == 1 ? 1.0 : std::pow(2.0, exponent(rng));
    const float f = detail::floatBelow(d);
    ASSERT_LE(static_cast<double>(f), d) << d;
    ASSERT_GT(static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity())), d) << d;
  }
}

TEST(PrunedQueries, AgreeWithBruteForceOverTheMeshSuiteAndSlivers) {
  std::vector<test::NamedMesh> meshes = test::meshSuite();
  meshes.push_back({"slivers", sliverSoup(), false});
  for (const auto& m : meshes) {
    const TriangleIndex index(m.soup);
    const int nt = static_cast<int>(m.soup.triangles.size());
    std::mt19937 rng(23);
    long mismatches = 0;
    std::vector<double> d2s, from2;
    std::vector<std::pair<double, int>> found;
    const std::vector<Vec3> pts = testPoints(m.soup, nt > 5000 ? 60 : 200, 29);
    for (size_t q = 0; q < pts.size(); ++q) {
      const Vec3& p = pts[q];
      const Ref want = bruteClosest(m.soup, p, &d2s);
      auto check = [&](const SurfacePoint& got, const char* what) {
        if (!matches(got, want, index) && ++mismatches <= 5)
          ADD_FAILURE() << m.name << " point " << q << " " << what << ": got " << got.triangle << " d " << got.distance
                        << ", brute " << want.triangle << " d " << std::sqrt(want.d2);
      };
      check(index.closest(p), "closest");
      check(index.closest(p, static_cast<int>(rng() % nt)), "closest(hint)");
      // The list: every triangle within the best distance plus a margin, in shuffled and
      // in nearest-first order, with `first` off, inside the list and outside it.
      const double r = std::sqrt(want.d2) + 1e-3 * diagonalOf(m.soup) * (q % 3);
      std::vector<int> ids;
      for (int t = 0; t < nt; ++t)
        if (std::sqrt(d2s[t]) <= r) ids.push_back(t);
      std::shuffle(ids.begin(), ids.end(), rng);
      const int outside = static_cast<int>(rng() % nt);
      for (int first : {-1, ids[rng() % ids.size()], outside, nt + 3})
        check(detail::closestAmong(index, p, ids.data(), static_cast<int>(ids.size()), nullptr, 0.0, first),
              "closestAmong");
      // from[k]: distances from a nearby point a, moved = |p - a|; the list holds every
      // triangle within dist(a) + 2 moved (the tracker's invariant), nearest-to-a first.
      const Vec3 a = p + (q % 4 == 0 ? 0.0 : std::pow(10.0, -3.0 - q % 6)) * randomUnit(rng);
      const Ref atA = bruteClosest(m.soup, a, &from2);
      const double moved = (p - a).norm() * (1.0 + 1e-12);
      const double reach = std::sqrt(atA.d2) + 2.0 * moved + 1e-12;
      std::vector<std::pair<double, int>> byA;
      for (int t = 0; t < nt; ++t)
        if (std::sqrt(from2[t]) <= reach) byA.push_back({std::sqrt(from2[t]), t});
      std::sort(byA.begin(), byA.end());
      std::vector<int> listA;
      std::vector<float> distA;  // kept as the tracker keeps them
      for (const auto& [d, t] : byA) listA.push_back(t), distA.push_back(detail::floatBelow(d));
      for (int first : {-1, want.triangle, outside})
        check(detail::closestAmong(index, p, listA.data(), static_cast<int>(listA.size()), distA.data(), moved, first),
              "closestAmong(from)");
      // near(): exactly the triangles within a radius equal to an occurring distance.
      const double radius = std::sqrt(d2s[ids[rng() % ids.size()]]);
      index.near(p, radius, found);
      std::vector<int> got, within;
      for (const auto& [d, t] : found) got.push_back(t);
      std::sort(got.begin(), got.end());
      for (int t = 0; t < nt; ++t)
        if (d2s[t] <= radius * radius) within.push_back(t);
      if (got != within && ++mismatches <= 5)
        ADD_FAILURE() << m.name << " point " << q << " near: " << got.size() << " triangles, brute " << within.size();
      // near() with a limit: the first `limit` pairs of the unlimited answer, the same distances.
      const std::vector<std::pair<double, int>> all = found;
      for (size_t limit : {size_t(1), size_t(5), size_t(13), all.size() + 1}) {
        index.near(p, radius, found, limit);
        const std::vector<std::pair<double, int>> prefix(all.begin(), all.begin() + std::min(limit, all.size()));
        if (found != prefix && ++mismatches <= 5)
          ADD_FAILURE() << m.name << " point " << q << " near, limit " << limit << ": " << found.size()
                        << " pairs, not the first of " << all.size();
      }
    }
    EXPECT_EQ(mismatches, 0) << m.name << " over " << pts.size() << " points";
  }
}

// The tracker (lists from near(), pruned by plane distance and by the anchor's distances,
// `first` = hint) against brute force, not against the index (which prunes the same way),
// on points walking over the test points' neighbourhoods, on the smaller meshes of the suite
// and the slivers.
TEST(PrunedQueries, TrackerAgreesWithBruteForce) {
  std::vector<test::NamedMesh> meshes = test::meshSuite();
  meshes.push_back({"slivers", sliverSoup(), false});
  for (const auto& m : meshes) {
    if (m.soup.triangles.size() > 5000) continue;
    const TriangleIndex index(m.soup);
    const double diag = diagonalOf(m.soup);
    std::vector<Vec3> pts = testPoints(m.soup, 40, 31);
    SurfaceTracker tracker(index, 0.01 * diag, pts.size());
    std::mt19937 rng(37);
    std::vector<int> hint(pts.size(), -1);
    long mismatches = 0;
    for (int step = 0; step < 12; ++step) {
      for (size_t i = 0; i < pts.size(); ++i) {
        pts[i] += 2e-3 * diag * randomUnit(rng);
        const Ref want = bruteClosest(m.soup, pts[i]);
        const SurfacePoint got = tracker.closest(i, pts[i], hint[i]);
        hint[i] = got.triangle;
        if (!matches(got, want, index) && ++mismatches <= 3)
          ADD_FAILURE() << m.name << " step " << step << " point " << i << ": tracker " << got.triangle << ", brute "
                        << want.triangle;
        if (step % 3 == 1) pts[i] = want.position;
      }
    }
    EXPECT_EQ(mismatches, 0) << m.name;
    EXPECT_GT(tracker.listAnswers(), 0) << m.name;
  }
}

}  // namespace
}  // namespace hatch
