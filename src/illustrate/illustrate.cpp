// The illustration stage (paper section 4): fields, tone, visibility, strokes.
#include "hatch/illustrate/illustrate.h"

#include <cmath>

#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/cast_shadow.h"
#include "hatch/illustrate/cross_field.h"
#include "hatch_lines.h"
#include "paper_strokes.h"
#include "hatch/illustrate/stroke_visibility.h"
#include "strokes.h"
#include "hatch/illustrate/tone.h"

namespace hatch {

void validateIllustrationParams(const IllustrationParams& p) {
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) usageError(std::string(name) + " must be positive");
  };
  if (!(p.theta1 > p.theta2)) usageError("theta1 must be greater than theta2");
  if (!(p.theta2 > 0 && p.theta1 <= 1)) usageError("the tone thresholds must lie in (0, 1]");
  if (!(p.silhouetteBand >= 0.0 && p.silhouetteBand < 1.0)) usageError("the silhouette band must lie in [0, 1)");
  if (p.light && !(p.light->norm() > 0.0 && p.light->allFinite())) usageError("the light direction must be non-zero");
  if (p.shadows && !p.light)
    usageError("--shadows needs --light X,Y,Z: a light along the view reaches every point the eye sees");
  positive(p.unitsPerMm, "units per mm");
  positive(p.penWidth, "the pen width");
  positive(p.silhouetteWidth, "the silhouette width");
  positive(p.segmentLength, "the segment length");
  positive(p.spacing, "the line spacing");
  positive(p.crossSpacing, "the cross-line spacing");
  if (!(p.minLength >= 0.0)) usageError("the minimum line length must be >= 0");
  if (p.silhouettePasses < 1) usageError("silhouette passes must be >= 1");
  if (p.toneMap) validateToneMap(*p.toneMap);
  if (p.targetToneCols < 0) usageError("the target tone image width must be >= 0");
}

ToneMap toneMapFor(const IllustrationParams& p) {
  if (p.toneMap) return *p.toneMap;
  return builtinToneMap("smooth", p.theta1, p.theta2, p.penWidth, p.spacing, p.crossSpacing);
}

namespace {

// Particles averaged by the field interpolation (cross_field.h): enough for a smooth
// field between particles, few enough to keep features of a few particles' size.
constexpr int kFieldNeighbours = 12;

// Tone level of every particle that the view can see (the lines style's statistics).
Json particleLevels(const detail::IllustrationContext& ctx) {
  const long n = static_cast<long>(ctx.particles.size());
  std::vector<int> level(static_cast<size_t>(n), -1);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3& p = ctx.particles.position[static_cast<size_t>(i)];
    const Tone t = ctx.tone(p, ctx.field.particleNormal(static_cast<size_t>(i)));
    if (ctx.visibility.visible(p, t.view)) level[static_cast<size_t>(i)] = static_cast<int>(t.level);
  }
  long counts[kToneLevels + 1] = {0, 0, 0, 0, 0};
  for (int l : level) ++counts[l + 1];
  Json j = Json::object();
  for (int l = 0; l < kToneLevels; ++l) j[toneLevelName(static_cast<ToneLevel>(l))] = counts[l + 1];
  j["hidden"] = counts[0];
  return j;
}

// The target tone at the centre of every pixel of a cols-wide raster of the drawing:
// the map's tone at the visible surface's tone cosine (the normal the strokes use).
TargetTone targetToneImage(const detail::IllustrationContext& ctx, int cols) {
  TargetTone img;
  img.cols = cols;
  const double perPixel = ctx.camera.width / cols;
  img.rows = std::max(1, static_cast<int>(std::lround(ctx.camera.height / perPixel)));
  img.tone.assign(static_cast<size_t>(img.cols) * img.rows, 0.0f);
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const SurfacePoint sp = ctx.visibility.surfaceAt((x + 0.5) * perPixel, (y + 0.5) * perPixel);
      if (sp.triangle < 0) continue;
      const Tone t = ctx.tone(sp.position, ctx.field.normalAt(sp.position, sp.triangle));
      img.tone[static_cast<size_t>(y) * img.cols + x] = static_cast<float>(targetTone(ctx.toneMap, t.light));
    }
  return img;
}

}  // namespace

Illustration illustrate(const TriangleSoup& soup, const TriangleIndex& surface, const ParticleSet& particles,
                        const Camera& camera, const DepthBuffer& depth, const IllustrationParams& params) {
  validateIllustrationParams(params);
  if (!params.shadows) return illustrate(soup, surface, particles, camera, depth, params, nullptr);
  const CastShadow shadows(soup, *params.light);
  return illustrate(soup, surface, particles, camera, depth, params, &shadows);
}

Illustration illustrate(const TriangleSoup& soup, const TriangleIndex& surface, const ParticleSet& particles,
                        const Camera& camera, const DepthBuffer& depth, const IllustrationParams& params,
                        const CastShadow* shadows) {
  validateIllustrationParams(params);
  Illustration out;
  out.hatch = makeLayer(LayerRole::Hatch, params.penWidth * params.unitsPerMm);
  out.cross = makeLayer(LayerRole::Cross, params.penWidth * params.unitsPerMm);
  out.silhouette = makeLayer(LayerRole::Silhouette, params.penWidth * params.unitsPerMm);
  out.stats["style"] = params.style == StrokeStyle::Paper ? "paper" : "lines";
  if (particles.size() == 0 || soup.triangles.empty()) return out;

  // Fields and visibility.
  // Lines style: the normal at a surface point is the kernel average of the nearby
  // particles' normals (n_T or eq. 7) rather than the one triangle's, so tone boundaries
  // do not follow the facets (normals more than 60 degrees apart are not averaged:
  // creases stay). The paper style draws at the particles, where n_T is exact.
  const bool smooth = params.style == StrokeStyle::Lines;
  const CrossField field(particles, surface, params.normals, kFieldNeighbours, smooth);
  const StrokeVisibility visibility(soup, camera, depth);
  const ToneMap toneMap = toneMapFor(params);
  const FamilyCoverage coverage(toneMap);
  const detail::IllustrationContext ctx{soup,   surface,    particles, camera,  depth,   params,
                                        field,  visibility, toneMap,   coverage, params.shadows ? shadows : nullptr};
  out.stats["normals"] = field.usesSphNormals() ? "sph" : "triangle";
  out.stats["depth_tolerance"] = visibility.baseTolerance();

  // Strokes in the chosen style.
  if (params.style == StrokeStyle::Paper) {
    detail::drawPaperStrokes(ctx, out);
  } else {
    out.stats["particles"] = particleLevels(ctx);
    detail::traceHatchLines(ctx, out);
  }
  if (params.targetToneCols > 0) out.target = targetToneImage(ctx, params.targetToneCols);
  out.stats["tone_map"] = toneMap.name;
  Json strokes = Json::object();
  for (const Layer* l : {&out.hatch, &out.cross, &out.silhouette}) strokes[l->name] = l->strokes.size();
  out.stats["strokes"] = strokes;
  return out;
}

}  // namespace hatch
