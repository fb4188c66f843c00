// Seeding: Loop refinement counts, particles on the surface over the whole mesh
// suite, even density on an uneven triangulation, Poisson-disk spacing, determinism.

#include "hatch/seed/seed.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include <Eigen/Geometry>

#include "seed/point_grid.h"     // module internals: PointGrid
#include "seed/seed_internal.h"  // module internals: loopRefineControl
#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/load.h"
#include "hatch/mesh/weld.h"
#include "support/mesh_suite.h"

namespace hatch {
namespace {

long edgeCount(const RefinedMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (const Tri& f : m.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(f[k], f[(k + 1) % 3]));
  return static_cast<long>(edges.size());
}

double area(const TriangleSoup& s) {
  double a = 0.0;
  for (const Tri& f : s.triangles)
    a += 0.5 * (s.positions[f[1]] - s.positions[f[0]]).cross(s.positions[f[2]] - s.positions[f[0]]).norm();
  return a;
}

// Nearest-neighbour distance of every particle (grid-free O(n^2), fine for a few thousand).
std::vector<double> nearestNeighbour(const std::vector<Vec3>& p) {
  std::vector<double> nn(p.size(), std::numeric_limits<double>::infinity());
#pragma omp parallel for schedule(dynamic, 64)
  for (long i = 0; i < static_cast<long>(p.size()); ++i)
    for (size_t j = 0; j < p.size(); ++j)
      if (static_cast<size_t>(i) != j) nn[i] = std::min(nn[i], (p[i] - p[j]).squaredNorm());
  for (double& d : nn) d = std::sqrt(d);
  return nn;
}

struct Model {
  std::string name;
  TriangleSoup soup;
};

// The mesh suite plus the shared non-manifold dragon and the wuson soup.
std::vector<Model> seedModels() {
  std::vector<Model> models;
  for (auto& m : test::meshSuite()) models.push_back({m.name, std::move(m.soup)});
  for (const char* f : {"dragon_nonmanifold.ply", "wuson_soup.ply"}) {
    const std::string p = test::sharedDataPath(f);
    if (!p.empty()) models.push_back({std::string("shared/") + f, loadMesh(p)});
  }
  return models;
}

TEST(LoopRefine, OneLevelGivesFourFacesAndVPlusEVertices) {
  const std::vector<Model> cases = {{"icosphere", test::icosphere(2)},
                                    {"torus", test::torus()},
                                    {"soup_sphere", test::toSoup(test::icosphere(1))},
                                    {"non_manifold", test::nonManifold()},
                                    {"flat_patch", test::flatPatch(6)}};
  for (const auto& c : cases) {
    const RefinedMesh control = loopControlMesh(c.soup);
    const RefinedMesh one = loopRefine(c.soup, 1);
    const long v = static_cast<long>(control.positions.size()), e = edgeCount(control);
    EXPECT_EQ(one.triangles.size(), 4 * control.triangles.size()) << c.name;
    EXPECT_EQ(static_cast<long>(one.positions.size()), v + e) << c.name;
    EXPECT_EQ(loopVertexCount(control, 1), v + e) << c.name;
    const RefinedMesh two = loopRefine(c.soup, 2);
    EXPECT_EQ(static_cast<long>(two.positions.size()), loopVertexCount(control, 2)) << c.name;
    EXPECT_EQ(two.triangles.size(), 16 * control.triangles.size()) << c.name;
    for (const Tri& f : two.triangles)
      for (int k : f) ASSERT_TRUE(k >= 0 && static_cast<size_t>(k) < two.positions.size()) << c.name;
  }
}

TEST(LoopRefine, WeldsSoupsForTopologyAndDropsDegenerateFaces) {
  const TriangleSoup ico = test::icosphere(1);
  const RefinedMesh welded = loopControlMesh(test::toSoup(ico));
  EXPECT_EQ(welded.positions.size(), ico.positions.size());
  EXPECT_EQ(welded.triangles.size(), ico.triangles.size());
  TriangleSoup withDegenerate = ico;
  withDegenerate.triangles.push_back({0, 0, 1});
  withDegenerate.positions.push_back(ico.positions[0] + Vec3(1e-12, 0, 0));  // welds onto vertex 0
  withDegenerate.triangles.push_back({0, static_cast<int>(ico.positions.size()), 2});
  EXPECT_EQ(loopControlMesh(withDegenerate).triangles.size(), ico.triangles.size());
  EXPECT_THROW(loopRefine(ico, -1), Error);
  EXPECT_THROW(loopRefine(ico, 12), Error);  // beyond kMaxRefinedVertices
}

// Loop smoothing pulls a convex polyhedron's vertices inwards, staying close to it.
TEST(LoopRefine, StaysNearTheSphere) {
  const RefinedMesh r = loopRefine(test::icosphere(2), 2);
  double lo = 2, hi = 0;
  for (const Vec3& p : r.positions) lo = std::min(lo, p.norm()), hi = std::max(hi, p.norm());
  EXPECT_LE(hi, 1.0 + 1e-12);
  EXPECT_GT(lo, 0.97);
  std::printf("[ loop ] icosphere(2) level 2: radius %.4f .. %.4f\n", lo, hi);
}

void expectValidParticles(const ParticleSet& ps, const TriangleSoup& soup, const TriangleIndex& index,
                          const std::string& name) {
  const double diag = computeBounds(soup).diagonal(), a = area(soup);
  ASSERT_GT(ps.size(), 0u) << name;
  ASSERT_EQ(ps.triangle.size(), ps.size());
  ASSERT_EQ(ps.normal.size(), ps.size());
  ASSERT_EQ(ps.mass.size(), ps.size());
  ASSERT_EQ(ps.velocity.size(), ps.size());
  ASSERT_EQ(ps.density.size(), ps.size());
  ASSERT_EQ(ps.pressure.size(), ps.size());
  double worst = 0.0, massSum = 0.0;
  for (size_t i = 0; i < ps.size(); ++i) {
    const int t = ps.triangle[i];
    ASSERT_TRUE(t >= 0 && static_cast<size_t>(t) < soup.triangles.size()) << name;
    const Tri& f = soup.triangles[t];
    const Vec3 q =
        closestPointOnTriangle(ps.position[i], soup.positions[f[0]], soup.positions[f[1]], soup.positions[f[2]]);
    worst = std::max(worst, (q - ps.position[i]).norm());          // on its own triangle
    worst = std::max(worst, index.closest(ps.position[i]).distance);  // on the surface
    EXPECT_EQ(ps.normal[i], index.normal(t));
    EXPECT_GT(ps.mass[i], 0.0) << name;
    EXPECT_EQ(ps.velocity[i], Vec3::Zero());
    EXPECT_EQ(ps.density[i], 1.0);
    EXPECT_EQ(ps.pressure[i], 0.0);
    massSum += ps.mass[i];
  }
  EXPECT_LE(worst, 1e-9 * diag) << name;
  // Masses are areas (rho0 = 1): they add up to the surface area (the refined,
  // projected surface misses a little on sharp features and holes).
  EXPECT_NEAR(massSum / a, 1.0, 0.05) << name;
  EXPECT_NEAR(ps.spacing, std::sqrt(a / ps.size()), 1e-12 * ps.spacing) << name;
}

TEST(SeedParticles, EverySuiteMeshBothModes) {
  for (const Model& m : seedModels()) {
    const TriangleIndex index(m.soup);
    SeedParams p;
    p.particles = 3000;
    const ParticleSet uniform = seedParticles(m.soup, index, p);
    expectValidParticles(uniform, m.soup, index, m.name + " uniform");
    EXPECT_EQ(uniform.size(), 3000u) << m.name;
    p.mode = SeedingMode::Loop;
    const ParticleSet loop = seedParticles(m.soup, index, p);
    expectValidParticles(loop, m.soup, index, m.name + " loop");
    EXPECT_GE(loop.size(), 3000u) << m.name;
    std::printf("[ seed ] %-28s uniform %zu, loop %zu particles\n", m.name.c_str(), uniform.size(), loop.size());
  }
}

// Particles per unit area on the x > 0 and x < 0 halves of a sphere whose x > 0 half
// has 16x the triangles (halves by triangle centroid; the coarse half has less area).
double halfDensityRatio(const ParticleSet& ps, const TriangleSoup& s) {
  auto side = [&](int t) {
    const Tri& f = s.triangles[t];
    return (s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]).x() > 0 ? 1 : 0;
  };
  double areaOf[2] = {0, 0}, count[2] = {0, 0};
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const Tri& f = s.triangles[t];
    areaOf[side(int(t))] +=
        0.5 * (s.positions[f[1]] - s.positions[f[0]]).cross(s.positions[f[2]] - s.positions[f[0]]).norm();
  }
  for (int t : ps.triangle) count[side(t)] += 1;
  const double d0 = count[0] / areaOf[0], d1 = count[1] / areaOf[1];
  return std::max(d0, d1) / std::min(d0, d1);
}

