// The illustration end to end: tone fidelity, ink off the silhouette, occlusion,
// coherence, the mesh suite, statistics, determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "hatch/core/error.h"
#include "illustrate/strokes.h"
#include "hatch/illustrate/tone.h"
#include "hatch/mesh/load.h"
#include "hatch/seed/seed.h"
#include "hatch/sph/solver.h"
#include "support/mesh_suite.h"
#include "scene.h"

namespace hatch::test {
namespace {

const char* styleName(StrokeStyle s) { return s == StrokeStyle::Paper ? "paper" : "lines"; }

// HATCH_ILLUSTRATE_DUMP=<dir>: writes the ink image as <dir>/<name>.pgm for looking at.
void dump(const Illustration& ill, const Camera& cam, const std::string& name) {
  const char* dir = std::getenv("HATCH_ILLUSTRATE_DUMP");
  if (!dir) return;
  const InkImage img = inkImage(ill, cam, 1.0);
  std::ofstream f(std::string(dir) + "/" + name + ".pgm", std::ios::binary);
  f << "P5\n" << img.cols << " " << img.rows << "\n255\n";
  for (double v : img.ink) f.put(static_cast<char>(255 - static_cast<int>(std::lround(255 * v))));
}

struct ModelCase {
  std::string name;
  TriangleSoup soup;
};

// HATCH_ILLUSTRATE_MODELS=spot,torus: only those of the quality models (for looking at one).
std::vector<ModelCase> qualityModels() {
  std::vector<ModelCase> all = {{"sphere", icosphere(4)}, {"torus", torus(1.0, 0.4, 96, 48)}};
  const std::string spot = dataPath("spot.obj");
  if (!spot.empty()) all.push_back({"spot", loadMesh(spot)});
  const char* only = std::getenv("HATCH_ILLUSTRATE_MODELS");
  if (!only) return all;
  std::vector<ModelCase> out;
  for (ModelCase& m : all)
    if (("," + std::string(only) + ",").find("," + m.name + ",") != std::string::npos) out.push_back(std::move(m));
  return out;
}

TEST(Illustrate, ToneInkAndCoherencePerModelAndStyle) {
  for (const ModelCase& m : qualityModels()) {
    const Scene scene = makeScene(m.soup, CameraParams{}, 12000);
    double coherence[2] = {0, 0}, stroke[2] = {0, 0};
    for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
      SCOPED_TRACE(m.name + " " + styleName(style));
      const IllustrationParams p = defaultParams(style);
      const Illustration ill = illustrateScene(scene, p);
      const Quality q = measure(scene, ill, p);
      std::printf("[ quality ] %-6s %-5s %s\n", m.name.c_str(), styleName(style), describe(q).c_str());
      dump(ill, scene.camera, m.name + "_" + styleName(style));
      if (std::getenv("HATCH_ILLUSTRATE_DUMP")) std::printf("            %s\n", ill.stats.dump().c_str());
      EXPECT_GT(q.spearman, 0.8);
      EXPECT_LT(q.inkOff, 0.01);
      EXPECT_LT(q.levelInk[0], q.levelInk[1]);  // highlight < midtone < shadow
      EXPECT_LT(q.levelInk[1], q.levelInk[2]);
      EXPECT_LT(q.levelInk[0], 0.1 * q.levelInk[1]);  // highlights stay (nearly) white
      coherence[style == StrokeStyle::Lines] = q.coherence;
      stroke[style == StrokeStyle::Lines] = q.meanStroke;
    }
    // The structure tensor sees the orientation of the ink, which both styles take from
    // the same field: the lines are at least as coherent; their strokes are far longer
    // than the paper's segments (whose length grows up to 3 x where the tone map needs
    // more ink than one segment per particle gives: paper_strokes.cpp).
    EXPECT_GT(coherence[1], coherence[0] - 0.02) << m.name;
    EXPECT_GT(stroke[1], 5.0 * IllustrationParams{}.segmentLength) << m.name;
    EXPECT_GT(stroke[1], 3.0 * stroke[0]) << m.name;
  }
}

// The real pipeline: seedParticles -> SphSolver (gravity along the view, eq. 7 normals
// computed) -> illustrate, with triangle and SPH normals, both styles.
TEST(Illustrate, SeededSphFieldOnSpot) {
  const std::string path = dataPath("spot.obj");
  if (path.empty()) GTEST_SKIP() << "data/spot.obj missing";
  Scene scene = makeScene(loadMesh(path), CameraParams{}, 100);
  SeedParams seed;
  seed.particles = 15000;
  SphParams sph;
  sph.gravityDirection = scene.camera.forward;
  sph.sphNormals = true;
  SphSolver solver(seedParticles(scene.soup, *scene.index, seed), *scene.index, sph);
  solver.run();
  scene.particles = solver.particles();
  for (NormalSource normals : {NormalSource::Triangle, NormalSource::Sph})
    for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
      IllustrationParams p = defaultParams(style);
      p.normals = normals;
      const Illustration ill = illustrateScene(scene, p);
      const Quality q = measure(scene, ill, p);
      const char* nn = normals == NormalSource::Sph ? "sph" : "triangle";
      std::printf("[ quality ] spot+sph %-8s %-5s %s\n", nn, styleName(style), describe(q).c_str());
      dump(ill, scene.camera, std::string("spot_sph_") + nn + "_" + styleName(style));
      SCOPED_TRACE(std::string(nn) + " " + styleName(style));
      EXPECT_LT(q.inkOff, 0.01);
      if (normals == NormalSource::Triangle) {
        EXPECT_GT(q.spearman, 0.8);
      }
      EXPECT_LT(q.levelInk[0], q.levelInk[2]);
    }
}

