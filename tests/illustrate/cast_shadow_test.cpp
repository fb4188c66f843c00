// Cast shadows (--shadows): the shadow map, the darkest tone where the light does not
// reach, on the sphere-over-plane scene and every mesh of the suite.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "hatch/core/error.h"
#include "hatch/illustrate/cast_shadow.h"
#include "hatch/illustrate/stroke_visibility.h"
#include "hatch/illustrate/tone_map.h"
#include "mesh_suite.h"
#include "scene.h"

namespace hatch::test {
namespace {

const Vec3 kDown(0, 0, -1);  // the light of sphereOverPlane(): from above

// The scene seen from the front (-y), 55 degrees above the plane: the near half of the
// shadow disc is in view, below the sphere.
Scene shadowScene() {
  CameraParams view;
  view.up = 'z';
  view.azimuthDeg = 0.0;
  view.elevationDeg = 55.0;
  return makeScene(sphereOverPlane(), view, 8000);
}

IllustrationParams litFromAbove(StrokeStyle style, bool shadows) {
  IllustrationParams p = defaultParams(style);
  p.light = kDown;
  p.shadows = shadows;
  return p;
}

// Whether the sphere (the scene's first triangles) is seen within `radius` drawing units
// of (x, y): its silhouette strokes may ink the plane there.
bool nearTheSphere(const Scene& scene, double x, double y, double radius) {
  static const int sphere = static_cast<int>(icosphere(3).triangles.size());
  for (int k = 0; k < 16; ++k) {
    const double a = k * M_PI / 8.0;
    const int t = scene.depth->triangleAt(x + radius * std::cos(a), y + radius * std::sin(a));
    if (t >= 0 && t < sphere) return true;
  }
  return false;
}

// Mean ink coverage over the pixels whose visible surface is the plane at a distance
// from the z axis in [r0, r1) (the shadow disc is r < 1), away from the sphere's
// silhouette strokes, and their count.
struct PlaneInk {
  double ink = 0.0;
  long pixels = 0;
};
PlaneInk planeInk(const Scene& scene, const InkImage& img, double r0, double r1) {
  const StrokeVisibility vis(scene.soup, scene.camera, *scene.depth);
  PlaneInk out;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const SurfacePoint sp = vis.surfaceAt((x + 0.5) / img.ppu, (y + 0.5) / img.ppu);
      if (sp.triangle < 0 || std::abs(sp.position.z()) > 1e-9) continue;
      if (nearTheSphere(scene, (x + 0.5) / img.ppu, (y + 0.5) / img.ppu, 8.0)) continue;
      const double r = sp.position.head<2>().norm();
      if (r < r0 || r >= r1) continue;
      out.ink += img.ink[static_cast<size_t>(y) * img.cols + x];
      ++out.pixels;
    }
  if (out.pixels > 0) out.ink /= static_cast<double>(out.pixels);
  return out;
}

const char* styleName(StrokeStyle s) { return s == StrokeStyle::Paper ? "paper" : "lines"; }

TEST(CastShadow, TheSphereShadowsTheDiscBelowItAndNotItself) {
  const TriangleSoup soup = sphereOverPlane();
  const CastShadow shadow(soup, kDown);
  long inDisc = 0, lit = 0;
  for (double x = -2.9; x <= 2.9; x += 0.1)
    for (double y = -2.9; y <= 2.9; y += 0.1) {
      const double r = std::hypot(x, y);
      if (r < 0.9) {
        ++inDisc;
        EXPECT_FALSE(shadow.lit(Vec3(x, y, 0), 1.0)) << x << "," << y;
      } else if (r > 1.1) {
        ++lit;
        EXPECT_TRUE(shadow.lit(Vec3(x, y, 0), 1.0)) << x << "," << y;
      }
    }
  EXPECT_GT(inDisc, 200);
  EXPECT_GT(lit, 2000);
  // The sphere's upper half is lit (no acne, even at grazing light); its lower half is
  // behind the upper half from the light.
  const Vec3 c(0, 0, 1.6);
  for (size_t v = 0; v < soup.positions.size(); ++v) {
    const Vec3 n = soup.positions[v] - c;
    if (n.norm() > 1.01) continue;  // the plane
    if (n.z() > 0.02) {
      EXPECT_TRUE(shadow.lit(soup.positions[v], n.z())) << n.transpose();
    } else if (n.z() < -0.2) {
      EXPECT_FALSE(shadow.lit(soup.positions[v], 0.5)) << n.transpose();
    }
  }
}

TEST(CastShadow, TheShadowTakesTheDarkestTone) {
  const TriangleSoup soup = sphereOverPlane();
  const CastShadow shadow(soup, kDown);
  const IllustrationParams p = litFromAbove(StrokeStyle::Lines, true);
  Tone lit;
  lit.view = 0.8;
  lit.light = 1.0;
  lit.level = classifyTone(lit.view, lit.light, p);
  const Tone under = withCastShadow(lit, Vec3(0.2, 0.1, 0), shadow, p);
  EXPECT_EQ(under.light, 0.0);
  EXPECT_EQ(under.level, ToneLevel::Shadow);
  const ToneMap map = toneMapFor(p);
  EXPECT_EQ(familiesAt(map, under.light), map.levels.back().families);
  EXPECT_GE(targetTone(map, under.light), map.levels.back().tone);
  const Tone away = withCastShadow(lit, Vec3(2.5, 0, 0), shadow, p);
  EXPECT_EQ(away.light, 1.0);
  EXPECT_EQ(away.level, ToneLevel::Highlight);
  Tone facingAway = lit;  // a surface turned from the light keeps its own (darkest) cosine
  facingAway.light = -0.3;
  EXPECT_EQ(withCastShadow(facingAway, Vec3(0.2, 0.1, 0), shadow, p).light, -0.3);
}

// The drawing: the disc under the sphere is cross-hatched at the darkest tone with
// --shadows and as white as the lit plane without; the sphere's top stays white; the
// silhouette strokes do not change (the shadow's border is drawn by the hatching only);
// the target tone holds the shadow.
TEST(CastShadow, TheDrawingInksTheShadowOnThePlane) {
  const Scene scene = shadowScene();
  for (StrokeStyle style : {StrokeStyle::Lines, StrokeStyle::Paper}) {
    SCOPED_TRACE(styleName(style));
    IllustrationParams with = litFromAbove(style, true), without = litFromAbove(style, false);
    with.targetToneCols = static_cast<int>(kPage);
    const Illustration a = illustrateScene(scene, with), b = illustrateScene(scene, without);
    const InkImage ia = inkImage(a, scene.camera, 1.0), ib = inkImage(b, scene.camera, 1.0);
    const PlaneInk discA = planeInk(scene, ia, 0.0, 0.8), ringA = planeInk(scene, ia, 1.3, 2.8);
    const PlaneInk discB = planeInk(scene, ib, 0.0, 0.8);
    std::printf("[ shadow ] %s: disc ink %.3f (%ld px), lit plane %.3f (%ld px); without --shadows disc %.3f\n",
                styleName(style), discA.ink, discA.pixels, ringA.ink, ringA.pixels, discB.ink);
    ASSERT_GT(discA.pixels, 2000);
    ASSERT_GT(ringA.pixels, 30000);
    EXPECT_GT(discA.ink, 0.3);
    EXPECT_GT(discA.ink, 10.0 * ringA.ink + 0.1);
    EXPECT_LT(discB.ink, 0.05);
    EXPECT_GT(a.cross.strokes.size(), b.cross.strokes.size());  // cross-hatched
    // Silhouette strokes follow the view only.
    ASSERT_EQ(a.silhouette.strokes.size(), b.silhouette.strokes.size());
    for (size_t i = 0; i < a.silhouette.strokes.size(); ++i)
      EXPECT_EQ(a.silhouette.strokes[i].points, b.silhouette.strokes[i].points);
    // The sphere's top (normal within 25 degrees of the light) is a lit highlight: no ink.
    const Vec3 c(0, 0, 1.6);
    long topPixels = 0;
    double topInk = 0.0;
    const StrokeVisibility vis(scene.soup, scene.camera, *scene.depth);
    for (int y = 0; y < ia.rows; ++y)
      for (int x = 0; x < ia.cols; ++x) {
        const SurfacePoint sp = vis.surfaceAt(x + 0.5, y + 0.5);
        if (sp.triangle < 0 || (sp.position - c).normalized().z() < std::cos(25.0 * M_PI / 180.0)) continue;
        ++topPixels;
        topInk += ia.ink[static_cast<size_t>(y) * ia.cols + x];
      }
    ASSERT_GT(topPixels, 2000);
    EXPECT_LT(topInk / topPixels, 0.01);
    // The target tone: the map's darkest tone in the disc, white on the lit plane.
    ASSERT_EQ(a.target.cols, static_cast<int>(kPage));
    const double darkest = targetTone(toneMapFor(with), 0.0);
    long darkInDisc = 0, discPixels = 0;
    for (int y = 0; y < a.target.rows; ++y)
      for (int x = 0; x < a.target.cols; ++x) {
        const SurfacePoint sp = vis.surfaceAt(x + 0.5, y + 0.5);
        if (sp.triangle < 0 || std::abs(sp.position.z()) > 1e-9) continue;
        const double r = sp.position.head<2>().norm(), t = a.target.tone[static_cast<size_t>(y) * a.target.cols + x];
        if (r < 0.8) {
          ++discPixels;
          darkInDisc += std::abs(t - darkest) < 1e-6 ? 1 : 0;
        }
        if (r > 1.3) {
          EXPECT_EQ(t, 0.0f);
        }
      }
    EXPECT_EQ(darkInDisc, discPixels);
  }
}

TEST(CastShadow, EveryMeshOfTheSuite) {
  const Vec3 light = Vec3(1, -2, -1.5).normalized();
  for (const NamedMesh& m : meshSuite()) {
    const Scene scene = makeScene(m.soup, CameraParams{}, 2000);
    const CastShadow shadow(scene.soup, light);
    for (StrokeStyle style : {StrokeStyle::Lines, StrokeStyle::Paper}) {
      SCOPED_TRACE(m.name + " " + styleName(style));
      IllustrationParams p = defaultParams(style);
      p.light = light;
      p.shadows = true;
      Illustration ill;
      ASSERT_NO_THROW(ill = illustrate(scene.soup, *scene.index, scene.particles, scene.camera, *scene.depth, p,
                                       &shadow));
      const Quality q = measure(scene, ill, p, false);
      std::printf("[ suite shadows ] %-14s %-5s %s\n", m.name.c_str(), styleName(style), describe(q).c_str());
      EXPECT_LT(q.inkOff, 0.01);
      EXPECT_GT(ill.hatch.strokes.size(), 10u);
    }
  }
}

// Distance in pixels (chamfer 3-4, within ~8%) from each pixel to the nearest pixel where
// `from` is set; row-major cols x rows.
std::vector<double> distanceTo(const std::vector<char>& from, int cols, int rows) {
  std::vector<double> d(from.size(), 1e9);
  for (size_t i = 0; i < from.size(); ++i)
    if (from[i]) d[i] = 0.0;
  auto relax = [&](int x, int y, int dx, int dy, double w) {
    const int u = x + dx, v = y + dy;
    if (u < 0 || v < 0 || u >= cols || v >= rows) return;
    double& here = d[static_cast<size_t>(y) * cols + x];
    here = std::min(here, d[static_cast<size_t>(v) * cols + u] + w);
  };
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      relax(x, y, -1, 0, 1.0), relax(x, y, 0, -1, 1.0), relax(x, y, -1, -1, 4.0 / 3), relax(x, y, 1, -1, 4.0 / 3);
  for (int y = rows - 1; y >= 0; --y)
    for (int x = cols - 1; x >= 0; --x)
      relax(x, y, 1, 0, 1.0), relax(x, y, 0, 1, 1.0), relax(x, y, 1, 1, 4.0 / 3), relax(x, y, -1, 1, 4.0 / 3);
  return d;
}

// The lines of the lit plane run up to the shadow's cross-hatching: no white band along the
// border, on either side. Light from above at an angle, so the lit plane is a midtone drawn
// by the direction family and the shadow (an ellipse in front of the sphere) by three.
// Mean ink within 1 mm of the border against the mean ink over 4 mm from it, each side.
TEST(CastShadow, NoWhiteBandAlongTheShadowBorder) {
  const Scene scene = shadowScene();
  const Vec3 light = Vec3(0.6, -0.5, -1.0).normalized();
  IllustrationParams p = defaultParams(StrokeStyle::Lines);
  p.light = light;
  p.shadows = true;
  const CastShadow shadow(scene.soup, light);
  const Illustration ill =
      illustrate(scene.soup, *scene.index, scene.particles, scene.camera, *scene.depth, p, &shadow);
  const InkImage img = inkImage(ill, scene.camera, 1.0);
  const StrokeVisibility vis(scene.soup, scene.camera, *scene.depth);
  const size_t n = static_cast<size_t>(img.cols) * img.rows;
  std::vector<char> plane(n, 0), dark(n, 0), lit(n, 0);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const SurfacePoint sp = vis.surfaceAt(x + 0.5, y + 0.5);
      if (sp.triangle < 0 || std::abs(sp.position.z()) > 1e-9) continue;
      const size_t i = static_cast<size_t>(y) * img.cols + x;
      const bool inLight = shadow.lit(sp.position, -light.z());
      (inLight ? lit : dark)[i] = 1;
      plane[i] = !nearTheSphere(scene, x + 0.5, y + 0.5, 8.0);
    }
  const std::vector<double> toDark = distanceTo(dark, img.cols, img.rows), toLit = distanceTo(lit, img.cols, img.rows);
  const double mm = kUnitsPerMm;  // pixels per mm at 1 pixel per drawing unit
  for (bool side : {true, false}) {  // the lit side, then the shadow's
    const std::vector<double>& d = side ? toDark : toLit;
    const std::vector<char>& mine = side ? lit : dark;
    double band = 0.0, far = 0.0;
    long bandPixels = 0, farPixels = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!plane[i] || !mine[i]) continue;
      if (d[i] <= 1.0 * mm) band += img.ink[i], ++bandPixels;
      else if (d[i] > 4.0 * mm) far += img.ink[i], ++farPixels;
    }
    ASSERT_GT(bandPixels, 300);
    ASSERT_GT(farPixels, 2000);
    band /= bandPixels, far /= farPixels;
    std::printf("[ shadow border ] %s side: ink within 1 mm %.3f (%ld px), over 4 mm away %.3f (%ld px)\n",
                side ? "lit" : "shadow", band, bandPixels, far, farPixels);
    EXPECT_GT(band, 0.8 * far);
  }
}

