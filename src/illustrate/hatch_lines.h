#pragma once
// Style `lines` (past the paper): continuous hatching curves traced through the
// interpolated fields on the surface, evenly spaced in the drawing (Jobard & Lefer
// 1997, "Creating evenly-spaced streamlines of arbitrary density").
//   Tracing: RK2 (midpoint) in model space; every position is snapped back to the
//   surface with TriangleIndex::closest and the direction re-taken in the tangent
//   plane there (CrossField::fieldAt), its sign kept consistent along the curve.
//   The model step is chosen so one step moves about kLineStepMm in the drawing (at
//   most half the particle spacing). Each sample is projected with Camera::toDrawing.
//   Spacing (drawing units): a line starts only where no line of its family is
//   closer than d_sep and stops where one is closer than d_test = max(kTestRatio x d_sep,
//   1.5 x penWidth: converging lines stop before their ink merges into a blot), the
//   smaller of the two lines' d_test (so a line entering a denser region, as at a cast
//   shadow's border, runs on into it instead of leaving a white band)
//   (a uniform drawing grid per family answers the queries). d_sep follows the tonal
//   value map (tone_map.h; Jobard & Lefer's variable density): one pass per family the
//   map draws, lightest first,
//     1. direction field, 2. cross field, 3. their diagonal (cross pen),
//   each with d_sep = gain x penWidth / c, drawn where c >= kMinCoverage. Family 1's
//   c is the map's and its gain is measured on the page: it is drawn once as a probe (at
//   kSpacingGain, longer steps, not kept), and the spacing its lines actually kept, seen
//   2 mm from afar, sets the gain where it is drawn again; a later family's c is what the
//   map asks of it and the lighter families together over the paper those actually left,
//   measured on the page (PageInk: their strokes' ink blurred 1 mm over the model), so it
//   makes up their shortfall (never denser than kDensestSpacing pen widths); a map of
//   fewer than three families gets one more family at its darkest level, for what is
//   still missing there. Each line shifts the level borders by its own fixed amount
//   (kStagger), so line ends stagger across a border.
//   Lines stop where the map stops drawing their family, at occlusions and off the
//   surface (StrokeVisibility), at boundaries (snapping jumps), at field
//   singularities (coherence < kMinCoherence) and when they close on themselves.
//   Every pass also adds (its own grid, last):
//     contour: the contour tangent n x v (perpendicular to the normal and the view, so
//              it projects along the silhouette), d_sep = 2 x silhouetteWidth, in the
//              silhouette band only: the rim is a few long thick lines along the
//              outline (silhouette layer, emitStroke thick) instead of thick stubs of
//              both fields crossing it.
//   Hatching lines are drawn whole (thin, tapered at their ends), through the
//   silhouette band up to the contour. Lines shorter than minLength are dropped.
//   Seeds: first the JL candidates at +-d_sep beside the lines already traced
//   (breadth first), then a scanline over the drawing at d_sep / 2, each seed
//   unprojected to the visible surface (StrokeVisibility::surfaceAt). Fully
//   sequential and deterministic.

#include "hatch/illustrate/illustrate.h"
#include "strokes.h"

namespace hatch::detail {

// Appends to out.hatch, out.cross, out.silhouette; out.stats gets "lines"
// (traced, kept, too_short per pass) and "samples_cut" (samples where a line stopped
// because it became hidden or left the visible surface).
void traceHatchLines(const IllustrationContext& ctx, Illustration& out);

}  // namespace hatch::detail
