#pragma once
// Style `paper` (paper section 4, "Surface art style rules", Figure 6): at every
// visible particle one straight segment of segmentLength (drawing units after the
// mm conversion) along the projection of its v_tan (midtones and darker) and one
// along its b = v_tan x n_T, or v_tan x n_i (eq. 7) with NormalSource::Sph, drawn as
// the 3D vector the paper draws (shadows and silhouettes), centred on the particle.
// Silhouette-level segments go to the silhouette layer, drawn thick.
// A segment is the projection of the 3D tangent line through the particle; each of
// its samples is kept only while that tangent point stays on the visible surface
// (within the StrokeVisibility tolerance of the closest surface point, covered and
// not hidden), so segments stop at occlusions and at the silhouette.
// Which particles draw (the tonal value map's families, tone_map.h) is chosen in two
// passes: each particle's share of the map's tone, then, by the particles' newest family,
// what the page still lacks of the target beyond one segment's grain, measured (the first
// pass's ink blurred 1 mm over the model, PageInk): where the fluid left clumps and gaps,
// or segments overlap or are cut, the first pass falls short of the share it was counted
// for.

#include "hatch/illustrate/illustrate.h"
#include "strokes.h"

namespace hatch::detail {

// Fills out.hatch, out.cross, out.silhouette (appending) and out.stats
// ("particles": per-level counts, "hidden", "undefined_field"; "topped_up": particles
// that drew in the second pass; "samples_cut").
// Particles are visited in index order; the result does not depend on threads.
void drawPaperStrokes(const IllustrationContext& ctx, Illustration& out);

}  // namespace hatch::detail
