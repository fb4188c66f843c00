// The illustration end to end: tone fidelity, ink off the silhouette, occlusion,
// coherence, the mesh suite, statistics, determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "hatch/core/error.h"
#include "hatch/illustrate/tone.h"
#include "hatch/mesh/load.h"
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

std::vector<ModelCase> qualityModels() {
  std::vector<ModelCase> out = {{"sphere", icosphere(4)}, {"torus", torus(1.0, 0.4, 96, 48)}};
  const std::string spot = dataPath("spot.obj");
  if (!spot.empty()) out.push_back({"spot", loadMesh(spot)});
  return out;
}

TEST(Illustrate, ToneInkAndCoherencePerModelAndStyle) {
  for (const ModelCase& m : qualityModels()) {
    const Scene scene = makeScene(m.soup, CameraParams{}, 12000);
    double coherence[2] = {0, 0};
    for (StrokeStyle style : {StrokeStyle::Paper, StrokeStyle::Lines}) {
      SCOPED_TRACE(m.name + " " + styleName(style));
      const IllustrationParams p = defaultParams(style);
      const Illustration ill = illustrateScene(scene, p);
      const Quality q = measure(scene, ill, p);
      std::printf("[ quality ] %-6s %-5s %s\n", m.name.c_str(), styleName(style), describe(q).c_str());
      dump(ill, scene.camera, m.name + "_" + styleName(style));
      EXPECT_GT(q.spearman, 0.8);
      EXPECT_LT(q.inkOff, 0.01);
      EXPECT_LT(q.levelInk[0], q.levelInk[1]);  // highlight < midtone < shadow
      EXPECT_LT(q.levelInk[1], q.levelInk[2]);
      EXPECT_LT(q.levelInk[0], 0.02);           // highlights stay (nearly) white
      coherence[style == StrokeStyle::Lines] = q.coherence;
    }
    EXPECT_GT(coherence[1], coherence[0] + 0.1) << m.name;
  }
}

}  // namespace
}  // namespace hatch::test