TEST(SeedParticles, UniformDensityIgnoresTheTriangulation) {
  const TriangleSoup s = test::unevenSphere();
  const TriangleIndex index(s);
  SeedParams p;
  p.particles = 4000;
  const double uniform = halfDensityRatio(seedParticles(s, index, p), s);
  p.mode = SeedingMode::Loop;
  const double loop = halfDensityRatio(seedParticles(s, index, p), s);
  std::printf("[ seed ] uneven sphere, particles per unit area, ratio of the halves: uniform %.3f, loop %.3f\n",
              uniform, loop);
  EXPECT_LT(uniform, 1.05);
  EXPECT_GT(loop, 3.0);
}

TEST(SeedParticles, PoissonDiskSpacing) {
  for (const Model& m : {Model{"uneven_sphere", test::unevenSphere()}, Model{"torus", test::torus()},
                         Model{"soup_sphere", test::toSoup(test::icosphere(3))}}) {
    const TriangleIndex index(m.soup);
    SeedParams p;
    p.particles = 3000;
    const ParticleSet ps = seedParticles(m.soup, index, p);
    const std::vector<double> nn = nearestNeighbour(ps.position);
    double mean = 0.0;
    for (double d : nn) mean += d / nn.size();
    const double lo = *std::min_element(nn.begin(), nn.end());
    const double target = poissonSpacing(area(m.soup), p.particles);
    std::printf("[ seed ] %-14s NN distance: min/mean %.3f, min/d %.3f, mean/d %.3f (d = poissonSpacing)\n",
                m.name.c_str(), lo / mean, lo / target, mean / target);
    EXPECT_GT(lo / mean, 0.7) << m.name;
    EXPECT_GT(lo / target, 0.55) << m.name;
    EXPECT_GT(mean / target, 0.65) << m.name;
    EXPECT_LT(mean / target, 1.0) << m.name;
  }
}

