#pragma once
// A z-buffer of the mesh seen by a camera, for hidden-line removal and for
// reference renderings in tests.

#include <vector>

#include "hatch/core/types.h"
#include "hatch/view/camera.h"

namespace hatch {

class DepthBuffer {
 public:
  // Rasterizes every triangle of `soup` (both windings) at `pixelsPerUnit` pixels per
  // drawing unit (>= 1 recommended). Depth is camera-space depth (Camera::toDrawing().z).
  DepthBuffer(const TriangleSoup& soup, const Camera& camera, double pixelsPerUnit);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double pixelsPerUnit() const { return ppu_; }

  // Depth of the nearest surface at drawing point (x, y); +infinity where no surface.
  // Points outside the drawing return +infinity.
  double depthAt(double x, double y) const;
  // Index of the nearest triangle at (x, y), -1 where no surface.
  int triangleAt(double x, double y) const;
  // True when the model point p is not hidden: its depth is within `tolerance`
  // (model units) of the nearest depth at its projection, or nothing covers it.
  bool visible(const Vec3& p, double tolerance) const;

 private:
  int cols_ = 0, rows_ = 0;
  double ppu_ = 1.0;
  Camera camera_;
  std::vector<float> depth_;
  std::vector<int> triangle_;
};

}  // namespace hatch
