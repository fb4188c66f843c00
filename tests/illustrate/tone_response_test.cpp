// The tone response of both styles: the ink seen from afar follows the target tone over the
// whole range, light tenths and dark ones, on shapes with wide and thin dark regions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "hatch/illustrate/illustrate.h"
#include "hatch/mesh/load.h"
#include "hatch/seed/seed.h"
#include "hatch/sph/solver.h"
#include "mesh_suite.h"
#include "scene.h"

namespace hatch {
namespace {

using test::kUnitsPerMm;

// Gaussian blur of the ink over the model only (normalised convolution, as
// ../shared/referee does: the paper around the silhouette does not lighten the rim).
std::vector<double> blurInside(const std::vector<double>& img, const std::vector<double>& mask, int cols, int rows,
                               double sigma) {
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> w(2 * r + 1);
  for (int k = -r; k <= r; ++k) w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
  auto blur = [&](const std::vector<double>& in) {
    std::vector<double> tmp(in.size(), 0.0), out(in.size(), 0.0);
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<double>& src = pass == 0 ? in : tmp;
      std::vector<double>& dst = pass == 0 ? tmp : out;
      for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
          double s = 0.0;
          for (int k = -r; k <= r; ++k) {
            const int xx = pass == 0 ? x + k : x, yy = pass == 0 ? y : y + k;
            if (xx >= 0 && yy >= 0 && xx < cols && yy < rows) s += w[k + r] * src[static_cast<size_t>(yy) * cols + xx];
          }
          dst[static_cast<size_t>(y) * cols + x] = s;
        }
    }
    return out;
  };
  std::vector<double> masked(img.size());
  for (size_t i = 0; i < img.size(); ++i) masked[i] = img[i] * mask[i];
  const std::vector<double> num = blur(masked), den = blur(mask);
  std::vector<double> out(img.size(), 0.0);
  for (size_t i = 0; i < img.size(); ++i) out[i] = den[i] > 1e-9 ? num[i] / den[i] : 0.0;
  return out;
}

struct Tenths {
  double target[10] = {}, ink[10] = {};
  long count[10] = {};
};

// Mean target and mean ink, both blurred 2 mm (../shared/referee's `match` scale: what is
// seen from afar, so the target's own steps and borders blur alike), per tenth of the
// target, over the pixels whose whole 2 mm neighbourhood (2 sigma) sees the model.
Tenths tenthsOf(const test::Scene& scene, const IllustrationParams& params) {
  IllustrationParams p = params;
  const double ppu = 1.0;  // pixels per drawing unit: 3.8 px per mm (the rasterizer's coverage is area)
  p.targetToneCols = static_cast<int>(scene.camera.width * ppu);
  const Illustration ill = test::illustrateScene(scene, p);
  const test::InkImage ink = test::inkImage(ill, scene.camera, ppu);
  EXPECT_EQ(ink.cols, ill.target.cols);
  EXPECT_EQ(ink.rows, ill.target.rows);
  std::vector<double> mask(ink.ink.size(), 0.0);
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x)
      mask[static_cast<size_t>(y) * ink.cols + x] = scene.depth->triangleAt((x + 0.5) / ppu, (y + 0.5) / ppu) >= 0;
  const double sigma = 2.0 * kUnitsPerMm * ppu;
  const std::vector<double> far = blurInside(ink.ink, mask, ink.cols, ink.rows, sigma);
  const std::vector<double> wanted =
      blurInside(std::vector<double>(ill.target.tone.begin(), ill.target.tone.end()), mask, ink.cols, ink.rows, sigma);
  const int margin = static_cast<int>(std::ceil(2.0 * sigma));
  Tenths t;
  for (int y = margin; y + margin < ink.rows; ++y)
    for (int x = margin; x + margin < ink.cols; ++x) {
      bool inside = true;
      for (int dy = -margin; dy <= margin && inside; dy += margin / 2)
        for (int dx = -margin; dx <= margin && inside; dx += margin / 2)
          inside = mask[static_cast<size_t>(y + dy) * ink.cols + x + dx] > 0.0;
      if (!inside) continue;
      const size_t i = static_cast<size_t>(y) * ink.cols + x;
      const double target = ill.target.tone[i];
      if (target <= 0.0) continue;  // the highlight: white, checked by the referee's `bright`
      const int b = std::min(9, static_cast<int>(target * 10.0));
      t.target[b] += wanted[i];
      t.ink[b] += far[i];
      ++t.count[b];
    }
  for (int b = 0; b < 10; ++b)
    if (t.count[b] > 0) {
      t.target[b] /= static_cast<double>(t.count[b]);
      t.ink[b] /= static_cast<double>(t.count[b]);
    }
  return t;
}

