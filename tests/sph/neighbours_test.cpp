// findNeighbours properties: the lists equal a brute-force O(N^2) reference (all
// j != i with d2 < r^2, d2 summed x, y, z as nanoflann's L2_Simple metric does, in
// increasing index order) on points on a sphere, a flat patch, clusters with
// duplicates, a grid at exactly the radius, tiny and few-thousand-point sets, the
// mesh suite; and the lists do not depend on the thread count.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "sph/sph_internal.h"  // findNeighbours, hilbertOrder (module internals)
#include "support/mesh_suite.h"

using namespace hatch;
using namespace hatch::detail;  // white-box tests of the neighbour search

namespace {

// The O(N^2) reference.
NeighbourList bruteForce(const std::vector<Vec3>& p, double radius) {
  const double r2 = radius * radius;
  NeighbourList list;
  list.radius = radius;
  list.offset.assign(p.size() + 1, 0);
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < p.size(); ++j) {
      const double dx = p[i].x() - p[j].x(), dy = p[i].y() - p[j].y(), dz = p[i].z() - p[j].z();
      if (j != i && dx * dx + dy * dy + dz * dz < r2) list.index.push_back(static_cast<int>(j));
    }
    list.offset[i + 1] = static_cast<long>(list.index.size());
  }
  return list;
}

void expectSameLists(const NeighbourList& got, const NeighbourList& want, const std::string& what) {
  EXPECT_EQ(got.radius, want.radius) << what;
  ASSERT_EQ(got.offset.size(), want.offset.size()) << what;
  ASSERT_EQ(got.index.size(), want.index.size()) << what;
  for (size_t i = 0; i + 1 < want.offset.size(); ++i) {
    ASSERT_EQ(got.offset[i + 1], want.offset[i + 1]) << what << ", point " << i;
    for (long k = want.offset[i]; k < want.offset[i + 1]; ++k) ASSERT_EQ(got.index[k], want.index[k]) << what;
  }
  // The blocks of kPairBlock particles holding each point's neighbours, once each, ascending.
  ASSERT_EQ(got.blockOffset.size(), want.offset.size()) << what;
  for (size_t i = 0; i + 1 < want.offset.size(); ++i) {
    std::vector<int> blocks;
    for (long k = want.offset[i]; k < want.offset[i + 1]; ++k)
      if (blocks.empty() || blocks.back() != want.index[k] / kPairBlock) blocks.push_back(want.index[k] / kPairBlock);
    const std::vector<int> listed(got.block.begin() + got.blockOffset[i], got.block.begin() + got.blockOffset[i + 1]);
    ASSERT_EQ(listed, blocks) << what << ", point " << i;
  }
}

// The lists of findNeighbours on the points in Hilbert order and in the given order.
void expectMatchesBruteForce(std::vector<Vec3> p, double radius, const std::string& what) {
  expectSameLists(findNeighbours(p, radius), bruteForce(p, radius), what + " (given order)");
  const std::vector<int> order = hilbertOrder(p);
  std::vector<Vec3> sorted(p.size());
  for (size_t k = 0; k < p.size(); ++k) sorted[k] = p[order[k]];
  expectSameLists(findNeighbours(sorted, radius), bruteForce(sorted, radius), what + " (Hilbert order)");
}

std::vector<Vec3> fibonacciSphere(int n, double radius) {
  std::vector<Vec3> p;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / n, s = std::sqrt(1.0 - z * z);
    p.emplace_back(radius * s * std::cos(golden * i), radius * s * std::sin(golden * i), radius * z);
  }
  return p;
}

// Mean spacing of n points spread over a sphere of radius R.
double sphereSpacing(int n, double R) { return std::sqrt(4.0 * std::numbers::pi * R * R / n); }

}  // namespace

TEST(FindNeighbours, EmptyOneAndTwoPoints) {
  const NeighbourList none = findNeighbours({}, 1.0);
  EXPECT_EQ(none.size(), 0u);
  ASSERT_EQ(none.offset.size(), 1u);
  EXPECT_EQ(none.offset[0], 0);
  EXPECT_TRUE(none.index.empty());
  expectMatchesBruteForce({Vec3(0.5, -1, 2)}, 1.0, "one point");
  expectMatchesBruteForce({Vec3(0, 0, 0), Vec3(0.5, 0, 0)}, 1.0, "two close points");
  expectMatchesBruteForce({Vec3(0, 0, 0), Vec3(3, 0, 0)}, 1.0, "two far points");
  expectMatchesBruteForce({Vec3(1, 1, 1), Vec3(1, 1, 1)}, 1.0, "two coincident points");
  expectMatchesBruteForce({Vec3(1, 1, 1), Vec3(1, 1, 1)}, 0.0, "two coincident points, radius 0");
  const NeighbourList two = findNeighbours({Vec3(0, 0, 0), Vec3(0.5, 0, 0)}, 1.0);
  ASSERT_EQ(two.index.size(), 2u);
  EXPECT_EQ(two.index[0], 1);
  EXPECT_EQ(two.index[1], 0);
}

TEST(FindNeighbours, PointsOnASphere) {
  for (int n : {50, 700, 3000}) {
    const double spacing = sphereSpacing(n, 2.0);
    for (double factor : {1.5, 4.0})  // ~7 and ~50 neighbours
      expectMatchesBruteForce(fibonacciSphere(n, 2.0), factor * spacing,
                              "sphere n=" + std::to_string(n) + " r=" + std::to_string(factor) + "h");
  }
}

