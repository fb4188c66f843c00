#pragma once
// Reference shading: the model's Lambertian darkness per depth-buffer pixel, for
// tone-fidelity and ink-off-silhouette tests.

#include <vector>

#include "hatch/core/types.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

// Same pixel grid as the DepthBuffer it was made from: pixel (i, j) (column i, row j,
// row 0 at the top) covers the drawing square [i/ppu, (i+1)/ppu) x [j/ppu, (j+1)/ppu).
struct ToneImage {
  int cols = 0, rows = 0;
  double pixelsPerUnit = 1.0;
  // Row-major, value[j * cols + i]: darkness 1 - max(0, n.l) in [0, 1] where a surface
  // covers the pixel, -1 where background.
  std::vector<double> value;
  double at(int i, int j) const { return value[static_cast<size_t>(j) * cols + i]; }
  // The pixel containing drawing point (x, y); -1 outside the image or on background.
  double atDrawing(double x, double y) const;
};

// Darkness of the visible triangle at every pixel of `depth` (built from `soup` and
// `camera`). n is the visible triangle's unit normal turned toward the viewer (two-sided:
// flipped when it faces away from the eye at the pixel's surface point), l the unit vector
// toward the light: -lightDirection (lightDirection points from the light into the scene,
// model coordinates); when lightDirection is zero, a headlight: l = toward the eye at each
// pixel's surface point (orthographic: -forward). Degenerate triangles count as facing the light.
// Deterministic for any thread count.
ToneImage computeLambertTone(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                             const Vec3& lightDirection);

}  // namespace hatch