// A convex surface casts no shadow on itself: every point facing the light is lit, on a
// welded sphere, an unevenly meshed one and a soup of unwelded triangles.
TEST(CastShadow, NoAcneOnConvexSurfaces) {
  for (const NamedMesh& m : meshSuite()) {
    if (m.name != "icosphere" && m.name != "uneven_sphere" && m.name != "soup_sphere") continue;
    for (const Vec3& light : {Vec3(0, 0, -1), Vec3(1, -2, -1.5).normalized(), Vec3(0.3, 1, 0).normalized()}) {
      const CastShadow shadow(m.soup, light);
      long tested = 0;
      for (const Tri& f : m.soup.triangles) {
        const Vec3 centroid = (m.soup.positions[f[0]] + m.soup.positions[f[1]] + m.soup.positions[f[2]]) / 3.0;
        const double cosLight = -centroid.normalized().dot(light);
        if (cosLight < 0.02) continue;
        ++tested;
        EXPECT_TRUE(shadow.lit(centroid, cosLight)) << m.name << " " << centroid.transpose();
      }
      EXPECT_GT(tested, static_cast<long>(m.soup.triangles.size() / 3)) << m.name;
    }
  }
}

TEST(CastShadow, SameStrokesForAnyThreadCount) {
  const Scene scene = shadowScene();
  const IllustrationParams p = litFromAbove(StrokeStyle::Lines, true);
  omp_set_num_threads(1);
  const Illustration a = illustrateScene(scene, p);
  omp_set_num_threads(2);
  const Illustration b = illustrateScene(scene, p);
  for (auto [la, lb] : {std::pair{&a.hatch, &b.hatch}, {&a.cross, &b.cross}}) {
    ASSERT_EQ(la->strokes.size(), lb->strokes.size());
    for (size_t i = 0; i < la->strokes.size(); ++i) ASSERT_EQ(la->strokes[i].points, lb->strokes[i].points);
  }
}

TEST(CastShadow, ShadowsNeedALight) {
  IllustrationParams p = defaultParams(StrokeStyle::Lines);
  p.shadows = true;
  EXPECT_THROW(validateIllustrationParams(p), Error);
  p.light = kDown;
  EXPECT_NO_THROW(validateIllustrationParams(p));
}

}  // namespace
}  // namespace hatch::test
