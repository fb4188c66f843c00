// Style `lines`: evenly spaced hatching curves on the surface, Jobard & Lefer 1997
// ("Creating evenly-spaced streamlines of arbitrary density"), traced through the
// paper's direction and cross fields (section 4) and cut by its tone levels.
#include "hatch_lines.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>

#include "drawing_grid.h"
#include "normal_bound.h"
#include "page_ink.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/tone.h"
#include "hatch/mesh/weld.h"

namespace hatch::detail {
namespace {

// d_test = kTestRatio x d_sep: Jobard & Lefer's suggested ratio, so a
// line comes to half the separation of its neighbours before it stops.
constexpr double kTestRatio = 0.5;
// Lines stop where the interpolated field is less coherent than this (the field's
// singularities, where neighbouring directions cancel).
constexpr double kMinCoherence = 0.2;
// A family is drawn where the tone map asks at least this coverage of it: lighter, its
// lines would be too far apart to read as tone (d_sep = 0.35 / 0.06 = 5.8 mm at the
// default pen), and it fades in from here.
constexpr double kMinCoverage = 0.06;
// d_sep = kSpacingGain x pen / coverage. Evenly spaced lines stop when they come
// within d_test = kTestRatio x d_sep of a neighbour, so they lie closer than d_sep on
// average; the gain brings the ink coverage seen from afar back to the map's tone
// (calibrated on the sphere and torus of tests/illustrate, ToneMatchesTheTarget).
constexpr double kSpacingGain = 1.1;
// Each line moves its level borders toward the dark by up to this much tone cosine (a fixed
// pseudo-random amount per line), so line ends are staggered across a border and the
// tone changes gradually there, as an illustrator's does, instead of in a hard band;
// never lighter, so a highlight keeps its full size.
constexpr double kStagger = 0.05;
// The densest a family is drawn, as d_sep in pen widths: one pen width of paper between
// lines (the smooth map's cross family at d = 0 asks 1.98). A family that makes up for the
// lighter ones' shortfall (wantedCoverage) goes no denser.
constexpr double kDensestSpacing = 2.0;
// The first family's spacing measured on the page (LineHatcher::probeFamily): the strips
// its probe's lines stand for are seen at this blur, mm (wider than the light tones' d_sep,
// so the strips' coverage reads as their spacing, not as the lines), and the measured gain
// is kept within these bounds of kSpacingGain (where few lines were drawn, as at the edges
// of the drawn region, the measure says little).
constexpr double kStripBlurMm = 2.0;
constexpr double kMeasuredRatioMin = 0.85, kMeasuredRatioMax = 1.5;
// The probe's step, in the lines' steps.
constexpr double kProbeStepRatio = 4.0;
constexpr double kProbeSpacingRatio = 2.0;
// Scan lattice marks (trySeed): no cosine seen yet; no surface seen (no family draws there).
constexpr float kUnseen = -1.0f;
constexpr float kNoSurface = 2.0f;

// NormalBound's cells, in particle spacings.
constexpr double kBoundCell = 1.5;

using detail::DrawingGrid;

double particleSpacing(const IllustrationContext& ctx) {
  const double diagonal = referencedBounds(ctx.soup).value_or(Bounds{}).diagonal();
  return ctx.particles.spacing > 0.0 ? ctx.particles.spacing : 5e-3 * diagonal;
}

struct LineSample {
  Vec3 position = Vec3::Zero();
  int triangle = -1;
  Vec3 dir = Vec3::Zero();  // unit tangent of the pass's field, oriented along the travel
  Vec2 xy = Vec2::Zero();   // drawing coordinates
  Tone tone;
  double dsep = 0.0;        // the pass's d_sep here, drawing units; 0: the pass does not draw here
  double coherence = 0.0;
};

enum class Follow { Direction, Cross, Diagonal, Contour };

struct Pass {
  const char* name;
  Follow follow;        // the direction or cross field, their diagonal, or the contour tangent n x v
  int family;           // the tone map's family (1, 2, 3) it draws; 0: the contour (silhouette band)
  double dsepMin;       // drawing units: the smallest d_sep the pass uses (its densest tone)
  double dsepMax;       // drawing units: the largest (its lightest tone)
  int grid;             // one per pass: lines keep their spacing within their own family
  Layer* layer;
  bool thick;           // thick strokes (emitStroke), else tapered pen strokes
};

struct PassCounts {
  long traced = 0, kept = 0, tooShort = 0;
};

enum Stop { kOccluded, kTone, kNear, kSingular, kBoundary, kLength, kStops };
const char* const kStopNames[kStops] = {"occluded", "tone", "spacing", "singular", "boundary", "length"};

class LineHatcher {
 public:
  LineHatcher(const IllustrationContext& ctx, Illustration& out);
  void run();

