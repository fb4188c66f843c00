// Style `paper`: the paper's Figure 6 rules, one short segment per visible particle
// and qualifying field (section 4, "Surface art style rules").
#include "paper_strokes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>

#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/tone.h"
#include "page_ink.h"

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

// How many segments of one family particle i should draw to give the tone map's
// coverage c. A segment inks a = L w + pi w^2 / 4 (round caps) and particle i has A of
// the drawing. Up to one segment per particle the segments hardly overlap (the particles
// are evenly spread and stratifiedChoice spreads the ones that draw), so c A / a of them;
// beyond, the segments grow along the flow into their neighbours and the extra ink
// overlaps as a Boolean model's does: ink density x more covers 1 - exp(-x) of what is
// left, so reaching c from c1 = a / A takes ln((1 - c1) / (1 - c)) more (at c = 0.44 and
// c1 = 0.2: 0.36 instead of 0.24; without it the midtones of large drawings stay light).
// Below 1 it is the share of particles that draw; above, the segment grows (up to kMaxGrowth x).
constexpr double kMaxGrowth = 3.0;
double wantedSegments(const IllustrationContext& ctx, double coverage, double area) {
  const double w = ctx.mm(ctx.params.penWidth);
  const double a = ctx.mm(ctx.params.segmentLength) * w + 0.25 * M_PI * w * w;
  const double one = a / area;  // the coverage of one segment per particle
  if (coverage <= one) return coverage / one;
  return 1.0 + std::log((1.0 - std::min(one, 0.99)) / (1.0 - std::min(coverage, 0.99))) / one;
}

// The index of cell (x, y) along the Hilbert curve over a 2^16 x 2^16 grid (the classic
// rotate-and-flip walk): consecutive indices are always neighbouring cells.
std::uint64_t hilbertIndex2(std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}

struct Wanted {
  Vec2 xy = Vec2::Zero();
  double segments[3] = {0, 0, 0};  // wantedSegments per family, 0 where it is not drawn
  double area = 0.0;               // drawingAreaPerParticle
  double tone = 0.0;               // the map's tone there, 1 - prod (1 - c_j)
  int families = 0;                // familiesAt: the newest is families - 1 (0-based)
};

// Which particles draw each family where fewer than one segment per particle is wanted:
// error diffusion along a Hilbert curve through the particles' drawing positions
// (Riemersma's dither): a particle draws when the wanted segments summed along the curve
// reach the next half, so every run of consecutive particles, a compact patch of the
// page, draws its wanted count within one segment. Independent random choices leave
// clumps and gaps at the scale of a few particles, which read as noise in the tone.
// Returns the segment scale per particle and family (0: not drawn).
std::vector<std::array<double, 3>> stratifiedChoice(const IllustrationContext& ctx, const std::vector<Wanted>& want) {
  std::vector<std::array<double, 3>> scale(want.size(), {0.0, 0.0, 0.0});
  const double cell = std::max(ctx.camera.width, ctx.camera.height) / 65536.0;
  std::vector<std::pair<std::uint64_t, size_t>> order;
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(want[i].segments[0] > 0.0 || want[i].segments[1] > 0.0 || want[i].segments[2] > 0.0)) continue;
    auto q = [&](double v) { return static_cast<std::uint32_t>(std::clamp(v / cell, 0.0, 65535.0)); };
    order.emplace_back(hilbertIndex2(q(want[i].xy.x()), q(want[i].xy.y())), i);
  }
  std::sort(order.begin(), order.end());
  for (int j = 0; j < 3; ++j) {
    double carried = 0.5;  // the first particle draws when half a segment is wanted
    for (const auto& [key, i] : order) {
      const double w = want[i].segments[j];
      if (w >= 1.0) {
        scale[i][j] = std::min(w, kMaxGrowth);
      } else if (w > 0.0) {
        carried += w;
        if (carried >= 1.0) {
          scale[i][j] = 1.0;
          carried -= 1.0;
        }
      }
    }
  }
  return scale;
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

// The segments particle i wants of each tone-map family (none where it is hidden, has
// no field or lies in the silhouette band, which always draws).
Wanted wantedAt(const IllustrationContext& ctx, size_t i) {
  Wanted w;
  const Vec3& p = ctx.particles.position[i];
  const FieldFrame f = ctx.field.fieldAtParticle(i);
  const Tone tone = ctx.tone(p, f.normal);
  if (f.coherence <= 0.0 || tone.level == ToneLevel::Silhouette || !ctx.visibility.visible(p, tone.view)) return w;
  w.xy = ctx.camera.toDrawing(p).head<2>();
  w.area = drawingAreaPerParticle(ctx, p, f.normal);
  w.families = familiesAt(ctx.toneMap, tone.light);
  double paper = 1.0;
  for (int j = 1; j <= w.families; ++j) {
    const double c = ctx.coverage(tone.light, j);
    w.segments[j - 1] = wantedSegments(ctx, c, w.area);
    paper *= 1.0 - c;
  }
  w.tone = 1.0 - paper;
  return w;
}

