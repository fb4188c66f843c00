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
//   1.5 x penWidth: converging lines stop before their ink merges into a blot)
//   (a uniform drawing grid answers the queries). Passes, in order:
//   continuousTone (default; Jobard & Lefer's variable density):
//     1. direction field, d_sep from 1.5 x spacing at theta1 to 0.55 x spacing at theta2
//        and 0.45 x spacing at tone 0 (1 / d_sep linear in the tone cosine)
//     2. cross field,     d_sep from crossSpacing at theta2 to 0.6 x crossSpacing at
//        tone 0, in shadows (its own grid)
//   the paper's steps (continuousTone = false):
//     1. direction field, d_sep = spacing,       where the tone is midtone or darker
//     2. direction field, d_sep = spacing / 2,   in shadows (between the lines of 1)
//     3. cross field,     d_sep = crossSpacing,  in shadows (its own grid)
//   Lines stop where the tone leaves their pass's levels, at occlusions and off the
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