bool identical(const ParticleSet& a, const ParticleSet& b) {
  return a.position == b.position && a.triangle == b.triangle && a.mass == b.mass && a.normal == b.normal;
}

TEST(SeedParticles, DeterministicAcrossRunsAndThreads) {
  const TriangleSoup s = test::nonManifold();
  const TriangleIndex index(s);
  for (SeedingMode mode : {SeedingMode::Uniform, SeedingMode::Loop}) {
    SeedParams p;
    p.particles = 5000;
    p.mode = mode;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    const ParticleSet one = seedParticles(s, index, p);
    omp_set_num_threads(2);
    const ParticleSet two = seedParticles(s, index, p);
    const ParticleSet again = seedParticles(s, index, p);
    omp_set_num_threads(saved);
    EXPECT_TRUE(identical(one, two));
    EXPECT_TRUE(identical(two, again));
    if (mode == SeedingMode::Uniform) {
      p.seed = 2;
      EXPECT_FALSE(identical(one, seedParticles(s, index, p))) << "the seed should change the sample set";
    }
  }
}

// Every parallel step (candidates, grids, radix sorts, the hand-made last Loop level
// on closed meshes, projection) writes only its own slots over fixed blocks: 1 and 2
// OpenMP threads give the same particles, on closed meshes (the smooth last-level
// path) and on meshes with boundary, T-junctions or non-manifold edges (OpenSubdiv
// throughout).
TEST(SeedParticles, IdenticalWithOneAndTwoThreadsOnTheSuite) {
  const std::set<std::string> names = {"icosphere", "torus", "flat_patch", "uneven_sphere", "non_manifold", "spot.obj"};
  int tested = 0;
  for (const auto& m : test::meshSuite()) {
    if (!names.count(m.name)) continue;
    ++tested;
    const TriangleIndex index(m.soup);
    for (SeedingMode mode : {SeedingMode::Uniform, SeedingMode::Loop}) {
      SeedParams p;
      p.particles = 20000;
      p.mode = mode;
      const int saved = omp_get_max_threads();
      omp_set_num_threads(1);
      const ParticleSet one = seedParticles(m.soup, index, p);
      omp_set_num_threads(2);
      const ParticleSet two = seedParticles(m.soup, index, p);
      omp_set_num_threads(saved);
      EXPECT_TRUE(identical(one, two)) << m.name << (mode == SeedingMode::Uniform ? " uniform" : " loop");
      EXPECT_EQ(one.spacing, two.spacing) << m.name;
    }
  }
  EXPECT_GE(tested, 5);
}

// Particles come in a space-filling-curve order: consecutive ones are close.
TEST(SeedParticles, SpatiallyCoherentOrder) {
  for (SeedingMode mode : {SeedingMode::Uniform, SeedingMode::Loop}) {
    const TriangleSoup s = test::torus();
    const TriangleIndex index(s);
    SeedParams p;
    p.particles = 5000;
    p.mode = mode;
    const ParticleSet ps = seedParticles(s, index, p);
    double step = 0.0;
    for (size_t k = 1; k < ps.size(); ++k) step += (ps.position[k] - ps.position[k - 1]).norm() / (ps.size() - 1);
    std::printf("[ seed ] mean distance between consecutive particles: %.2f spacings\n", step / ps.spacing);
    EXPECT_LT(step, 3.0 * ps.spacing);
  }
}