 private:
  LineSample evaluate(const SurfacePoint& sp, const Pass& pass) const;
  bool allowed(const LineSample& s) const;
  bool toneRulesOut(const SurfacePoint& sp, const Pass& pass);
  double wantedCoverage(int family, double d, const Vec2& xy) const;
  double dsepAt(const Pass& pass, const Tone& tone, const Vec2& xy) const;
  Stop advance(const LineSample& cur, const Pass& pass, LineSample& next) const;
  std::vector<LineSample> traceHalf(const LineSample& seed, double sign, const Pass& pass, int line);
  bool drawsAt(int family, double d) const;
  bool drawsWith(int family, int drawn) const;
  bool trySeed(const Vec2& xy, const Pass& pass, float* seen = nullptr);
  void seedBeside(const std::vector<LineSample>& line, const Pass& pass);
  void runPass(const Pass& pass);
  void probeFamily(const Pass& pass);
  double gainAt(const Pass& pass, const Vec2& xy) const;
  void emit(const std::vector<LineSample>& line, const Pass& pass);

  const IllustrationContext& ctx_;
  Illustration& out_;
  std::vector<DrawingGrid> grids_;
  NormalBound bound_;
  Vec3 light_ = Vec3::Zero();  // unit, toward the scene (params.light)
  PageInk ink_;            // the ink of the families drawn so far, seen from afar
  PageInk strip_;          // the first family's probe: its lines' strips (d_sep wide), seen from afar
  bool probing_ = false;   // the first family's probe is being drawn
  bool measured_ = false;  // strip_ holds the probe's measure
  int mapFamilies_ = 0;    // the families the tone map draws at its darkest level
  std::vector<float> scanLight_;  // the later families' scan lattice: tone cosine seen (runPass)
  double finest_ = 1.0;    // the grids' cell, drawing units
  double step_ = 1.0;      // drawing units per step
  double maxModelStep_ = 1.0;
  double maxArc_ = 1.0;
  double minGap_ = 0.0;    // d_test never below 1.5 pen widths: converging lines stop before they merge
  int nextLine_ = 0;
  double stagger_ = 0.0;   // the current line's shift of the level borders (kStagger)
  long stops_[kStops] = {0, 0, 0, 0, 0, 0};
  std::deque<std::vector<LineSample>> queue_;  // accepted lines whose neighbours are still to seed
  PassCounts counts_;
};

LineHatcher::LineHatcher(const IllustrationContext& ctx, Illustration& out)
    : ctx_(ctx), out_(out), bound_(ctx.field, kBoundCell * particleSpacing(ctx)),
      ink_(ctx.camera.width, ctx.camera.height, ctx.mm(kInkCellMm), ctx.mm(kSeenBlurMm), ctx.depth),
      strip_(ctx.camera.width, ctx.camera.height, ctx.mm(kInkCellMm), ctx.mm(kStripBlurMm), ctx.depth) {
  const IllustrationParams& p = ctx.params;
  if (p.light) light_ = p.light->normalized();
  finest_ = std::min({ctx.mm(p.spacing) * 0.5, ctx.mm(p.crossSpacing)});
  for (int g = 0; g < 4; ++g) grids_.emplace_back(ctx.camera.width, ctx.camera.height, finest_);
  step_ = std::max(1e-6, std::min(ctx.mm(kLineStepMm), 0.5 * finest_));
  maxModelStep_ = 0.5 * particleSpacing(ctx);
  maxArc_ = 4.0 * (ctx.camera.width + ctx.camera.height);
  minGap_ = 1.5 * ctx.mm(p.penWidth);
}

// The coverage family j adds at tone cosine d and drawing point xy: what the map asks of
// families 1..j together there, T_j = 1 - prod_{i <= j} (1 - c_i(d)), over the paper the
// lighter families actually left on the page (PageInk): 1 - (1 - T_j) / (1 - A). So a
// family makes up for a lighter one that fell short (lines too short to be drawn, a rim too
// thin for the cross lines along it) and draws less where it went over. At the map's
// darkest level one more family than the map has (when it has fewer than three) carries
// what is still missing of the target tone there.
bool LineHatcher::drawsAt(int family, double d) const { return drawsWith(family, familiesAt(ctx_.toneMap, d)); }

// `drawn`: the families the map draws at the cosine in question (familiesAt).
bool LineHatcher::drawsWith(int family, int drawn) const {
  return family <= drawn || (family == mapFamilies_ + 1 && drawn == mapFamilies_);
}

double LineHatcher::wantedCoverage(int family, double d, const Vec2& xy) const {
  const int drawn = familiesAt(ctx_.toneMap, d);
  if (!drawsWith(family, drawn)) return 0.0;
  double paper = 1.0;  // 1 - T_j
  for (int i = 1; i <= std::min(family, drawn); ++i) paper *= 1.0 - ctx_.coverage(d, i);
  const double left = 1.0 - ink_.at(xy);
  return left > paper ? 1.0 - paper / left : 0.0;
}

// d_sep of the pass at `tone` and xy: the coverage its family adds there (wantedCoverage), at
// the line's staggered cosine, as evenly spaced lines of the pen; 0 where it does not draw.
// At a given xy it must stay 0 at every tone lighter (larger view and light cosines) than
// one where it is 0 (T_j never falls with darkness): toneRulesOut relies on it.
double LineHatcher::dsepAt(const Pass& pass, const Tone& tone, const Vec2& xy) const {
  if (pass.family == 0) return tone.level == ToneLevel::Silhouette ? pass.dsepMin : 0.0;
  const double c = wantedCoverage(pass.family, tone.light + kStagger * stagger_, xy);
  const double spread = probing_ ? kProbeSpacingRatio : 1.0;
  return c >= kMinCoverage ? std::max(pass.dsepMin, spread * gainAt(pass, xy) * ctx_.mm(ctx_.params.penWidth) / c)
                           : 0.0;
}

// The gain of d_sep over pen / coverage. Evenly spaced lines lie closer than d_sep where
// they converge (down to d_test) and farther where they diverge (up to ~2 d_sep), so their
// ink is not pen / d_sep, and how far off depends on the field's shape on the page (its
// convergence, the view's foreshortening): for the first family the gain is measured on
// the page. The probe's lines are drawn at kSpacingGain; the coverage of the strips they
// stand for (d_sep x length per area, 1 where the lines lie exactly d_sep apart) is their
// ink over the wanted coverage, times that gain. The lines' ink responds faster than
// 1 / d_sep when d_sep changes (lines farther apart also stop farther from their
// neighbours: on a sphere ~d_sep^-1.6), so the measured ratio is corrected halfway in log
// (its square root), one damped step of the fixed point instead of an overshoot.
// Later families are measured by the ink they add to (wantedCoverage).
double LineHatcher::gainAt(const Pass& pass, const Vec2& xy) const {
  if (pass.family != 1 || !measured_) return kSpacingGain;
  const double s = strip_.at(xy);
  if (!(s > 0.0)) return kSpacingGain;
  return kSpacingGain * std::sqrt(std::clamp(s / kSpacingGain, kMeasuredRatioMin, kMeasuredRatioMax));
}

// Normal and tone first (cheap); the field only where the pass could draw.
LineSample LineHatcher::evaluate(const SurfacePoint& sp, const Pass& pass) const {
  LineSample s;
  s.position = sp.position;
  s.triangle = sp.triangle;
  s.xy = ctx_.camera.toDrawing(sp.position).head<2>();
  const FieldNeighbours near = ctx_.field.neighbours(sp.position);
  const Vec3 n = ctx_.field.normalAt(sp.position, sp.triangle, near);
  s.tone = ctx_.tone(sp.position, n);
  s.dsep = dsepAt(pass, s.tone, s.xy);
  if (s.dsep <= 0.0) return s;
  if (pass.follow == Follow::Contour) {
    // The contour tangent: perpendicular to the normal and to the view, so it projects
    // along the silhouette and the view cosine d is stationary along it on a sphere.
    const Vec3 c = n.cross(ctx_.camera.viewDirection(sp.position));
    const double len = c.norm();
    s.coherence = len > 1e-9 ? 1.0 : 0.0;
    if (len > 1e-9) s.dir = c / len;
    return s;
  }
  const FieldFrame f = ctx_.field.fieldAt(sp.position, n, near);
  s.coherence = f.coherence;
  s.dir = pass.follow == Follow::Cross      ? f.cross
          : pass.follow == Follow::Diagonal ? Vec3((f.direction + f.cross).normalized())
                                            : f.direction;
  return s;
}

// A seed whose tone is bounded (normal_bound.h) to where the pass does not draw: evaluate()
// would give it d_sep 0; ruled out without the field's k-nearest query. Not with cast
// shadows (they darken the tone).
bool LineHatcher::toneRulesOut(const SurfacePoint& sp, const Pass& pass) {
  if (ctx_.shadows) return false;
  ToneBound b;
  const Vec3 view = ctx_.camera.viewDirection(sp.position);
  if (!bound_.toneBound(sp.position, ctx_.surface.normal(sp.triangle), view, ctx_.params.light ? &light_ : nullptr, b))
    return false;
  Tone t;
  t.view = b.view;
  t.light = b.light;
  t.level = classifyTone(t.view, t.light, ctx_.params);
  return dsepAt(pass, t, ctx_.camera.toDrawing(sp.position).head<2>()) <= 0.0;
}

bool LineHatcher::allowed(const LineSample& s) const {
  return s.dsep > 0.0 && s.coherence >= kMinCoherence &&
         ctx_.visibility.visible(s.position, s.tone.view);
}

// One RK2 (midpoint) step on the surface; `next.dir` is oriented along the travel.
Stop LineHatcher::advance(const LineSample& cur, const Pass& pass, LineSample& next) const {
  const double eps = 1e-3 * maxModelStep_;
  const double perModel =
      (ctx_.camera.toDrawing(cur.position + eps * cur.dir) - ctx_.camera.toDrawing(cur.position)).head<2>().norm() /
      eps;
  const double h = perModel > 0.0 ? std::min(step_ / perModel, maxModelStep_) : maxModelStep_;
  // The last sample's triangle is a hint: the same answer as closest(q), found faster.
  auto snapped = [&](const Vec3& q, int hint, SurfacePoint& sp) {
    sp = ctx_.surface.closest(q, hint);
    return sp.triangle >= 0 && sp.distance <= 0.5 * h + ctx_.visibility.baseTolerance();
  };
  SurfacePoint mid, end;
  if (!snapped(cur.position + 0.5 * h * cur.dir, cur.triangle, mid)) return kBoundary;
  LineSample m = evaluate(mid, pass);
  if (m.coherence < kMinCoherence) return m.dsep <= 0.0 ? kTone : kSingular;
  if (m.dir.dot(cur.dir) < 0.0) m.dir = -m.dir;
  if (!snapped(cur.position + h * m.dir, mid.triangle, end)) return kBoundary;
  next = evaluate(end, pass);
  if (next.dir.dot(m.dir) < 0.0) next.dir = -next.dir;
  if (next.dsep <= 0.0) return kTone;
  if (next.coherence < kMinCoherence) return kSingular;
  if (!ctx_.visibility.visible(next.position, next.tone.view)) return kOccluded;
  return kStops;  // no stop
}

std::vector<LineSample> LineHatcher::traceHalf(const LineSample& seed, double sign, const Pass& pass, int line) {
  std::vector<LineSample> half;
  DrawingGrid& grid = grids_[pass.grid];
  const double gap = 2.5 * pass.dsepMax;
  LineSample cur = seed;
  cur.dir = sign * seed.dir;
  double arc = 0.0;
  int stagnant = 0;
  while (true) {
    LineSample next;
    Stop stop = advance(cur, pass, next);
    const double moved = stop == kStops ? (next.xy - cur.xy).norm() : 0.0;
    const double test = std::max(kTestRatio * next.dsep, minGap_);  // d_test here
    if (stop == kStops && grid.nearEither(next.xy, test, line, sign * (arc + moved), gap)) stop = kNear;
    if (stop == kStops) {
      stagnant = moved < 0.02 * step_ ? stagnant + 1 : 0;  // e.g. heading straight at the eye
      if (arc + moved > maxArc_ || stagnant > 20) stop = kLength;
    }
    if (stop != kStops) {
      ++stops_[stop];
      return half;
    }
    arc += moved;
    grid.insert(next.xy, line, sign * arc, test);
    half.push_back(next);
    cur = next;
  }
}

void LineHatcher::runPass(const Pass& pass) {
  counts_ = PassCounts{};
  // Scanline seeds at d_sep / 2; the JL neighbours of each accepted line come first.
  // The later families share one lattice (d_sep min = kDensestSpacing) and remember the
  // tone cosine seen at each point, so a family skips the points where it cannot draw.
  const double d = 0.5 * pass.dsepMin;
  const bool shared = pass.family >= 2;
  const size_t cols = static_cast<size_t>(std::ceil(ctx_.camera.width / d)) + 1;
  if (shared && scanLight_.empty())
    scanLight_.assign(cols * (static_cast<size_t>(std::ceil(ctx_.camera.height / d)) + 1), kUnseen);
  size_t row = 0;
  for (double y = 0.5 * d; y < ctx_.camera.height; y += d, ++row) {
    size_t col = 0;
    for (double x = 0.5 * d; x < ctx_.camera.width; x += d, ++col) {
      if (!trySeed(Vec2(x, y), pass, shared ? &scanLight_[row * cols + col] : nullptr)) continue;
      while (!queue_.empty()) {
        std::vector<LineSample> line = std::move(queue_.front());
        queue_.pop_front();
        seedBeside(line, pass);
      }
    }
  }
  Json j = Json::object();
  j["traced"] = counts_.traced;
  j["kept"] = counts_.kept;
  j["too_short"] = counts_.tooShort;
  out_.stats["lines"][pass.name] = j;
}

// `seen`: the tone cosine a previous pass found at xy (kUnseen: none yet), or null. A
// family is drawn only at levels that a lighter cosine never reaches (drawsAt), so a
// point whose cosine rules the family out is skipped whatever the line's stagger.
bool LineHatcher::trySeed(const Vec2& xy, const Pass& pass, float* seen) {
  if (!(xy.x() >= 0.0 && xy.y() >= 0.0 && xy.x() <= ctx_.camera.width && xy.y() <= ctx_.camera.height)) return false;
  // (A little darker than the float kept: never skips a point the family could draw.)
  if (seen && *seen != kUnseen && (*seen == kNoSurface || !drawsAt(pass.family, *seen - 1e-5))) return false;
  DrawingGrid& grid = grids_[pass.grid];
  if (grid.near(xy, 0.95 * pass.dsepMin, -1, 0.0, 0.0)) return false;
  stagger_ = uniformOf(static_cast<std::uint64_t>(nextLine_));
  const SurfacePoint sp = ctx_.visibility.surfaceAt(xy.x(), xy.y());
  if (sp.triangle < 0) {
    if (seen) *seen = kNoSurface;
    return false;
  }
  if (toneRulesOut(sp, pass)) return false;
  LineSample seed = evaluate(sp, pass);
  if (seen) *seen = static_cast<float>(seed.tone.light);
  if (!allowed(seed) || grid.near(seed.xy, 0.95 * seed.dsep, -1, 0.0, 0.0)) return false;
  // Trace both ways from the seed.
  const int id = nextLine_++;
  ++counts_.traced;
  grid.insert(seed.xy, id, 0.0, std::max(kTestRatio * seed.dsep, minGap_));
  std::vector<LineSample> fwd = traceHalf(seed, 1.0, pass, id);
  std::vector<LineSample> bwd = traceHalf(seed, -1.0, pass, id);
  std::vector<LineSample> line(bwd.rbegin(), bwd.rend());
  line.push_back(seed);
  line.insert(line.end(), fwd.begin(), fwd.end());
  std::vector<Vec2> xy2(line.size());
  for (size_t i = 0; i < line.size(); ++i) xy2[i] = line[i].xy;
  if (polylineLength(xy2) < ctx_.mm(ctx_.params.minLength)) {
    grid.removeLast(id, xy2);
    ++counts_.tooShort;
    return false;
  }
  ++counts_.kept;
  emit(line, pass);
  queue_.push_back(std::move(line));
  return true;
}

// Jobard & Lefer's candidates: d_sep to either side of the line, every d_sep along it.
void LineHatcher::seedBeside(const std::vector<LineSample>& line, const Pass& pass) {
  double since = pass.dsepMax;
  for (size_t i = 0; i < line.size(); ++i) {
    if (i > 0) since += (line[i].xy - line[i - 1].xy).norm();
    const double dsep = line[i].dsep;
    if (since < dsep) continue;
    const Vec2 t = line[std::min(i + 1, line.size() - 1)].xy - line[i > 0 ? i - 1 : 0].xy;
    if (t.norm() <= 0.0) continue;
    since = 0.0;
    const Vec2 nrm = Vec2(-t.y(), t.x()).normalized() * dsep;
    trySeed(line[i].xy + nrm, pass);
    trySeed(line[i].xy - nrm, pass);
  }
}

// Contour lines go thick to the silhouette layer, hatching lines whole and tapered to
// the pass's layer (they cross the silhouette band thin, up to the contour).
void LineHatcher::emit(const std::vector<LineSample>& line, const Pass& pass) {
  std::vector<Vec2> xy(line.size());
  for (size_t i = 0; i < line.size(); ++i) xy[i] = line[i].xy;
  if (probing_) {
    Stroke strip{xy, std::vector<double>(line.size())};
    for (size_t i = 0; i < line.size(); ++i) strip.widths[i] = line[i].dsep;
    strip_.add(strip, 0.0);
    return;
  }
  const size_t before = pass.layer->strokes.size();
  emitStroke(*pass.layer, xy, pass.thick, !pass.thick, ctx_.params);
  if (pass.family == 0) return;
  for (size_t i = before; i < pass.layer->strokes.size(); ++i)
    ink_.add(pass.layer->strokes[i], ctx_.mm(ctx_.params.penWidth));
}

// Draws the first family once as a probe, for its spacing measured on the page (gainAt):
// nothing of it is kept but strip_, the grid and line numbers start again. With longer
// steps: the lines' spacing is what is measured, not their shape.
void LineHatcher::probeFamily(const Pass& pass) {
  Pass probe = pass;
  probe.name = "hatch_probe";
  probe.dsepMin *= kProbeSpacingRatio, probe.dsepMax *= kProbeSpacingRatio;
  probing_ = true;
  const double step = step_, modelStep = maxModelStep_;
  step_ *= kProbeStepRatio, maxModelStep_ *= kProbeStepRatio;
  runPass(probe);
  step_ = step, maxModelStep_ = modelStep;
  probing_ = false;
  strip_.settleAlone();
  measured_ = true;
  grids_[pass.grid] = DrawingGrid(ctx_.camera.width, ctx_.camera.height, finest_);
  nextLine_ = 0;
  std::fill(std::begin(stops_), std::end(stops_), 0L);
}

void LineHatcher::run() {
  // One pass per family the tone map draws, lightest family first, each at the d_sep
  // of the coverage it adds (dsepAt), then one more family where the map's darkest level
  // is still short of its tone (wantedCoverage); the third family goes to the cross pen.
  const Pass kFamilies[3] = {{"hatch", Follow::Direction, 1, 0, 0, 0, &out_.hatch, false},
                             {"cross", Follow::Cross, 2, 0, 0, 1, &out_.cross, false},
                             {"diagonal", Follow::Diagonal, 3, 0, 0, 3, &out_.cross, false}};
  while (mapFamilies_ < 3 && familyStart(ctx_.toneMap, mapFamilies_ + 1) > 0.0) ++mapFamilies_;
  std::vector<Pass> passes;
  const double pen = kSpacingGain * ctx_.mm(ctx_.params.penWidth);
  const double densest = kDensestSpacing * ctx_.mm(ctx_.params.penWidth);
  for (const Pass& family : kFamilies) {
    Pass pass = family;
    if (family.family == 1) {
      // The first family draws the map's own coverage, which never falls with darkness
      // (tone_map.h): densest at d = 0, lightest where it fades in.
      const double most = ctx_.coverage(0.0, 1);
      if (mapFamilies_ == 0 || most < kMinCoverage) continue;
      pass.dsepMin = std::max(densest, std::sqrt(kMeasuredRatioMin) * pen / most);
      const double lightest = ctx_.coverage(familyStart(ctx_.toneMap, 1), 1);
      pass.dsepMax = std::max(pass.dsepMin, std::sqrt(kMeasuredRatioMax) * pen / std::max(kMinCoverage, lightest));
    } else {
      if (family.family > mapFamilies_ + 1) break;
      pass.dsepMin = densest;
      pass.dsepMax = std::max(densest, pen / kMinCoverage);
    }
    passes.push_back(pass);
  }
  // The rim: thick lines along the contour inside the silhouette band, a thick stroke's
  // width of paper between them where the band is wide (grazing faces).
  const double rim = 2.0 * ctx_.mm(ctx_.params.silhouetteWidth);
  passes.push_back({"contour", Follow::Contour, 0, rim, rim, 2, &out_.silhouette, true});
  out_.stats["lines"] = Json::object();
  for (size_t i = 0; i < passes.size(); ++i) {
    if (passes[i].family == 1) probeFamily(passes[i]);
    runPass(passes[i]);
    if (i + 1 < passes.size() && passes[i + 1].family > 0) ink_.settle();  // what the next family reads
  }
  Json stops = Json::object();
  for (int s = 0; s < kStops; ++s) stops[kStopNames[s]] = stops_[s];
  out_.stats["line_stops"] = stops;
  out_.stats["samples_cut"] = stops_[kOccluded];
}

}  // namespace

void traceHatchLines(const IllustrationContext& ctx, Illustration& out) { LineHatcher(ctx, out).run(); }

}  // namespace hatch::detail