// A light from the left of the view darkens the right half of a sphere.
TEST(Illustrate, LightSetsTheSide) {
  CameraParams view;
  view.azimuthDeg = 0.0;
  view.elevationDeg = 0.0;
  const Scene scene = makeScene(icosphere(4), view, 6000);
  const Vec3 right = scene.camera.view.block<1, 3>(0, 0).transpose();
  for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
    IllustrationParams p = defaultParams(style);
    p.light = Vec3(right + scene.camera.forward).normalized();  // travelling to the right and into the scene
    const InkImage img = inkImage(illustrateScene(scene, p), scene.camera, 1.0);
    double half[2] = {0, 0};
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) half[x >= img.cols / 2] += img.ink[static_cast<size_t>(y) * img.cols + x];
    std::printf("[ light ] %s: ink left %.0f right %.0f\n", styleName(style), half[0], half[1]);
    EXPECT_GT(half[1], 2.0 * half[0]) << styleName(style);
  }
}

// The built-in tone maps compared (printed; the default must not be worse on tone).
TEST(Illustrate, SmoothToneMapVersusPaperSteps) {
  for (const ModelCase& m : qualityModels()) {
    const Scene scene = makeScene(m.soup, CameraParams{}, 12000);
    double rho[2] = {0, 0};
    for (int smooth : {0, 1}) {
      IllustrationParams p = defaultParams(StrokeStyle::Lines);
      p.toneMap = builtinToneMap(smooth ? "smooth" : "paper", p.theta1, p.theta2, p.penWidth, p.spacing,
                                 p.crossSpacing);
      const Quality q = measure(scene, illustrateScene(scene, p), p);
      std::printf("[ quality ] %-6s lines %-10s %s\n", m.name.c_str(), smooth ? "smooth" : "paper", describe(q).c_str());
      rho[smooth] = q.spearman;
    }
    EXPECT_GE(rho[1], rho[0] - 0.01) << m.name;
  }
}