TEST(SeedParticles, ForcedLevelAndErrors) {
  const TriangleSoup s = test::icosphere(1);
  const TriangleIndex index(s);
  SeedParams p;
  p.mode = SeedingMode::Loop;
  p.levels = 2;
  EXPECT_EQ(static_cast<long>(seedParticles(s, index, p).size()), loopVertexCount(loopControlMesh(s), 2));
  p.levels = -1;
  p.particles = 0;
  EXPECT_THROW(seedParticles(s, index, p), Error);
  const TriangleSoup empty;
  EXPECT_THROW(seedParticles(empty, TriangleIndex(empty), SeedParams{}), Error);
  TriangleSoup flat;  // only zero-area faces
  flat.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  EXPECT_THROW(seedParticles(flat, TriangleIndex(flat), SeedParams{}), Error);
  SeedParams huge;
  huge.particles = kMaxUniformParticles + 1;
  EXPECT_THROW(seedParticles(s, index, huge), Error);
  // A different mesh than the index was built from.
  EXPECT_THROW(seedParticles(test::icosphere(2), index, SeedParams{}), Error);
}

TEST(SeedParticles, TinyCounts) {
  const TriangleSoup s = test::flatPatch(4);
  const TriangleIndex index(s);
  for (int n : {1, 2, 7, 50}) {
    SeedParams p;
    p.particles = n;
    const ParticleSet ps = seedParticles(s, index, p);
    EXPECT_EQ(ps.size(), static_cast<size_t>(n));
    expectValidParticles(ps, s, index, "flat_patch n=" + std::to_string(n));
  }
}

TEST(SeedParticles, LevelChoice) {
  const RefinedMesh control = loopControlMesh(test::icosphere(1));
  SeedParams p;
  p.mode = SeedingMode::Loop;
  for (int n : {1, 42, 1000, 100000}) {
    p.particles = n;
    const int l = chooseLoopLevel(control, p);
    EXPECT_GE(loopVertexCount(control, l), n);
    if (l > 0) {
      EXPECT_LT(loopVertexCount(control, l - 1), n);
    }
  }
  p.particles = 2'000'000'000;  // beyond the cap: the largest level under it
  const int top = chooseLoopLevel(control, p);
  EXPECT_LE(loopVertexCount(control, top), kMaxRefinedVertices);
  EXPECT_GT(loopVertexCount(control, top + 1), kMaxRefinedVertices);
  p.levels = 3;
  EXPECT_EQ(chooseLoopLevel(control, p), 3);
}

// A cube of 12 triangles, side 2, centred at the origin.
TriangleSoup coarseCube() {
  TriangleSoup s;
  for (int k = 0; k < 8; ++k) s.positions.push_back(Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

// Uniform mode samples the input's own faces: a coarse cube (12 triangles, whose Loop
// surface is a rounded blob well inside the faces) gets as many particles per unit area
// in its faces' corner cells as in their middles. A Loop-refined surface projected back
// left the corners nearly empty (the blob's closest points crowd toward the faces' centres).
TEST(SeedParticles, UniformFillsTheCornersOfCoarseFaces) {
  const TriangleSoup s = coarseCube();
  const TriangleIndex index(s);
  SeedParams p;
  p.particles = 6000;
  const ParticleSet ps = seedParticles(s, index, p);
  ASSERT_EQ(ps.size(), 6000u);
  expectValidParticles(ps, s, index, "coarse cube uniform");
  // Each face in 4 x 4 cells (area 0.25 each): count the corner and the middle cells.
  long corner = 0, middle = 0;
  for (const Vec3& q : ps.position) {
    int axis = 0;
    q.cwiseAbs().maxCoeff(&axis);
    const double u = q[(axis + 1) % 3], v = q[(axis + 2) % 3];
    auto cell = [](double w) { return std::clamp(static_cast<int>((w + 1.0) * 2.0), 0, 3); };
    const int cu = cell(u), cv = cell(v);
    const bool uEdge = cu == 0 || cu == 3, vEdge = cv == 0 || cv == 3;
    if (uEdge && vEdge) ++corner;
    if (!uEdge && !vEdge) ++middle;
  }
  // Both are 4 cells of 16 on every face: a quarter of the particles each.
  const double expected = ps.size() / 4.0;
  std::printf("[ seed ] coarse cube: corner cells %ld, middle cells %ld particles (even: %.0f)\n", corner, middle,
              expected);
  EXPECT_NEAR(corner / expected, 1.0, 0.05);
  EXPECT_NEAR(middle / expected, 1.0, 0.05);
  // And the set is Poisson-disk on the input.
  const std::vector<double> nn = nearestNeighbour(ps.position);
  double mean = 0.0;
  for (double x : nn) mean += x / nn.size();
  const double d = poissonSpacing(area(s), p.particles);
  EXPECT_GT(*std::min_element(nn.begin(), nn.end()) / mean, 0.6);
  EXPECT_GT(mean / d, 0.65);
  EXPECT_LT(mean / d, 1.0);
}

// Timings for the report: run with --gtest_also_run_disabled_tests.
TEST(SeedTiming, DISABLED_RealModel) {
  const std::string path = test::sharedDataPath("bunny.off");
  ASSERT_FALSE(path.empty());
  const TriangleSoup s = loadMesh(path);
  const TriangleIndex index(s);
  for (int n : {15000, 100000, 300000, 1000000})
    for (SeedingMode mode : {SeedingMode::Uniform, SeedingMode::Loop}) {
      SeedParams p;
      p.particles = n;
      p.mode = mode;
      const auto t0 = std::chrono::steady_clock::now();
      const ParticleSet ps = seedParticles(s, index, p);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("[ time ] bunny %s target %d: %zu particles in %.3f s (%d threads)\n",
                  mode == SeedingMode::Uniform ? "uniform" : "loop", n, ps.size(), sec, omp_get_max_threads());
    }
}

}  // namespace
}  // namespace hatch


