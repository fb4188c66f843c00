// DepthBuffer: coverage, perspective-correct depth, visibility against analytic
// occlusion, soups and windings, near clipping, determinism and speed.
#include "hatch/view/depth_buffer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <cmath>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "support/mesh_suite.h"
#include "view_fixtures.h"

namespace hatch {
namespace {

constexpr double kPi = 3.14159265358979323846;

int coveredPixels(const DepthBuffer& d) {
  int n = 0;
  for (int j = 0; j < d.rows(); ++j)
    for (int i = 0; i < d.cols(); ++i) n += d.pixelTriangle(i, j) >= 0;
  return n;
}

// Ortho sphere: covered area = pi r^2 (r in pixels), up to the inscribed polyhedron.
TEST(DepthBuffer, OrthoSphereCoversItsDisc) {
  TriangleSoup s = test::icosphere(4);
  Camera cam = makeCamera(s, test::viewParams(20, 30, true, 10.0), 120, 100);
  DepthBuffer d(s, cam, 2.0);
  EXPECT_EQ(d.cols(), 240);
  EXPECT_EQ(d.rows(), 200);
  const double r = 40.0 * 2.0;  // (100 - 2*10) / 2 drawing units * 2 px/unit
  EXPECT_NEAR(coveredPixels(d) / (kPi * r * r), 1.0, 0.01);
  // The centre pixel holds the sphere's nearest point: eye distance - R.
  const double centre = (cam.eye - Vec3::Zero()).norm();
  EXPECT_NEAR(d.depthAt(60, 50), centre - 1.0, 2e-3);
  EXPECT_EQ(d.depthAt(1, 1), INFINITY);
  EXPECT_EQ(d.triangleAt(1, 1), -1);
  EXPECT_EQ(d.depthAt(-1, 50), INFINITY);
  EXPECT_EQ(d.triangleAt(60, 500), -1);
}

// Perspective-correct depth: on a tilted plane, every covered pixel holds the depth of
// the ray through its centre hitting the plane.
TEST(DepthBuffer, PerspectiveDepthIsExactOnAPlane) {
  TriangleSoup s = test::flatPatch(4);
  CameraParams p = test::viewParams(50, 10, false);
  p.fovDeg = 60;
  Camera cam = makeCamera(s, p, 100, 80);
  DepthBuffer d(s, cam, 1.0);
  int checked = 0;
  for (int j = 0; j < d.rows(); ++j)
    for (int i = 0; i < d.cols(); ++i) {
      if (d.pixelTriangle(i, j) < 0) continue;
      // Ray through the pixel centre: two points at different depths, intersect z = 0.
      Vec3 a = cam.fromDrawing(i + 0.5, j + 0.5, 1.0), b = cam.fromDrawing(i + 0.5, j + 0.5, 2.0);
      double t = a.z() / (a.z() - b.z());
      double expected = 1.0 + t;
      EXPECT_NEAR(d.pixelDepth(i, j), expected, 1e-5 * expected);
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}

// Analytic visibility of a point on sphere (c, r) seen from `eye`, with other
// spheres as occluders: +1 visible, -1 hidden, 0 too close to call.
int analyticVisibility(const Vec3& p, const Vec3& c, const Camera& cam,
                       const std::vector<std::pair<Vec3, double>>& occluders) {
  const Vec3 toEye = -cam.viewDirection(p);
  const double facing = (p - c).normalized().dot(toEye);
  if (facing < -0.15) return -1;
  bool ambiguous = facing < 0.15;
  for (auto& [oc, orad] : occluders) {
    // Ray p + s * toEye, s > 0: distance of the occluder centre from the ray.
    const double s = (oc - p).dot(toEye);
    if (s <= 0) continue;
    const double dist = (oc - p - s * toEye).norm();
    if (dist < 0.95 * orad) return -1;
    if (dist < 1.05 * orad) ambiguous = true;
  }
  return ambiguous ? 0 : 1;
}

TEST(DepthBuffer, TwoSpheresHideAndExposeTheBackSphere) {
  TriangleSoup s = test::twoSpheres();
  const size_t backVerts = test::icosphere(3).positions.size();
  const Vec3 frontC(0.7, 0.3, 1.4);
  for (bool ortho : {false, true}) {
    Camera cam = makeCamera(s, test::viewParams(0, 0, ortho), 200, 200);
    DepthBuffer d(s, cam, 2.0);
    const double tol = 1e-3 * 3.0;
    int hidden = 0, exposed = 0, occludedByFront = 0;
    for (size_t k = 0; k < backVerts; ++k) {
      const Vec3& p = s.positions[k];
      const int truth = analyticVisibility(p, Vec3::Zero(), cam, {{frontC, 0.6}});
      if (truth == 0) continue;
      EXPECT_EQ(d.visible(p, tol), truth > 0) << "back sphere vertex " << k << " ortho " << ortho;
      (truth > 0 ? exposed : hidden)++;
      occludedByFront += truth < 0 && (p - Vec3::Zero()).dot(-cam.viewDirection(p)) > 0;
    }
    EXPECT_GT(exposed, 100);
    EXPECT_GT(occludedByFront, 20);  // front-facing yet behind the small sphere
    EXPECT_GT(hidden, 200);
  }
}

// Every clearly front-facing vertex of a sphere is visible, every clearly back-facing one hidden.
TEST(DepthBuffer, IcosphereVisibleVerticesAreVisible) {
  TriangleSoup s = test::icosphere(3, 1.5, Vec3(0.2, -0.4, 0.1));
  const double views[][2] = {{0, 0}, {30, 20}, {-100, 60}, {200, -45}};
  for (bool ortho : {false, true})
    for (auto& v : views) {
      Camera cam = makeCamera(s, test::viewParams(v[0], v[1], ortho), 150, 100);
      DepthBuffer d(s, cam, 3.0);
      int seen = 0;
      for (const Vec3& p : s.positions) {
        const int truth = analyticVisibility(p, Vec3(0.2, -0.4, 0.1), cam, {});
        if (truth == 0) continue;
        EXPECT_EQ(d.visible(p, 1e-3 * 3 * 1.5), truth > 0);
        seen += truth > 0;
      }
      EXPECT_GT(seen, 150);
    }
}

// Silhouette and grazing vertices: every vertex of a front-facing triangle at the rim
// is visible (the footprint max keeps surface points from hiding behind their own surface).
TEST(DepthBuffer, RimVerticesAreNotHiddenByTheirOwnSurface) {
  TriangleSoup s = test::icosphere(3);
  for (bool ortho : {false, true}) {
    Camera cam = makeCamera(s, test::viewParams(10, 5, ortho), 100, 100);
    DepthBuffer d(s, cam, 1.0);
    int rim = 0;
    for (const Vec3& p : s.positions) {
      const double facing = p.normalized().dot(-cam.viewDirection(p));
      if (facing < 0 || facing > 0.2) continue;
      EXPECT_TRUE(d.visible(p, 1e-6)) << "facing " << facing;
      ++rim;
    }
    EXPECT_GT(rim, 20);
  }
}

TEST(DepthBuffer, SoupsAndWindingsGiveTheSameBuffer) {
  TriangleSoup mesh = test::icosphere(3);
  Camera cam = makeCamera(mesh, test::viewParams(30, 20, false), 100, 100);
  DepthBuffer a(mesh, cam, 2.0), b(test::toSoup(mesh), cam, 2.0), c(test::reversed(mesh), cam, 2.0);
  int differentCoverage = 0;
  for (int j = 0; j < a.rows(); ++j)
    for (int i = 0; i < a.cols(); ++i) {
      EXPECT_EQ(a.pixelDepth(i, j), b.pixelDepth(i, j));
      EXPECT_EQ(a.pixelTriangle(i, j), b.pixelTriangle(i, j));
      const bool ca = a.pixelTriangle(i, j) >= 0, cc = c.pixelTriangle(i, j) >= 0;
      differentCoverage += ca != cc;
      if (ca && cc) {
        EXPECT_NEAR(a.pixelDepth(i, j), c.pixelDepth(i, j), 1e-5);
      }
    }
  EXPECT_LE(differentCoverage, 2);
  EXPECT_GT(coveredPixels(a), 10000);
}

// Ties go to the lowest triangle index: a duplicated surface is owned by the first copy.
TEST(DepthBuffer, TiesGoToTheLowestTriangle) {
  TriangleSoup one = test::flatPatch(8);
  TriangleSoup twice = test::merge(one, one);
  Camera cam = makeCamera(twice, test::viewParams(0, 0, false), 50, 50);
  DepthBuffer d(twice, cam, 2.0);
  const int n = static_cast<int>(one.triangles.size());
  int covered = 0;
  for (int j = 0; j < d.rows(); ++j)
    for (int i = 0; i < d.cols(); ++i) {
      const int t = d.pixelTriangle(i, j);
      if (t < 0) continue;
      EXPECT_LT(t, n);
      ++covered;
    }
  EXPECT_GT(covered, 1000);
}

// From inside a closed sphere every pixel sees it; triangles behind the eye are clipped,
// not smeared across the image.
TEST(DepthBuffer, NearPlaneClipping) {
  TriangleSoup s = test::icosphere(3);
  CameraParams p;
  p.eye = Vec3(0, 0, 0.3);
  p.target = Vec3(0, 0, 1);
  p.fovDeg = 60;
  Camera cam = makeCamera(s, p, 80, 60);
  DepthBuffer d(s, cam, 1.0);
  EXPECT_EQ(coveredPixels(d), d.cols() * d.rows());
  for (int j = 0; j < d.rows(); j += 3)
    for (int i = 0; i < d.cols(); i += 3) {
      // Ray from the eye through the pixel; hit the unit sphere.
      Vec3 a = cam.fromDrawing(i + 0.5, j + 0.5, 1.0);
      Vec3 dir = (a - cam.eye).normalized();
      const double b = cam.eye.dot(dir), c = cam.eye.squaredNorm() - 1.0;
      const double t = -b + std::sqrt(b * b - c);
      const double depth = t * dir.dot(cam.forward);
      EXPECT_NEAR(d.pixelDepth(i, j), depth, 0.02 * depth);
    }
}

TEST(DepthBuffer, SameBufferForAnyThreadCount) {
  TriangleSoup s = test::twoSpheres();
  Camera cam = makeCamera(s, test::viewParams(15, 25, false), 200, 150);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  DepthBuffer a(s, cam, 3.0);
  omp_set_num_threads(2);
  DepthBuffer b(s, cam, 3.0);
  omp_set_num_threads(saved);
  for (int j = 0; j < a.rows(); ++j)
    for (int i = 0; i < a.cols(); ++i) {
      ASSERT_EQ(a.pixelDepth(i, j), b.pixelDepth(i, j));
      ASSERT_EQ(a.pixelTriangle(i, j), b.pixelTriangle(i, j));
    }
}

// Enough triangles that the binning splits them into one chunk per thread (4096 a chunk at least).
TEST(DepthBuffer, SameBufferForAnyThreadCountWhenBinnedByChunks) {
  const TriangleSoup s = test::merge(test::icosphere(5), test::icosphere(5, 0.6, Vec3(0.5, 0.2, 0.9)));
  ASSERT_GT(s.triangles.size(), 3u * 4096u);
  Camera cam = makeCamera(s, test::viewParams(15, 25, false), 200, 150);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const DepthBuffer a(s, cam, 3.0);
  for (int threads : {2, 3}) {
    omp_set_num_threads(threads);
    const DepthBuffer b(s, cam, 3.0);
    for (int j = 0; j < a.rows(); ++j)
      for (int i = 0; i < a.cols(); ++i) {
        ASSERT_EQ(a.pixelDepth(i, j), b.pixelDepth(i, j)) << threads;
        ASSERT_EQ(a.pixelTriangle(i, j), b.pixelTriangle(i, j)) << threads;
      }
  }
  omp_set_num_threads(saved);
}

TEST(DepthBuffer, WholeSuiteRasterizes) {
  for (const auto& m : test::meshSuite()) {
    Camera cam = makeCamera(m.soup, test::viewParams(30, 20, false), 210, 297);
    DepthBuffer d(m.soup, cam, 2.0);
    EXPECT_GT(coveredPixels(d), 1000) << m.name;
    // The point reconstructed from a pixel's depth lies on the plane of the triangle it names.
    const double diag = 2 * (cam.farPlane - cam.nearPlane);
    int checked = 0;
    for (int j = 0; j < d.rows(); j += 7)
      for (int i = 0; i < d.cols(); i += 7) {
        const int t = d.pixelTriangle(i, j);
        if (t < 0) continue;
        Vec3 p = cam.fromDrawing((i + 0.5) / 2.0, (j + 0.5) / 2.0, d.pixelDepth(i, j));
        const Tri& f = m.soup.triangles[t];
        const Vec3& a = m.soup.positions[f[0]];
        Vec3 n = (m.soup.positions[f[1]] - a).cross(m.soup.positions[f[2]] - a).normalized();
        // Float depth: relative error 1e-7, amplified at grazing angles.
        const double slope = std::abs(n.dot(cam.viewDirection(p)));
        EXPECT_LT(std::abs(n.dot(p - a)), 1e-6 * diag / std::max(slope, 1e-3) + 1e-9 * diag) << m.name;
        EXPECT_TRUE(d.visible(p, 1e-6 * diag)) << m.name;
        ++checked;
      }
    EXPECT_GT(checked, 10) << m.name;
  }
}

TEST(DepthBuffer, RejectsBadResolution) {
  TriangleSoup s = test::icosphere(1);
  Camera cam = makeCamera(s, CameraParams{}, 100, 100);
  EXPECT_THROW(DepthBuffer(s, cam, 0.0), Error);
  EXPECT_THROW(DepthBuffer(s, cam, NAN), Error);
  EXPECT_THROW(DepthBuffer(s, cam, 1e6), Error);
  TriangleSoup bad = s;
  bad.triangles.push_back({0, 1, 99999});
  EXPECT_THROW(DepthBuffer(bad, cam, 1.0), Error);
  DepthBuffer empty(TriangleSoup{}, cam, 1.0);
  EXPECT_EQ(coveredPixels(empty), 0);
  EXPECT_TRUE(empty.visible(Vec3::Zero(), 0.0));
}

// A 1M-triangle height field at 2000 x 2000 pixels.
TEST(DepthBuffer, MillionTrianglesAt2000Pixels) {
  TriangleSoup s;
  const int n = 708;  // 2 * 708^2 = 1.0M triangles
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -1 + 2.0 * j / n, y = -1 + 2.0 * i / n;
      s.positions.emplace_back(x, y, 0.1 * std::sin(7 * x) * std::cos(5 * y));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j;
      s.triangles.push_back({a, a + 1, a + n + 2});
      s.triangles.push_back({a, a + n + 2, a + n + 1});
    }
  Camera cam = makeCamera(s, test::viewParams(20, 40, false), 1000, 1000);
  auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  DepthBuffer d(s, cam, 2.0);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("seconds", std::to_string(seconds));
  std::printf("[ measured ] 1.0M triangles, 2000x2000 px: %.3f s wall, %.3f s cpu (all threads)\n", seconds, cpu);
  EXPECT_EQ(d.cols(), 2000);
  EXPECT_GT(coveredPixels(d), 500000);
  // Speed is reported, never asserted (shared machine): see scripts/bench.sh.
}

}  // namespace
}  // namespace hatch