// Ink of the illustration inside the front sphere's highlight, shrunk by a stroke
// width: strokes of the back sphere must stop where the front sphere hides them.
TEST(Illustrate, BackSphereInkStopsAtTheFrontSphere) {
  const TriangleSoup soup = twoSpheres();
  const int frontFirst = static_cast<int>(icosphere(3).triangles.size());  // merge(back, front)
  CameraParams view;
  view.azimuthDeg = 0.0;  // eye on +z, looking along -z
  view.elevationDeg = 0.0;
  const Scene scene = makeScene(soup, view, 10000);
  for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
    SCOPED_TRACE(styleName(style));
    const IllustrationParams p = defaultParams(style);
    const Illustration ill = illustrateScene(scene, p);
    const InkImage img = inkImage(ill, scene.camera, 1.0);
    const double margin = (p.silhouetteWidth + p.penWidth) * p.unitsPerMm;
    double ink = 0.0;
    long pixels = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        bool inside = true;  // every point within `margin` is front-sphere highlight
        for (int k = 0; k < 8 && inside; ++k) {
          const double a = k * M_PI / 4, cx = x + 0.5 + margin * std::cos(a), cy = y + 0.5 + margin * std::sin(a);
          const int t = scene.depth->triangleAt(cx, cy);
          if (t < frontFirst) { inside = false; break; }
          const Vec3 n = scene.index->normal(t);
          const Vec3 c = soup.positions[soup.triangles[t][0]];
          inside = viewCosine(scene.camera.viewDirection(c), orientTowardViewer(n, scene.camera.viewDirection(c))) >
                   p.theta1 + 0.05;
        }
        if (!inside) continue;
        ++pixels;
        ink += img.ink[static_cast<size_t>(y) * img.cols + x];
      }
    std::printf("[ occlusion ] %s: front highlight %ld px, ink %.2f px\n", styleName(style), pixels, ink);
    ASSERT_GT(pixels, 5000);
    EXPECT_LT(ink / pixels, 1e-3);
  }
}

TEST(Illustrate, EveryMeshOfTheSuite) {
  for (const NamedMesh& m : meshSuite()) {
    const Scene scene = makeScene(m.soup, CameraParams{}, 4000);
    for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
      SCOPED_TRACE(m.name + " " + styleName(style));
      const IllustrationParams p = defaultParams(style);
      Illustration ill;
      ASSERT_NO_THROW(ill = illustrateScene(scene, p));
      const Quality q = measure(scene, ill, p, false);
      std::printf("[ suite ] %-14s %-5s %s\n", m.name.c_str(), styleName(style), describe(q).c_str());
      EXPECT_LT(q.inkOff, 0.01);
      EXPECT_GT(ill.hatch.strokes.size(), 10u);
      EXPECT_GT(q.inkArea, 0.02);  // a soup or a non-manifold mesh still hatches
      for (const Layer* l : {&ill.hatch, &ill.cross, &ill.silhouette})
        for (const Stroke& st : l->strokes) {
          ASSERT_GE(st.points.size(), 2u);
          ASSERT_TRUE(st.widths.empty() || st.widths.size() == st.points.size());
          for (const Vec2& pt : st.points) ASSERT_TRUE(pt.allFinite());
        }
    }
  }
}

// Stats add up: every particle has one level or is hidden; stroke counts match the layers.
TEST(Illustrate, StatsCountParticlesAndStrokes) {
  const Scene scene = makeScene(torus(), CameraParams{}, 4000);
  for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
    const IllustrationParams p = defaultParams(style);
    const Illustration ill = illustrateScene(scene, p);
    const std::string js = ill.stats.dump();
    long sum = 0;
    for (const char* k : {"highlight", "midtone", "shadow", "silhouette", "hidden"}) {
      const std::string key = std::string("\"") + k + "\": ";
      const size_t at = js.find(key);
      ASSERT_NE(at, std::string::npos) << k << " in " << js;
      sum += std::stol(js.substr(at + key.size()));
    }
    EXPECT_EQ(sum, static_cast<long>(scene.particles.size())) << js;
    const std::string hatchKey = "\"hatch\": " + std::to_string(ill.hatch.strokes.size());
    EXPECT_NE(js.find(hatchKey), std::string::npos) << js;
    EXPECT_NE(js.find("samples_cut"), std::string::npos);
  }
}

TEST(Illustrate, SameStrokesForAnyThreadCount) {
  const Scene scene = makeScene(twoSpheres(), CameraParams{}, 4000);
  for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
    const IllustrationParams p = defaultParams(style);
    omp_set_num_threads(1);
    const Illustration a = illustrateScene(scene, p);
    omp_set_num_threads(2);
    const Illustration b = illustrateScene(scene, p);
    for (auto [la, lb] : {std::pair{&a.hatch, &b.hatch}, {&a.cross, &b.cross}, {&a.silhouette, &b.silhouette}}) {
      ASSERT_EQ(la->strokes.size(), lb->strokes.size());
      for (size_t i = 0; i < la->strokes.size(); ++i) {
        ASSERT_EQ(la->strokes[i].points, lb->strokes[i].points);
        ASSERT_EQ(la->strokes[i].widths, lb->strokes[i].widths);
      }
    }
  }
}