namespace hatch {
namespace {

// The smooth last Loop level built by hand (loop_refine.cpp) is OpenSubdiv's, bit for bit:
// same vertex numbering, positions and triangles, on every closed model of the suite (where
// it is used) and on the open and non-manifold ones (where OpenSubdiv does it all anyway).
TEST(LoopRefine, HandBuiltLastLevelEqualsOpenSubdiv) {
  int compared = 0;
  for (const auto& m : test::meshSuite()) {
    const RefinedMesh control = loopControlMesh(m.soup);
    for (int levels = 1; levels <= 2; ++levels) {
      if (loopVertexCount(control, levels) > 400000) continue;
      const RefinedMesh fast = detail::loopRefineControl(control, levels);
      const RefinedMesh osd = detail::loopRefineControl(control, levels, true);
      ASSERT_EQ(fast.triangles, osd.triangles) << m.name << " levels " << levels;
      ASSERT_EQ(fast.positions.size(), osd.positions.size()) << m.name;
      for (size_t i = 0; i < fast.positions.size(); ++i)
        ASSERT_EQ(fast.positions[i], osd.positions[i]) << m.name << " levels " << levels << " vertex " << i;
      compared += 1;
    }
  }
  EXPECT_GT(compared, 4);
}

// The neighbour table's visits (forEachInOctantOf) are those of the direct lookup
// (forEachInOctant), in the same order, for every point of a cloud with points on cell
// borders and at the grid's lower corner; anyInOctantOf answers "some visited point
// passes" and stops at the first one that does.
TEST(PointGrid, NeighbourTableVisitsAsTheDirectLookupAndAnyStopsAtTheFirst) {
  detail::BigVector<Vec3> pts;
  std::uint64_t h = 7;
  auto next = [&] { return double((h = detail::splitMix64(h)) >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 3000; ++i) pts.push_back(Vec3(next(), next(), 0.3 * next()));
  for (int i = 0; i < 200; ++i) pts.push_back(Vec3(0.1 * (i % 10), 0.05 * (i / 10), 0.1));  // on borders
  detail::PointGrid grid(pts, 0.05);
  grid.buildNeighbours();
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    std::vector<int> direct, table;
    grid.forEachInOctant(pts[i], [&](int j) { direct.push_back(j); });
    grid.forEachInOctantOf(i, [&](int j) { table.push_back(j); });
    ASSERT_EQ(direct, table) << "point " << i;
    ASSERT_FALSE(table.empty());
    const int want = table[table.size() / 2];
    int asked = 0;
    EXPECT_TRUE(grid.anyInOctantOf(i, [&](int j) { return ++asked, j == want; }));
    EXPECT_EQ(asked, static_cast<int>(std::find(table.begin(), table.end(), want) - table.begin()) + 1);
    EXPECT_FALSE(grid.anyInOctantOf(i, [&](int j) { return j < 0; }));
  }
}

}  // namespace
}  // namespace hatch