ParticleStrokes particleStrokes(const IllustrationContext& ctx, size_t i, const std::array<double, 3>& scale) {
  ParticleStrokes r;
  const Vec3& p = ctx.particles.position[i];
  const FieldFrame f = ctx.field.fieldAtParticle(i);
  const Tone tone = ctx.tone(p, f.normal);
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
  const Vec3 diagonal = (f.direction + f.crossRaw).normalized();
  const Vec3* dirs[3] = {&f.direction, &f.crossRaw, &diagonal};
  for (int j = 1; j <= 3; ++j)
    if (scale[j - 1] > 0.0) segmentPieces(ctx, p, *dirs[j - 1], f.normal, tone.view, j == 1 ? 0 : 1, scale[j - 1], r);
  return r;
}

// What the first pass drew short of the target at each particle, measured on the page: the
// hatch, cross and silhouette strokes' ink blurred kSeenBlurMm over the model (PageInk), A;
// where A lacks more than one segment's grain of T (the map's tone there), the particle's
// newest family adds c = (T - A) / (1 - A), so that with the paper A left it reaches T, as
// independent layers do. Where the fluid left gaps, segments overlap (clumps, crowded rims)
// or are cut (at the silhouette, on thin parts), the ink falls short of the share the
// segments were counted for; ink over the target elsewhere stays (strokes are only added),
// and the grain keeps the dither's own unevenness (a particle between drawn neighbours)
// from being topped up, which would darken every light tone (a uniform 0.1 read 0.128).
std::vector<Wanted> shortfall(const IllustrationContext& ctx, const std::vector<Wanted>& want,
                              const Illustration& out) {
  PageInk ink(ctx.camera.width, ctx.camera.height, ctx.mm(kInkCellMm), ctx.mm(kSeenBlurMm), ctx.depth);
  const double pen = ctx.mm(ctx.params.penWidth);
  for (const Layer* layer : {&out.hatch, &out.cross, &out.silhouette})
    for (const Stroke& stroke : layer->strokes) ink.add(stroke, pen);
  ink.settle();
  // One segment's ink at its centre, seen at the blur: the dither's own grain. A particle
  // whose page lacks less than that is where the first pass's choice put its neighbours'
  // segments, not short.
  const double sigma = ctx.mm(kSeenBlurMm), length = ctx.mm(ctx.params.segmentLength);
  const double grain = pen / (sigma * std::sqrt(2.0 * M_PI)) * std::erf(length / (2.0 * std::sqrt(2.0) * sigma));
  std::vector<Wanted> extra(want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    const Wanted& w = want[i];
    if (w.families == 0) continue;
    const double a = ink.at(w.xy);
    if (!(a < w.tone - grain)) continue;
    extra[i].xy = w.xy;
    extra[i].segments[w.families - 1] = wantedSegments(ctx, (w.tone - a) / (1.0 - a), w.area);
  }
  return extra;
}

// Each particle's strokes at the chosen scales (in parallel); particles with no scale
// at all are skipped when `chosenOnly` (a later pass: no silhouette strokes again).
std::vector<ParticleStrokes> drawParticles(const IllustrationContext& ctx,
                                           const std::vector<std::array<double, 3>>& scale, bool chosenOnly) {
  const long n = static_cast<long>(scale.size());
  std::vector<ParticleStrokes> per(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    if (chosenOnly && !(scale[k][0] > 0.0 || scale[k][1] > 0.0 || scale[k][2] > 0.0)) continue;
    per[k] = particleStrokes(ctx, k, scale[k]);
  }
  return per;
}

// Emits the segments in particle order (deterministic).
void emitSegments(const IllustrationContext& ctx, const std::vector<ParticleStrokes>& per, Illustration& out) {
  Layer* layers[3] = {&out.hatch, &out.cross, &out.silhouette};
  for (const ParticleStrokes& r : per)
    for (const Segment& s : r.segments) emitStroke(*layers[s.layer], s.points, s.layer == 2, false, ctx.params);
}

}  // namespace

// Two passes: every particle's share of the map's tone (stratifiedChoice), then what the
// page still lacks of the target, measured (shortfall), by the particles' newest family.
void drawPaperStrokes(const IllustrationContext& ctx, Illustration& out) {
  const long n = static_cast<long>(ctx.particles.size());
  std::vector<Wanted> want(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) want[static_cast<size_t>(i)] = wantedAt(ctx, static_cast<size_t>(i));
  const std::vector<ParticleStrokes> per = drawParticles(ctx, stratifiedChoice(ctx, want), false);
  emitSegments(ctx, per, out);
  const std::vector<ParticleStrokes> more = drawParticles(ctx, stratifiedChoice(ctx, shortfall(ctx, want, out)), true);
  emitSegments(ctx, more, out);
  // Counts per particle (the first pass classifies every particle).
  long levels[kToneLevels] = {0, 0, 0, 0};
  long hidden = 0, undefined = 0, cut = 0, topped = 0;
  for (const ParticleStrokes& r : per) {
    if (r.level < 0) { ++hidden; continue; }
    ++levels[r.level];
    undefined += r.undefined ? 1 : 0;
    cut += r.cut;
  }
  for (const ParticleStrokes& r : more) {
    cut += r.cut;
    topped += r.segments.empty() ? 0 : 1;
  }
  Json counts = Json::object();
  for (int l = 0; l < kToneLevels; ++l) counts[toneLevelName(static_cast<ToneLevel>(l))] = levels[l];
  counts["hidden"] = hidden;
  counts["undefined_field"] = undefined;
  out.stats["particles"] = counts;
  out.stats["topped_up"] = topped;
  out.stats["samples_cut"] = cut;
}

}  // namespace hatch::detail
