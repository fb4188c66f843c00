#pragma once
// Pens by model part (--pens-by, mesh/load.h PartsBy): the illustration's hatch,
// cross and silhouette layers cut into one set of three pens per part of the model,
// so that a model of two materials plots with two sets of pens as it comes.
//
// The strokes are those of the whole model (the tone rules and spacing are applied
// everywhere, each part on its own faces), then every stroke point takes the part of
// the triangle the depth buffer shows under it (just off the surface, at a silhouette:
// the nearest covered pixel within 3 pixels, else its neighbours along the stroke), a
// run of points shorter than `minRun` joins the longer of the runs beside it, and a
// stroke is cut where its part changes, halfway between the two samples (both pieces
// share that point: no ink is lost or doubled).

#include <string>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/draw/drawing.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

// For part k (soup.parts order) the layers hatch, cross, silhouette with pens 2 + 3k,
// 3 + 3k, 4 + 3k (pen 1 stays the outline), named "hatch <part>", ... (partLabel), in
// the part's preview colour (partColor), in pen order. `soup` must carry parts
// (triangleParts the size of triangles) and be the soup `depth` was rasterized from.
// `minRun` in drawing units (>= 0).
std::vector<Layer> layersByPart(Illustration ill, const TriangleSoup& soup, const DepthBuffer& depth, double minRun);

// A part's name as a layer label shows it: ASCII digits become fullwidth digits
// (U+FF10..U+FF19), because vpype makes a layer's number from every ASCII digit in its
// label ("2 hatch Material.001" would be layer 2001) while AxiDraw reads the leading
// number only: so both read the pen number alone.
std::string partLabel(const std::string& name);

// The PDF/PNG ink of part `index` of `count`: the file's colour, darkened where it is
// lighter than a relative luminance of 0.6 so that it shows on white; without a colour,
// black for a single part and otherwise a fixed palette of distinct inks.
Vec3 partColor(const MeshPart& part, size_t index, size_t count);

}  // namespace hatch
