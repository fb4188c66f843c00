#pragma once
// Stroke visibility against the depth buffer (past the paper, which culls whole
// particles with d < 0): every sample of every stroke is tested, and strokes are
// cut where they pass behind the surface, leave it (past the silhouette) or leave
// the drawing.
//
// Tolerance (model units): base + slope, where base = the given tolerance, or
// 2e-3 x the bounding-box diagonal when none is given, and slope = the depth
// change across 1.5 depth-buffer pixels on a surface seen at view cosine d,
// pixel footprint x tan(acos d), capped at 8 x base. The slope term keeps points
// near the silhouette, where the buffer's depth varies steeply within a pixel, from
// being declared hidden by their own surface.

#include <optional>
#include <utility>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

class StrokeVisibility {
 public:
  // `tolerance`: the base, model units (none: automatic, above). Keeps references: all
  // arguments must outlive it.
  StrokeVisibility(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                   std::optional<double> tolerance = std::nullopt);

  double baseTolerance() const { return base_; }
  // Model units of surface per drawing unit at p, across the view.
  double modelPerDrawingUnit(const Vec3& p) const;
  // Tolerance at model point p on a surface seen at view cosine viewCos (in [0, 1]).
  double toleranceAt(const Vec3& p, double viewCos) const;
  // p (model coordinates, on or near the surface) is inside the drawing, covered by
  // the surface and not hidden by a nearer part of it.
  bool visible(const Vec3& p, double viewCos) const;
  // The visible surface point under drawing point (x, y): the ray through it meets
  // the nearest triangle of the depth buffer. triangle = -1 where nothing is drawn.
  SurfacePoint surfaceAt(double x, double y) const;

 private:
  const TriangleSoup& soup_;
  const Camera& camera_;
  const DepthBuffer& depth_;
  Mat4 inverseViewProjection_;
  Vec3 right_;  // camera x axis, model coordinates
  double base_ = 0.0;
};

// Index ranges [begin, end) of the runs of consecutive true flags with at least two
// entries (a polyline cut where its samples are not kept). Empty input: no runs.
std::vector<std::pair<size_t, size_t>> keptRuns(const std::vector<bool>& keep);

}  // namespace hatch
