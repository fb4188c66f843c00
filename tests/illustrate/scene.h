#pragma once
// Test scenes for the illustrate stage: a soup seen by a camera with its depth
// buffer and particles, plus the quality measures of the drawing (tone rank
// correlation, ink off the silhouette, structure-tensor coherence).
// Drawing coordinates are Camera::toDrawing's; page 800 x 800 px (unitsPerMm = 96 / 25.4).

#include <memory>
#include <string>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/core/particles.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch::test {

constexpr double kPage = 800.0;
constexpr double kUnitsPerMm = 96.0 / 25.4;

struct Scene {
  TriangleSoup soup;
  std::unique_ptr<TriangleIndex> index;
  Camera camera;
  std::unique_ptr<DepthBuffer> depth;
  ParticleSet particles;
};

// Particles for the tests, independent of the seed and sph modules: greedy
// Poisson-disk thinning of area-weighted random surface samples (fixed RNG seed),
// velocity = projected gravity g - (g.n) n with g = `gravity` (the baseline field).
ParticleSet sampleParticles(const TriangleSoup& soup, const TriangleIndex& index, int count, const Vec3& gravity);

// Soup -> scene: camera (page kPage square), depth buffer at render()'s resolution,
// `count` particles with gravity along the view.
Scene makeScene(TriangleSoup soup, const CameraParams& view = {}, int count = 8000);

IllustrationParams defaultParams(StrokeStyle style);
Illustration illustrateScene(const Scene& scene, const IllustrationParams& params);

// Ink coverage in [0, 1] (1 = black) of the hatch, cross and silhouette layers,
// `ppu` pixels per drawing unit, row-major.
struct InkImage {
  int cols = 0, rows = 0;
  double ppu = 1.0;
  std::vector<double> ink;
};
InkImage inkImage(const Illustration& ill, const Camera& camera, double ppu);

struct Quality {
  double spearman = 0.0;      // rank correlation, blurred ink density vs blurred Lambert darkness
  double inkOff = 0.0;        // fraction of the ink farther than one thick stroke from the model
  double coherence = 0.0;     // ink-weighted mean structure-tensor coherence of the ink
  double hatchCoherence = 0.0;  // the same, of the hatch layer (direction field) alone
  double inkArea = 0.0;       // inked area / visible model area
  double meanStroke = 0.0;    // mean length of the hatch layer's strokes, mm (stroke continuity)
  double levelInk[4] = {0, 0, 0, 0};  // mean ink coverage per tone level (from the Lambert cosine)
};
// Measures the drawing against the headlight Lambertian darkness of the scene.
// withCoherence = false skips the (slow) coherence measures.
Quality measure(const Scene& scene, const Illustration& ill, const IllustrationParams& params,
                bool withCoherence = true);
std::string describe(const Quality& q);

}  // namespace hatch::test
