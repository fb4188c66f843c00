// Lambert reference shading: headlight and directional light on a sphere, two-sided
// normals, background pixels, pixel grid shared with the depth buffer.
#include "hatch/view/shading.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/mesh_suite.h"
#include "view_fixtures.h"

namespace hatch {
namespace {

struct Scene {
  TriangleSoup soup;
  Camera cam;
  DepthBuffer depth;
};

Scene sphereScene(const TriangleSoup& s, bool ortho) {
  Camera cam = makeCamera(s, test::viewParams(0, 0, ortho, 10.0), 120, 100);
  DepthBuffer d(s, cam, 2.0);
  return {s, cam, std::move(d)};
}

// Headlight, ortho, unit sphere from +Z: darkness = 1 - cos = 1 - sqrt(1 - rho^2),
// rho = distance from the centre / R on the page.
TEST(Shading, HeadlightOnASphere) {
  Scene sc = sphereScene(test::icosphere(4), true);
  ToneImage img = computeLambertTone(sc.soup, sc.cam, sc.depth, Vec3::Zero());
  ASSERT_EQ(img.cols, sc.depth.cols());
  ASSERT_EQ(img.rows, sc.depth.rows());
  EXPECT_EQ(img.pixelsPerUnit, 2.0);
  int background = 0, checked = 0;
  for (int j = 0; j < img.rows; ++j)
    for (int i = 0; i < img.cols; ++i) {
      const double v = img.at(i, j);
      if (sc.depth.pixelTriangle(i, j) < 0) {
        EXPECT_EQ(v, -1.0);
        ++background;
        continue;
      }
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
      const double rho = std::hypot((i + 0.5) / 2 - 60, (j + 0.5) / 2 - 50) / 40.0;
      if (rho > 0.9) continue;
      EXPECT_NEAR(v, 1 - std::sqrt(1 - rho * rho), 0.04) << rho;
      ++checked;
    }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(background, 10000);
  // atDrawing reads the pixel containing the point.
  EXPECT_EQ(img.atDrawing(60.2, 50.3), img.at(120, 100));
  EXPECT_EQ(img.atDrawing(1, 1), -1.0);
  EXPECT_EQ(img.atDrawing(-5, 50), -1.0);
}

// A light travelling along -X (from the +X side): the +X half is lit by n.x, the other half black.
TEST(Shading, DirectionalLight) {
  Scene sc = sphereScene(test::icosphere(4), false);
  ToneImage img = computeLambertTone(sc.soup, sc.cam, sc.depth, Vec3(-2, 0, 0));
  int lit = 0, dark = 0;
  for (int j = 0; j < img.rows; ++j)
    for (int i = 0; i < img.cols; ++i) {
      if (img.at(i, j) < 0) continue;
      const Vec3 p = sc.cam.fromDrawing((i + 0.5) / 2, (j + 0.5) / 2, sc.depth.pixelDepth(i, j));
      const double nx = p.normalized().x();
      EXPECT_NEAR(img.at(i, j), 1 - std::max(0.0, nx), 0.05);
      (nx > 0.1 ? lit : dark) += 1;
    }
  EXPECT_GT(lit, 1000);
  EXPECT_GT(dark, 1000);
}

// Two-sided: reversing every triangle's winding gives the same image.
TEST(Shading, TwoSidedNormals) {
  TriangleSoup s = test::torus();
  Camera cam = makeCamera(s, test::viewParams(30, 40, false), 100, 100);
  DepthBuffer a(s, cam, 2.0), b(test::reversed(s), cam, 2.0);
  ToneImage ia = computeLambertTone(s, cam, a, Vec3(1, -1, -1)),
            ib = computeLambertTone(test::reversed(s), cam, b, Vec3(1, -1, -1));
  int compared = 0;
  for (int j = 0; j < ia.rows; ++j)
    for (int i = 0; i < ia.cols; ++i)
      if (a.pixelTriangle(i, j) >= 0 && a.pixelTriangle(i, j) == b.pixelTriangle(i, j)) {
        EXPECT_NEAR(ia.at(i, j), ib.at(i, j), 1e-12);
        ++compared;
      }
  EXPECT_GT(compared, 3000);
}

// Every suite model: values in [0, 1] exactly where the depth buffer is covered.
TEST(Shading, WholeSuite) {
  for (const auto& m : test::meshSuite()) {
    Camera cam = makeCamera(m.soup, test::viewParams(30, 20, false), 100, 100);
    DepthBuffer d(m.soup, cam, 1.0);
    ToneImage img = computeLambertTone(m.soup, cam, d, Vec3::Zero());
    double sum = 0;
    int covered = 0;
    for (int j = 0; j < img.rows; ++j)
      for (int i = 0; i < img.cols; ++i) {
        const double v = img.at(i, j);
        if (d.pixelTriangle(i, j) < 0) {
          ASSERT_EQ(v, -1.0) << m.name;
        } else {
          ASSERT_TRUE(v >= 0 && v <= 1) << m.name << " " << v;
          sum += v;
          ++covered;
        }
      }
    ASSERT_GT(covered, 100) << m.name;
    // A headlight leaves most of a model light: mean darkness well below 1/2.
    EXPECT_LT(sum / covered, 0.5) << m.name;
  }
}

}  // namespace
}  // namespace hatch
