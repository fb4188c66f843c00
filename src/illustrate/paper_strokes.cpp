// Style `paper`: the paper's Figure 6 rules, one short segment per visible particle
// and qualifying field (section 4, "Surface art style rules").
#include "paper_strokes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/tone.h"

namespace hatch::detail {
namespace {

// Drawing area per particle at p: the particle's share of the surface (spacing^2)
// seen through the camera, foreshortening and perspective included.
double drawingAreaPerParticle(const IllustrationContext& ctx, const Vec3& p, const Vec3& normal) {
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u).normalized();
  const double eps = 1e-3 * std::max(ctx.particles.spacing, 1e-12);
  const Vec2 c = ctx.camera.toDrawing(p).head<2>();
  const Vec2 du = (ctx.camera.toDrawing(p + eps * u).head<2>() - c) / eps;
  const Vec2 dv = (ctx.camera.toDrawing(p + eps * v).head<2>() - c) / eps;
  return std::abs(du.x() * dv.y() - du.y() * dv.x()) * ctx.particles.spacing * ctx.particles.spacing;
}

// Whether particle i draws its segment of family j, and at what length: a segment
// inks L w + pi w^2 / 4 (round caps), and segments of one family at evenly spread
// particles along a smooth field hardly overlap, so each particle draws with
// probability c A / ink to give the tone map's coverage c; where that exceeds 1 the
// segment grows instead (up to kMaxGrowth x).
constexpr double kMaxGrowth = 3.0;
double segmentScale(const IllustrationContext& ctx, size_t i, int family, double coverage, double area) {
  const double w = ctx.mm(ctx.params.penWidth);
  const double ink = ctx.mm(ctx.params.segmentLength) * w + 0.25 * M_PI * w * w;
  const double want = coverage * area / ink;
  if (want >= 1.0) return std::min(want, kMaxGrowth);
  return uniformOf(static_cast<std::uint64_t>(i) * 4 + static_cast<std::uint64_t>(family)) < want ? 1.0 : 0.0;
}

struct Segment {
  std::vector<Vec2> points;
  int layer = 0;  // 0 hatch, 1 cross, 2 silhouette
};

struct ParticleStrokes {
  int level = -1;  // ToneLevel, -1: hidden
  bool undefined = false;
  long cut = 0;    // samples removed by visibility
  std::vector<Segment> segments;
};

// The drawn pieces of the segment through particle position p along the unit vector t
// (tangent, or b with eq. 7 normals); n: the surface normal n_T.
void segmentPieces(const IllustrationContext& ctx, const Vec3& p, const Vec3& t, const Vec3& normal, double viewCos,
                   int layer, double scale, ParticleStrokes& out) {
  const Vec3 c = ctx.camera.toDrawing(p);
  const double eps = 1e-4 * std::max(ctx.particles.spacing, ctx.visibility.baseTolerance());
  const double j = (ctx.camera.toDrawing(p + eps * t) - c).head<2>().norm() / eps;  // drawing per model unit
  if (!(j > 0.0)) return;
  const double half = 0.5 * scale * ctx.mm(ctx.params.segmentLength);
  const int n = std::max(2, static_cast<int>(std::ceil(2.0 * half / std::min(ctx.mm(kLineStepMm),
                                                                            half / 4.0))) + 1);
  std::vector<Vec2> pts(n);
  std::vector<bool> keep(n);
  for (int k = 0; k < n; ++k) {
    const double s = -half + 2.0 * half * k / (n - 1);
    const Vec3 q = p + (s / j) * t;  // on the tangent line; projects onto a straight drawing segment
    pts[k] = ctx.camera.toDrawing(q).head<2>();
    // Off the surface by no more than the tolerance, plus the designed lift of a vector
    // leaving the tangent plane (b with eq. 7 normals).
    const double lift = ctx.surface.closest(q).distance;
    const double allowed = ctx.visibility.toleranceAt(q, viewCos) + std::abs(s / j * t.dot(normal));
    keep[k] = lift <= allowed && ctx.visibility.visible(q, viewCos);
    if (!keep[k]) ++out.cut;
  }
  for (auto [b, e] : keptRuns(keep))
    out.segments.push_back({std::vector<Vec2>(pts.begin() + b, pts.begin() + e), layer});
}

ParticleStrokes particleStrokes(const IllustrationContext& ctx, size_t i) {
  ParticleStrokes r;
  const Vec3& p = ctx.particles.position[i];
  const FieldFrame f = ctx.field.fieldAtParticle(i);
  const Tone tone = toneAt(p, f.normal, ctx.camera, ctx.params);
  if (!ctx.visibility.visible(p, tone.view)) return r;
  r.level = static_cast<int>(tone.level);
  if (f.coherence <= 0.0) {
    r.undefined = true;
    return r;
  }
  if (tone.level == ToneLevel::Silhouette) {  // thick strokes of both fields, always (the paper's rule)
    segmentPieces(ctx, p, f.direction, f.normal, tone.view, 2, 1.0, r);
    segmentPieces(ctx, p, f.crossRaw, f.normal, tone.view, 2, 1.0, r);
    return r;
  }
  // The tone map's families: direction, cross, their diagonal, each thinned to its coverage.
  const double area = drawingAreaPerParticle(ctx, p, f.normal);
  const Vec3 diagonal = (f.direction + f.crossRaw).normalized();
  const Vec3* dirs[3] = {&f.direction, &f.crossRaw, &diagonal};
  for (int j = 1; j <= familiesAt(ctx.toneMap, tone.light); ++j) {
    const double scale = segmentScale(ctx, i, j, ctx.coverage(tone.light, j), area);
    if (scale > 0.0) segmentPieces(ctx, p, *dirs[j - 1], f.normal, tone.view, j == 1 ? 0 : 1, scale, r);
  }
  return r;
}

}  // namespace

void drawPaperStrokes(const IllustrationContext& ctx, Illustration& out) {
  const long n = static_cast<long>(ctx.particles.size());
  std::vector<ParticleStrokes> per(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) per[static_cast<size_t>(i)] = particleStrokes(ctx, static_cast<size_t>(i));
  // Gather in particle order (deterministic).
  long levels[kToneLevels] = {0, 0, 0, 0};
  long hidden = 0, undefined = 0, cut = 0;
  Layer* layers[3] = {&out.hatch, &out.cross, &out.silhouette};
  for (const ParticleStrokes& r : per) {
    if (r.level < 0) { ++hidden; continue; }
    ++levels[r.level];
    undefined += r.undefined ? 1 : 0;
    cut += r.cut;
    for (const Segment& s : r.segments) emitStroke(*layers[s.layer], s.points, s.layer == 2, false, ctx.params);
  }
  Json counts = Json::object();
  for (int l = 0; l < kToneLevels; ++l) counts[toneLevelName(static_cast<ToneLevel>(l))] = levels[l];
  counts["hidden"] = hidden;
  counts["undefined_field"] = undefined;
  out.stats["particles"] = counts;
  out.stats["samples_cut"] = cut;
}

}  // namespace hatch::detail