// On a page-filling sphere (wide regions of every tone) and a torus seen from above at an
// angle (a dark inner rim a few mm wide, where one family of lines along it fits only a
// few lines), the default (smooth) map, lines style: per tenth of the target with enough
// pixels, the blurred ink rises with the target and lies within kTolerance (relative) of
// it, light tenths and dark ones alike; but for the tenth at the highlight's edge, where
// the lines fade in over the stagger of their ends (hatch_lines.cpp, kStagger) by design.
TEST(ToneResponse, LinesInkFollowsTheTargetInLightAndDarkTenths) {
  constexpr double kTolerance = 0.15;  // relative: 0.3 -> [0.255, 0.345]
  constexpr long kMinPixels = 400;     // ~28 mm^2 at 3.8 px per mm
  struct Shape {
    const char* name;
    test::Scene scene;
  };
  const Shape shapes[] = {{"sphere", test::makeScene(test::icosphere(5), CameraParams{}, 25000)},
                          {"torus", test::makeScene(test::torus(1.0, 0.35, 144, 72), CameraParams{}, 25000)}};
  for (const Shape& shape : shapes) {
    SCOPED_TRACE(shape.name);
    IllustrationParams p = test::defaultParams(StrokeStyle::Lines);
    p.toneMap = toneMapFor(p);
    const Tenths t = tenthsOf(shape.scene, p);
    double last = -1.0;
    int light = 0, dark = 0;
    const int border = static_cast<int>(10.0 * targetTone(*p.toneMap, p.theta1));  // the highlight's edge
    for (int b = 0; b < 10; ++b) {
      if (t.count[b] < kMinPixels) continue;
      std::printf("[ tone response ] %-6s target %.3f ink %.3f (%ld px)\n", shape.name, t.target[b], t.ink[b],
                  t.count[b]);
      EXPECT_GT(t.ink[b], last) << "tenth " << b;
      last = t.ink[b];
      if (b == border) continue;
      EXPECT_NEAR(t.ink[b], t.target[b], kTolerance * t.target[b]) << "tenth " << b;
      (t.target[b] < 0.4 ? light : dark) += 1;
    }
    EXPECT_GE(light, 2);  // the test sees both ends of the range
    EXPECT_GE(dark, 2);
  }
}

// The light tenths, where the direction family draws alone, on the sphere and the torus each
// seen at two elevations: the ink follows the target within kTolerance whatever the lines'
// convergence on the page (radial on the sphere toward the point facing the eye, along and
// across the foreshortened torus). Spacing the lines at pen / coverage times one fixed gain
// over-inked the sphere's 0.35 tenth by 14%.
TEST(ToneResponse, LinesLightTenthsFollowTheTargetAtTwoViewAngles) {
  constexpr double kTolerance = 0.07;  // relative
  constexpr long kMinPixels = 400;
  for (double elevation : {20.0, 60.0}) {
    CameraParams view;
    view.elevationDeg = elevation;
    const std::pair<const char*, TriangleSoup> shapes[] = {{"sphere", test::icosphere(5)},
                                                            {"torus", test::torus(1.0, 0.35, 144, 72)}};
    for (const auto& [name, soup] : shapes) {
      SCOPED_TRACE(std::string(name) + " at elevation " + std::to_string(static_cast<int>(elevation)));
      IllustrationParams p = test::defaultParams(StrokeStyle::Lines);
      p.toneMap = toneMapFor(p);
      const Tenths t = tenthsOf(test::makeScene(soup, view, 25000), p);
      const int border = static_cast<int>(10.0 * targetTone(*p.toneMap, p.theta1));  // the highlight's edge
      int light = 0;
      for (int b = border + 1; b < 10; ++b) {
        if (t.count[b] < kMinPixels || t.target[b] >= 0.4) continue;
        std::printf("[ light tenths ] %-6s el %2.0f target %.3f ink %.3f (%ld px)\n", name, elevation, t.target[b],
                    t.ink[b], t.count[b]);
        EXPECT_NEAR(t.ink[b], t.target[b], kTolerance * t.target[b]) << "tenth " << b;
        ++light;
      }
      EXPECT_GE(light, 2);
    }
  }
}

// The paper style counts each particle's segments for the share of the page its spacing
// gives it; where the fluid has moved the particles into clumps and gaps, segments overlap
// in the clumps and the gaps stay light, so the midtones fell short (here, per tenth of the
// target 0.25 / 0.34 / 0.42 / 0.44: ink 0.23 / 0.30 / 0.37 / 0.39, 7-12% under).
// What the page still lacks of the target, beyond one segment's grain, is measured and
// added (paper_strokes.cpp, shortfall): on spot through the real pipeline (seedParticles
// -> SphSolver), each tenth of the target with enough pixels gets ink rising with it, the
// midtones within kTolerance of it (measured: 3-7% under).
TEST(ToneResponse, PaperMidtonesFollowTheTargetAfterTheFluid) {
  constexpr double kTolerance = 0.09;  // relative
  constexpr long kMinPixels = 400;
  const std::string path = test::dataPath("spot.obj");
  if (path.empty()) GTEST_SKIP() << "data/spot.obj missing";
  test::Scene scene = test::makeScene(loadMesh(path), CameraParams{}, 100);
  SeedParams seed;
  seed.particles = 15000;
  SphParams sph;
  sph.gravityDirection = scene.camera.forward;
  SphSolver solver(seedParticles(scene.soup, *scene.index, seed), *scene.index, sph);
  solver.run();
  scene.particles = solver.particles();
  IllustrationParams p = test::defaultParams(StrokeStyle::Paper);
  p.toneMap = toneMapFor(p);
  const Tenths t = tenthsOf(scene, p);
  const int border = static_cast<int>(10.0 * targetTone(*p.toneMap, p.theta1));  // the highlight's edge
  double last = -1.0;
  int midtones = 0;
  for (int b = border + 1; b < 10; ++b) {
    if (t.count[b] < kMinPixels) continue;
    std::printf("[ paper tone ] spot target %.3f ink %.3f (%ld px)\n", t.target[b], t.ink[b], t.count[b]);
    EXPECT_GT(t.ink[b], last) << "tenth " << b;
    last = t.ink[b];
    if (t.target[b] >= 0.45) continue;  // the rims: the blur mixes them with the lighter inside
    EXPECT_NEAR(t.ink[b], t.target[b], kTolerance * t.target[b]) << "tenth " << b;
    ++midtones;
  }
  EXPECT_GE(midtones, 2);
}

}  // namespace
}  // namespace hatch
