// computeBounds and weldVertices, over the mesh suite.

#include <gtest/gtest.h>

#include <omp.h>

#include <random>

#include "hatch/mesh/weld.h"
#include "support/mesh_suite.h"

namespace hatch::test {
namespace {

size_t referencedCount(const TriangleSoup& s) {
  std::vector<bool> used(s.positions.size());
  for (const Tri& t : s.triangles)
    for (int v : t) used[v] = true;
  return static_cast<size_t>(std::count(used.begin(), used.end(), true));
}

TEST(Weld, SoupIcosphereWeldsBackToTheIcosphere) {
  const TriangleSoup ico = icosphere(2), soup = toSoup(ico);
  ASSERT_EQ(soup.positions.size(), 960u);
  WeldedMesh w = weldVertices(soup, 1e-9);
  EXPECT_EQ(w.mesh.positions.size(), ico.positions.size());
  ASSERT_EQ(w.mesh.triangles.size(), ico.triangles.size());
  for (size_t t = 0; t < ico.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      // Same corner positions in the same order: order and winding kept.
      EXPECT_EQ(w.mesh.positions[w.mesh.triangles[t][k]], ico.positions[ico.triangles[t][k]]);
      EXPECT_EQ(w.vertexMap[soup.triangles[t][k]], w.mesh.triangles[t][k]);
    }
}

TEST(Weld, EveryVertexMapsWithinToleranceAndWeldingIsIdempotentOverTheSuite) {
  for (const NamedMesh& m : meshSuite()) {
    const double tol = 1e-7 * std::max(1.0, computeBounds(m.soup).diagonal());
    WeldedMesh w = weldVertices(m.soup, tol);
    ASSERT_EQ(w.vertexMap.size(), m.soup.positions.size()) << m.name;
    ASSERT_EQ(w.mesh.triangles.size(), m.soup.triangles.size()) << m.name;
    EXPECT_LE(w.mesh.positions.size(), referencedCount(m.soup)) << m.name;
    for (size_t i = 0; i < m.soup.positions.size(); ++i)
      if (w.vertexMap[i] >= 0) {
        EXPECT_LE((w.mesh.positions[w.vertexMap[i]] - m.soup.positions[i]).norm(), tol) << m.name;
      }
    for (size_t t = 0; t < m.soup.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(w.mesh.triangles[t][k], w.vertexMap[m.soup.triangles[t][k]]) << m.name;
    // Welded vertices are all distinct by more than tol: welding again changes nothing.
    WeldedMesh again = weldVertices(w.mesh, tol);
    EXPECT_EQ(again.mesh.positions, w.mesh.positions) << m.name;
    EXPECT_EQ(again.mesh.triangles, w.mesh.triangles) << m.name;
    // The manifold fixtures have no coincident vertices: nothing merges.
    if (m.manifold) {
      EXPECT_EQ(w.mesh.positions.size(), referencedCount(m.soup)) << m.name;
    }
  }
}

TEST(Weld, SoupsOfTheSuiteWeldToTheirMeshes) {
  for (const NamedMesh& m : meshSuite()) {
    if (!m.manifold) continue;
    WeldedMesh w = weldVertices(toSoup(m.soup), 1e-9);
    EXPECT_EQ(w.mesh.positions.size(), referencedCount(m.soup)) << m.name;
  }
}

TEST(Weld, ToleranceIsADistanceWithoutChaining) {
  TriangleSoup s;
  // a, b 0.6 apart; c 0.6 beyond b (1.2 from a); d 1.1 from a along y. Tolerance 1.
  s.positions = {{0, 0, 0}, {0.6, 0, 0}, {1.2, 0, 0}, {0, 1.1, 0}, {0, 0.999, 0}};
  s.triangles = {{0, 1, 2}, {0, 3, 4}};
  WeldedMesh w = weldVertices(s, 1.0);
  EXPECT_EQ(w.vertexMap, (std::vector<int>{0, 0, 1, 2, 0}));
  EXPECT_EQ(w.mesh.triangles[0], (Tri{0, 0, 1}));  // a collapsed triangle keeps its slot
  EXPECT_EQ(w.mesh.positions[1], s.positions[2]);
  // Tolerance 0: identical positions only (0.0 and -0.0 are the same).
  TriangleSoup z;
  z.positions = {{0, 0, 0}, {-0.0, 0, 0}, {1e-300, 0, 0}};
  z.triangles = {{0, 1, 2}};
  EXPECT_EQ(weldVertices(z, 0.0).vertexMap, (std::vector<int>{0, 0, 1}));
}

// The definition, by brute force: in input order, the earliest welded vertex within
// `tolerance`, else a new one.
std::vector<int> bruteForceWeld(const std::vector<Vec3>& p, double tolerance) {
  std::vector<int> map(p.size());
  std::vector<Vec3> welded;
  for (size_t i = 0; i < p.size(); ++i) {
    int match = -1;
    for (size_t w = 0; w < welded.size() && match < 0; ++w)
      if ((welded[w] - p[i]).squaredNorm() <= tolerance * tolerance) match = static_cast<int>(w);
    if (match < 0) {
      match = static_cast<int>(welded.size());
      welded.push_back(p[i]);
    }
    map[i] = match;
  }
  return map;
}

TEST(Weld, MatchesTheBruteForceDefinitionOnClustersAtCellBorders) {
  // Clusters of points spread about the tolerance around grid points of the cell
  // size (2 x tolerance) and halfway between them, with exact copies and pairs
  // exactly `tolerance` apart along an axis.
  std::mt19937 rng(7);
  for (double tol : {1e-3, 0.25, 1.0}) {
    std::uniform_real_distribution<double> jitter(-1.5 * tol, 1.5 * tol);
    std::uniform_int_distribution<int> site(-3, 3);
    TriangleSoup s;
    for (int i = 0; i < 600; ++i) {
      Vec3 c(site(rng) * tol, site(rng) * tol, site(rng) * tol);  // cell borders and middles
      Vec3 p = c + Vec3(jitter(rng), jitter(rng), jitter(rng)) * (i % 3 == 0 ? 0.0 : 1.0);
      s.positions.push_back(p);
      if (i % 5 == 0) s.positions.push_back(p + Vec3(tol, 0, 0));
      if (i % 7 == 0) s.positions.push_back(p);
    }
    for (size_t i = 0; i + 2 < s.positions.size(); i += 3)
      s.triangles.push_back({int(i), int(i + 1), int(i + 2)});
    s.positions.resize(3 * s.triangles.size());
    EXPECT_EQ(weldVertices(s, tol).vertexMap, bruteForceWeld(s.positions, tol)) << "tolerance " << tol;
  }
}

TEST(Weld, MatchesTheBruteForceDefinitionAtWideCellBordersForAnyThreadCount) {
  // Clusters around multiples of 16 x tolerance (the grid's cell borders and middles,
  // whatever its cell width up to 32 x tolerance), far from the origin too, with exact
  // copies and pairs exactly `tolerance` apart; welded with one and with two threads.
  std::mt19937 rng(11);
  for (double tol : {1e-3, 0.5}) {
    for (double offset : {0.0, 1e4}) {
      std::uniform_real_distribution<double> jitter(-1.5 * tol, 1.5 * tol);
      std::uniform_int_distribution<int> site(-4, 4);
      TriangleSoup s;
      for (int i = 0; i < 900; ++i) {
        Vec3 c = Vec3(site(rng), site(rng), site(rng)) * 16 * tol + Vec3::Constant(offset);
        Vec3 p = c + Vec3(jitter(rng), jitter(rng), jitter(rng)) * (i % 3 == 0 ? 0.0 : 1.0);
        s.positions.push_back(p);
        if (i % 5 == 0) s.positions.push_back(p + Vec3(0, 0, tol));
        if (i % 7 == 0) s.positions.push_back(p);
      }
      for (size_t i = 0; i + 2 < s.positions.size(); i += 3)
        s.triangles.push_back({int(i), int(i + 1), int(i + 2)});
      s.positions.resize(3 * s.triangles.size());
      const std::vector<int> expected = bruteForceWeld(s.positions, tol);
      for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        EXPECT_EQ(weldVertices(s, tol).vertexMap, expected) << "tolerance " << tol << ", threads " << threads;
      }
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(Weld, UnreferencedVerticesAreLeftOutAndResultIsDeterministic) {
  TriangleSoup s = toSoup(icosphere(1));
  s.positions.push_back({5, 5, 5});
  WeldedMesh a = weldVertices(s, 1e-6), b = weldVertices(s, 1e-6);
  EXPECT_EQ(a.vertexMap.back(), -1);
  EXPECT_EQ(a.mesh.positions.size(), 42u);
  EXPECT_EQ(a.vertexMap, b.vertexMap);
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
}

TEST(Bounds, ReferencedVerticesOnly) {
  TriangleSoup s = icosphere(3, 2.0, Vec3(1, 2, 3));
  s.positions.push_back({100, 100, 100});  // referenced by no triangle
  Bounds b = computeBounds(s);
  EXPECT_NEAR(b.lo.x(), -1.0, 1e-12);
  EXPECT_NEAR(b.hi.z(), 5.0, 1e-12);
  EXPECT_NEAR(b.center().y(), 2.0, 1e-12);
  s.triangles.clear();  // no triangles: all vertices
  EXPECT_EQ(computeBounds(s).hi, Vec3(100, 100, 100));
  EXPECT_EQ(computeBounds(TriangleSoup{}).diagonal(), 0.0);
  for (const NamedMesh& m : meshSuite()) {
    Bounds bm = computeBounds(m.soup);
    for (const Tri& t : m.soup.triangles)
      for (int v : t) {
        ASSERT_TRUE((m.soup.positions[v].array() >= bm.lo.array()).all()) << m.name;
        ASSERT_TRUE((m.soup.positions[v].array() <= bm.hi.array()).all()) << m.name;
      }
  }
}

}  // namespace
}  // namespace hatch::test
