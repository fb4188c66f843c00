#pragma once
// A z-buffer of the mesh seen by a camera, for hidden-line removal and for
// reference renderings in tests.
//
// Pixels: pixel (i, j) (column i, row j, row 0 at the top) covers the drawing square
// [i/ppu, (i+1)/ppu) x [j/ppu, (j+1)/ppu) and is sampled at its centre; cols =
// ceil(width * ppu), rows = ceil(height * ppu). A pixel holds the camera-space depth
// (Camera::toDrawing().z, model units) of the nearest triangle covering its centre
// (perspective-correct: 1/depth is interpolated in screen space), and that triangle's
// index in the soup; ties (equal float depth) go to the lowest triangle index, so the
// buffer is identical whatever the thread count or triangle order inside a tile.
// Both windings are drawn; soups and non-manifold input need no connectivity.
// Perspective: triangles are clipped at the near plane (the part nearer than
// Camera::nearPlane is dropped); nothing is clipped at the far plane. Orthographic:
// nothing is clipped. Degenerate (zero screen area) triangles cover nothing.
// An empty soup gives an all-background buffer (depth +infinity, triangle -1).

#include <vector>

#include "hatch/core/types.h"
#include "hatch/view/camera.h"

namespace hatch {

// The most pixels a depth buffer may have (2^28: 2 GB of depth and triangle index).
inline constexpr double kMaxDepthBufferPixels = double(1 << 28);

class DepthBuffer {
 public:
  // Rasterizes every triangle of `soup` (both windings) at `pixelsPerUnit` pixels per
  // drawing unit (>= 1 recommended). Depth is camera-space depth (Camera::toDrawing().z).
  // Throws Error(Usage) when pixelsPerUnit is not positive and finite or the buffer
  // would exceed 2^28 pixels; Error(Input) on a triangle index out of range.
  DepthBuffer(const TriangleSoup& soup, const Camera& camera, double pixelsPerUnit);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double pixelsPerUnit() const { return ppu_; }
  const Camera& camera() const { return camera_; }

  // Depth of the nearest surface at drawing point (x, y): the value of the pixel that
  // contains (x, y); +infinity where no surface. Points outside the drawing return +infinity.
  double depthAt(double x, double y) const;
  // Index of the nearest triangle at (x, y) (same pixel as depthAt), -1 where no surface
  // or outside the drawing.
  int triangleAt(double x, double y) const;
  // Largest depth over the (up to) 2x2 pixels whose centres surround (x, y) (the
  // bilinear footprint of the point); +infinity if any of them is background or lies
  // outside the drawing. For a surface that is planar over the footprint this is >= the
  // surface's true depth at (x, y) (1/depth is linear in screen space), so a point on
  // the surface is never found behind it.
  double farthestAround(double x, double y) const;
  // True when the model point p is not hidden: its depth is within `tolerance`
  // (model units) of farthestAround() at its projection, or nothing covers it there.
  // A point on the surface is thus never hidden by the surface it lies on, even at a
  // silhouette or on a steep slope; a point just behind an occluder's edge may be seen
  // up to one pixel beyond it. Perspective: points nearer than the near plane are not visible.
  bool visible(const Vec3& p, double tolerance) const;

  // Raw pixels (0 <= i < cols, 0 <= j < rows; no bounds check).
  double pixelDepth(int i, int j) const { return depth_[static_cast<size_t>(j) * cols_ + i]; }
  int pixelTriangle(int i, int j) const { return triangle_[static_cast<size_t>(j) * cols_ + i]; }

 private:
  int cols_ = 0, rows_ = 0;
  double ppu_ = 1.0;
  Camera camera_;
  std::vector<float> depth_;
  std::vector<int> triangle_;
};

}  // namespace hatch