TEST(FindNeighbours, FlatPatch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Vec3> p;
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 60; ++x) p.emplace_back(x + jitter(rng), y + jitter(rng), 0.0);
  expectMatchesBruteForce(p, 4.0, "jittered flat patch");
  expectMatchesBruteForce(p, 0.7, "jittered flat patch, small radius");
  p.resize(600);  // ten rows
  expectMatchesBruteForce(p, 100.0, "jittered flat patch, radius beyond the patch");
}

TEST(FindNeighbours, ExactlyAtTheRadiusIsExcluded) {
  std::vector<Vec3> p;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) p.emplace_back(x, y, z);
  const NeighbourList unit = findNeighbours(p, 1.0);  // axis neighbours at exactly 1, diagonals beyond
  EXPECT_TRUE(unit.index.empty());
  expectMatchesBruteForce(p, 1.0, "unit grid, radius 1");
  expectMatchesBruteForce(p, 2.0, "unit grid, radius 2");
  expectMatchesBruteForce(p, std::sqrt(2.0), "unit grid, radius sqrt 2");
  expectMatchesBruteForce(p, std::nextafter(1.0, 2.0), "unit grid, radius just above 1");
  const NeighbourList above = findNeighbours(p, std::nextafter(1.0, 2.0));
  EXPECT_EQ(above.offset[1] - above.offset[0], 3);  // the corner's three axis neighbours
}

TEST(FindNeighbours, ClustersAndDuplicates) {
  std::mt19937 rng(11);
  std::normal_distribution<double> spread(0.0, 0.02);
  std::uniform_real_distribution<double> where(-5.0, 5.0);
  std::vector<Vec3> p;
  for (int c = 0; c < 30; ++c) {
    const Vec3 centre(where(rng), where(rng), where(rng));
    for (int k = 0; k < 40; ++k) p.push_back(centre + Vec3(spread(rng), spread(rng), spread(rng)));
    for (int k = 0; k < 15; ++k) p.push_back(centre);  // exact duplicates
  }
  for (int k = 0; k < 300; ++k) p.emplace_back(where(rng), where(rng), where(rng));  // sparse background
  expectMatchesBruteForce(p, 0.05, "clusters, radius inside a cluster");
  expectMatchesBruteForce(p, 1.5, "clusters, radius spanning clusters");
}

TEST(FindNeighbours, FewThousandPointsInAVolume) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> p;
  for (int k = 0; k < 4000; ++k) p.emplace_back(1e3 + u(rng), -2e3 + u(rng), u(rng) * 0.5);  // far from the origin
  expectMatchesBruteForce(p, 0.2, "4000 points in a box");
}

TEST(FindNeighbours, MeshSuiteVertices) {
  for (const test::NamedMesh& m : test::meshSuite()) {
    if (m.soup.positions.size() > 6000) continue;  // keep the O(N^2) reference quick
    double edges = 0.0;
    for (const Tri& t : m.soup.triangles) edges += (m.soup.positions[t[0]] - m.soup.positions[t[1]]).norm();
    const double spacing = edges / std::max<size_t>(1, m.soup.triangles.size());
    expectMatchesBruteForce(m.soup.positions, 3.0 * spacing, m.name);
  }
}

TEST(FindNeighbours, SameListsForOneAndTwoThreads) {
  std::vector<Vec3> p = fibonacciSphere(20000, 1.0);
  const std::vector<int> order = hilbertOrder(p);
  std::vector<Vec3> sorted(p.size());
  for (size_t k = 0; k < p.size(); ++k) sorted[k] = p[order[k]];
  const double radius = 4.0 * sphereSpacing(20000, 1.0);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const NeighbourList one = findNeighbours(sorted, radius);
  omp_set_num_threads(2);
  const NeighbourList two = findNeighbours(sorted, radius);
  omp_set_num_threads(saved);
  EXPECT_EQ(one.offset, two.offset);
  EXPECT_EQ(one.index, two.index);
  EXPECT_GT(one.index.size(), 20000u * 30);
}

// One workspace and one list reused across searches whose lists overflow the workspace's
// arena and then fit it again, and across point sets of different sizes: every result
// equals a fresh brute-force one; without the index, the same counts and blocks.
TEST(FindNeighbours, ReusedWorkspaceAndList) {
  NeighbourWorkspace workspace;
  NeighbourList list, blocksOnly;
  const std::vector<Vec3> big = fibonacciSphere(3000, 1.0), small = fibonacciSphere(700, 1.0);
  const double spacing = sphereSpacing(3000, 1.0);
  int run = 0;
  for (const auto& [points, radius] : {std::pair{&big, 3.0 * spacing}, std::pair{&big, 20.0 * spacing},
                                       std::pair{&big, 3.0 * spacing}, std::pair{&small, 0.5},
                                       std::pair{&big, 20.0 * spacing}, std::pair{&small, 0.1}}) {
    findNeighbours(*points, radius, {}, list, workspace, true);
    expectSameLists(list, bruteForce(*points, radius), "reused workspace, run " + std::to_string(run));
    findNeighbours(*points, radius, {}, blocksOnly, workspace, false);
    EXPECT_TRUE(blocksOnly.index.empty()) << run;
    EXPECT_EQ(blocksOnly.offset, list.offset) << run;
    EXPECT_EQ(blocksOnly.blockOffset, list.blockOffset) << run;
    EXPECT_EQ(blocksOnly.block, list.block) << run;
    ++run;
  }
}
