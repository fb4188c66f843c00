#pragma once
// The outline layer: visible contour (silhouette) and boundary edges of the welded
// mesh, with hidden parts removed against the depth buffer.

#include "hatch/draw/drawing.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

struct OutlineParams {
  double width = 0.5;          // pen width, drawing units... set by the CLI from the page
  double sampleStep = 0.5;     // visibility test every this many drawing units along an edge
  double depthTolerance = 0.0; // model units; <= 0: 1e-3 of the bounding-box diagonal... see .cpp
  bool creases = false;        // also draw sharp feature edges (dihedral > creaseAngleDeg)
  double creaseAngleDeg = 60;
};

// Edges between a front- and a back-facing triangle of the welded mesh, plus
// boundary edges (and non-manifold edges), clipped to their visible parts.
Layer drawOutline(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth, const OutlineParams& params);

}  // namespace hatch