// Thick strokes: silhouettePasses parallel passes spanning silhouetteWidth; tapering at line ends.
TEST(Illustrate, ThickPassesAndTaper) {
  const Scene scene = makeScene(icosphere(4), CameraParams{}, 4000);
  IllustrationParams p = defaultParams(StrokeStyle::Lines);
  p.silhouettePasses = 3;
  const Illustration ill = illustrateScene(scene, p);
  ASSERT_GE(ill.silhouette.strokes.size(), 3u);
  ASSERT_EQ(ill.silhouette.strokes.size() % 3, 0u);
  // The rim is a few long lines along the contour: their middle passes run along most
  // of the sphere's outline (a circle whose diameter is the strokes' extent).
  double rimLength = 0.0, xMin = 1e300, xMax = -1e300;
  for (size_t i = 1; i < ill.silhouette.strokes.size(); i += 3) {
    rimLength += polylineLength(ill.silhouette.strokes[i].points);
    for (const Vec2& q : ill.silhouette.strokes[i].points) xMin = std::min(xMin, q.x()), xMax = std::max(xMax, q.x());
  }
  std::printf("[ rim ] %zu lines, %.0f of an outline of %.0f\n", ill.silhouette.strokes.size() / 3, rimLength,
              M_PI * (xMax - xMin));
  EXPECT_GT(rimLength, 0.7 * M_PI * (xMax - xMin));
  EXPECT_LT(ill.silhouette.strokes.size() / 3, 12u);
  const double pen = p.penWidth * p.unitsPerMm, wide = p.silhouetteWidth * p.unitsPerMm;
  for (size_t i = 0; i + 2 < ill.silhouette.strokes.size(); i += 3) {
    const Stroke &a = ill.silhouette.strokes[i], &c = ill.silhouette.strokes[i + 2];
    ASSERT_EQ(a.points.size(), c.points.size());
    if (a.points.size() == 2 || (a.points.front() - a.points.back()).norm() < 1.0) continue;
    // The outer passes lie (wide - pen) apart at the middle of the stroke.
    const size_t mid = a.points.size() / 2;
    EXPECT_NEAR((a.points[mid] - c.points[mid]).norm(), wide - pen, 0.05 * wide);
  }
  for (const Stroke& s : ill.hatch.strokes) {
    ASSERT_EQ(s.widths.size(), s.points.size());
    for (double w : s.widths) ASSERT_LE(w, pen * (1 + 1e-12));
  }
  // Line ends taper to kTaperMin x pen.
  long tapered = 0;
  for (const Stroke& s : ill.hatch.strokes)
    tapered +=
        std::abs(s.widths.front() - detail::kTaperMin * pen) < 1e-9 || std::abs(s.widths.back() - detail::kTaperMin * pen) < 1e-9;
  EXPECT_GT(tapered, static_cast<long>(ill.hatch.strokes.size() * 3 / 4));
  p.silhouettePasses = 1;
  const Illustration one = illustrateScene(scene, p);
  for (const Stroke& s : one.silhouette.strokes)
    for (double w : s.widths) ASSERT_DOUBLE_EQ(w, wide);
}

TEST(Illustrate, RejectsInvalidParams) {
  const Scene scene = makeScene(icosphere(2), CameraParams{}, 500);
  auto kindOf = [&](IllustrationParams p) {
    try {
      illustrateScene(scene, p);
    } catch (const Error& e) {
      return e.kind();
    }
    return Error::Kind::Runtime;
  };
  IllustrationParams p = defaultParams(StrokeStyle::Lines);
  p.theta2 = p.theta1;
  EXPECT_EQ(kindOf(p), Error::Kind::Usage);
  p = defaultParams(StrokeStyle::Lines);
  p.spacing = 0;
  EXPECT_EQ(kindOf(p), Error::Kind::Usage);
  p = defaultParams(StrokeStyle::Paper);
  p.light = Vec3::Zero();
  EXPECT_EQ(kindOf(p), Error::Kind::Usage);
  // Empty input: empty layers, no throw.
  const Illustration empty = illustrate(scene.soup, *scene.index, ParticleSet{}, scene.camera, *scene.depth,
                                        defaultParams(StrokeStyle::Lines));
  EXPECT_TRUE(empty.hatch.strokes.empty() && empty.cross.strokes.empty() && empty.silhouette.strokes.empty());
}

}  // namespace
}  // namespace hatch::test
