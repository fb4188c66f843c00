// SurfaceTracker and TriangleIndex::near / closestAmong: every answer equals
// TriangleIndex::closest bit for bit, over the mesh suite, for points walking on and
// near the surface the way SPH particles do; the lists are actually used.

#include "hatch/geometry/surface_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "hatch/core/error.h"
#include "geometry/morton.h"
#include "geometry/triangle_index_access.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

double diagonalOf(const TriangleSoup& s) {
  Vec3 lo = s.positions[0], hi = s.positions[0];
  for (const Vec3& p : s.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  return (hi - lo).norm();
}

bool same(const SurfacePoint& a, const SurfacePoint& b) {
  return a.triangle == b.triangle && a.position == b.position && a.barycentric == b.barycentric &&
         a.distance == b.distance;
}

TEST(TriangleIndexNear, ReturnsExactlyTheTrianglesWithinTheRadius) {
  for (const auto& m : test::meshSuite()) {
    const TriangleIndex index(m.soup);
    const double diag = diagonalOf(m.soup);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<std::pair<double, int>> found;
    for (int q = 0; q < 40; ++q) {
      const Vec3 p = m.soup.positions[rng() % m.soup.positions.size()] + 0.02 * diag * Vec3(u(rng), u(rng), u(rng));
      const double radius = 0.05 * diag;
      index.near(p, radius, found);
      ASSERT_TRUE(std::is_sorted(found.begin(), found.end())) << m.name;
      std::vector<int> want;
      for (size_t t = 0; t < m.soup.triangles.size(); ++t) {
        const Tri& f = m.soup.triangles[t];
        const Vec3 c =
            closestPointOnTriangle(p, m.soup.positions[f[0]], m.soup.positions[f[1]], m.soup.positions[f[2]]);
        if ((p - c).squaredNorm() <= radius * radius) want.push_back(static_cast<int>(t));
      }
      std::vector<int> got;
      for (const auto& [d, t] : found) got.push_back(t);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << m.name << " query " << q;
      if (!found.empty()) { EXPECT_EQ(found.front().second, index.closest(p).triangle) << m.name; }
    }
  }
}

TEST(TriangleIndexNear, ClosestAmongAListHoldingTheAnswerIsTheAnswer) {
  const TriangleSoup s = test::toSoup(test::torus());
  const TriangleIndex index(s);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<double, int>> found;
  for (int q = 0; q < 300; ++q) {
    const Vec3 p = 1.5 * Vec3(u(rng), u(rng), 0.3 * u(rng));
    const SurfacePoint want = index.closest(p);
    index.near(p, want.distance + 0.2, found);
    std::vector<int> ids;
    for (const auto& [d, t] : found) ids.push_back(t);
    std::shuffle(ids.begin(), ids.end(), rng);  // order must not matter
    ASSERT_TRUE(same(detail::closestAmong(index, p, ids.data(), static_cast<int>(ids.size())), want)) << "query " << q;
    // Measured first: the answer, a listed triangle, any other one, or none at all.
    const int nt = static_cast<int>(s.triangles.size());
    for (int first : {want.triangle, ids[q % ids.size()], (want.triangle + 1 + q) % nt, -1})
      ASSERT_TRUE(
          same(detail::closestAmong(index, p, ids.data(), static_cast<int>(ids.size()), nullptr, 0.0, first), want))
          << "query " << q << ", first " << first;
  }
  EXPECT_EQ(detail::closestAmong(index, Vec3::Zero(), nullptr, 0).triangle, -1);
}

// Points random-walking near the surface (steps of 1e-3 to 3e-2 of the diagonal, then put
// back on the surface half of the time, as the solver does): every answer is the BVH's.
TEST(SurfaceTracker, AgreesWithTheIndexOnWalkingPointsOverTheMeshSuite) {
  for (const auto& m : test::meshSuite()) {
    const TriangleIndex index(m.soup);
    const double diag = diagonalOf(m.soup);
    for (double stepRel : {1e-3, 3e-2}) {
      const size_t n = 300;
      SurfaceTracker tracker(index, 0.02 * diag, n);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::vector<Vec3> pts(n);
      for (Vec3& p : pts) p = m.soup.positions[rng() % m.soup.positions.size()];
      long queries = 0, mismatches = 0;
      for (int step = 0; step < 30; ++step) {
        for (size_t i = 0; i < n; ++i) {
          pts[i] += stepRel * diag * Vec3(u(rng), u(rng), u(rng));
          const SurfacePoint want = index.closest(pts[i]);
          // Hints: none, the answer, or another triangle (any hint must leave the answer unchanged).
          const int nt = static_cast<int>(m.soup.triangles.size());
          const int hint =
              step % 3 == 0 ? -1 : (step % 3 == 1 ? want.triangle : (want.triangle + 1 + static_cast<int>(i)) % nt);
          const SurfacePoint got = tracker.closest(i, pts[i], hint);
          ++queries;
          if (!same(got, want) && ++mismatches <= 3)
            ADD_FAILURE() << m.name << " step " << step << " point " << i << ": tracker " << got.triangle << " d "
                          << got.distance << ", index " << want.triangle << " d " << want.distance;
          if (step % 2 == 0) pts[i] = want.position;
        }
      }
      EXPECT_EQ(mismatches, 0) << m.name << " step " << stepRel;
      // Dense parts (more than kCapacity triangles within reach) go to the BVH by design.
      if (stepRel < 1e-2) {
        EXPECT_GT(tracker.listAnswers(), queries / 4) << m.name << ": the lists are not used";
        std::printf("[ info ] %s: %ld of %ld queries answered from the lists\n", m.name.c_str(), tracker.listAnswers(),
                    queries);
      }
    }
  }
}

TEST(SurfaceTracker, RejectsANonPositiveReach) {
  const TriangleSoup s = test::icosphere(1);
  const TriangleIndex index(s);
  EXPECT_THROW(SurfaceTracker(index, 0.0, 4), Error);
  EXPECT_THROW(SurfaceTracker(index, -1.0, 4), Error);
}

// A point on a vertex shared by more triangles than a list holds (all tied at distance 0):
// no list can be kept, so the tracker asks the BVH and waits before trying a list again.
TEST(SurfaceTracker, ManyTiedTrianglesBackOffToTheBvh) {
  TriangleSoup fan;
  const int sides = 3 * SurfaceTracker::kCapacity;
  fan.positions.push_back(Vec3::Zero());
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    fan.positions.push_back(Vec3(std::cos(a), std::sin(a), 0.1 * std::sin(3.0 * a)));
  }
  for (int k = 0; k < sides; ++k) fan.triangles.push_back({0, 1 + k, 1 + (k + 1) % sides});
  const TriangleIndex index(fan);
  SurfaceTracker tracker(index, 0.05, 1);
  const int queries = 90;
  for (int q = 0; q < queries; ++q) {
    const SurfacePoint got = tracker.closest(0, Vec3::Zero(), 0);
    ASSERT_TRUE(same(got, index.closest(Vec3::Zero()))) << q;
    ASSERT_EQ(got.triangle, 0) << q;  // the lowest index of the tie
  }
  EXPECT_EQ(tracker.listAnswers(), 0);
  EXPECT_LE(tracker.rebuilds(), queries / 8 + 1) << "a list build tried at every query";
}

