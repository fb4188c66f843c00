#pragma once
// What every stroke style shares: the inputs of the stage gathered in one context,
// and turning a drawing-space polyline into layer strokes (taper, thick passes).
// Points are drawing coordinates (Camera::toDrawing x, y); lengths drawing units.

#include <cstdint>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/draw/drawing.h"
#include "hatch/illustrate/cross_field.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/illustrate/stroke_visibility.h"
#include "hatch/illustrate/tone.h"

namespace hatch {
class CastShadow;
}  // namespace hatch

namespace hatch::detail {

struct IllustrationContext {
  const TriangleSoup& soup;
  const TriangleIndex& surface;
  const ParticleSet& particles;
  const Camera& camera;
  const DepthBuffer& depth;
  const IllustrationParams& params;
  const CrossField& field;
  const StrokeVisibility& visibility;
  const ToneMap& toneMap;             // what each tone level draws (tone_map.h)
  const FamilyCoverage& coverage;     // the coverage toneMap asks of each family
  const CastShadow* shadows = nullptr;  // the cast shadows (cast_shadow.h); none: every point lit
  double mm(double lengthMm) const { return lengthMm * params.unitsPerMm; }  // paper mm -> drawing units
  // toneAt (tone.h) at model point p, with the cast shadow when there is one.
  Tone tone(const Vec3& p, const Vec3& normal) const;
};

// Fixed pseudo-random number in [0, 1) for `key` (splitmix64 of key + the golden
// gamma): what a line or a particle draws depends on its number, not on the thread.
inline double uniformOf(std::uint64_t key) {
  std::uint64_t z = key + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

// The polyline moved sideways by `offset` drawing units (left of the direction of
// travel is positive), each vertex along the mean normal of its two segments.
std::vector<Vec2> offsetPolyline(const std::vector<Vec2>& points, double offset);

// Millimetres on the paper (x unitsPerMm for drawing units). One integration step of
// a hatching line, and the sample spacing of a paper-style segment: finer than the
// pen width (0.35 mm), so the polylines look smooth at the pen's scale.
inline constexpr double kLineStepMm = 0.3;
// Line ends taper over this arc length, from kTaperMin x the pen (PDF/PNG only: the
// plotter draws one width), so lines fade into the paper instead of ending bluntly.
inline constexpr double kTaperLengthMm = 1.0;
inline constexpr double kTaperMin = 0.35;

// Width per point: kTaperMin x width at both ends, rising (smoothstep) to `width`
// over kTaperLengthMm of arc length.
std::vector<double> taperedWidths(const std::vector<Vec2>& points, double width, const IllustrationParams& params);

// Appends `points` (>= 2 of them; fewer: nothing) to `layer`.
//   thin:  one stroke; with `taper`, widths ramp from kTaperMin x pen at the ends to
//          the pen over kTaperLengthMm (PDF/PNG; the plotter ignores widths).
//   thick: silhouettePasses strokes of pen width offset side by side so that together
//          they span silhouetteWidth (the plotter draws the thickness as passes, and
//          PDF/PNG show the same); with one pass, one stroke whose widths are
//          silhouetteWidth.
void emitStroke(Layer& layer, const std::vector<Vec2>& points, bool thick, bool taper,
                const IllustrationParams& params);

}  // namespace hatch::detail