TEST(SurfaceTracker, EmptySurfaceAnswersNoTriangle) {
  const TriangleIndex index(TriangleSoup{});
  SurfaceTracker tracker(index, 0.1, 2);
  EXPECT_EQ(tracker.closest(0, Vec3(1, 2, 3)).triangle, -1);
  EXPECT_EQ(tracker.closest(1, Vec3(1, 2, 3)).triangle, -1);
}

}  // namespace
}  // namespace hatch

// The Hilbert key is a bijection of the cells, and consecutive keys are face-adjacent cells.
TEST(HilbertKey, ConsecutiveKeysAreNeighbouringCells) {
  constexpr int kSide = 16;
  std::vector<std::pair<std::uint64_t, std::array<int, 3>>> cells;
  for (int x = 0; x < kSide; ++x)
    for (int y = 0; y < kSide; ++y)
      for (int z = 0; z < kSide; ++z) cells.push_back({hatch::detail::hilbertKey(x, y, z), {x, y, z}});
  std::sort(cells.begin(), cells.end());
  for (size_t k = 1; k < cells.size(); ++k) {
    ASSERT_NE(cells[k].first, cells[k - 1].first) << "two cells share a key";
    int d = 0;
    for (int a = 0; a < 3; ++a) d += std::abs(cells[k].second[a] - cells[k - 1].second[a]);
    ASSERT_EQ(d, 1) << "keys " << cells[k - 1].first << " and " << cells[k].first;
  }
}
