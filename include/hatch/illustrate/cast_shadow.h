#pragma once
// Cast shadows (--shadows, past the paper): the points that a directional light does
// not reach take the darkest tone of the tonal value map, so they are cross-hatched
// like the paper's shadowed parts, and the shadow's border is drawn by the change of
// hatching there: no outline follows it.
//
// A shadow map: the soup's depth buffer seen along the light (orthographic, both
// windings, the view's rasterizer: depth_buffer.h), kShadowMapPixels on a side over
// the bounding sphere. A surface point is lit when that buffer does not hide it, with
// the view's visibility tolerance (stroke_visibility.h: 2e-3 x the bounding-box
// diagonal, plus the depth change across 1.5 light pixels at the point's angle to the
// light), so a surface never shadows itself (no acne) and soups and non-manifold
// models need no connectivity. Points nothing covers in the light's buffer are lit
// (no occluder lies between them and the light). Deterministic for any thread count.
// All positions are model coordinates.

#include "hatch/core/types.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/illustrate/stroke_visibility.h"
#include "hatch/illustrate/tone.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {

// Pixels on a side of the shadow map: the view's depth buffer resolution (render()'s
// 2048 on the longer page side), so a shadow's border is as sharp as an occlusion.
inline constexpr int kShadowMapPixels = 2048;

class CastShadow {
 public:
  // `lightDirection`: from the light into the scene, non-zero. Keeps a reference to
  // `soup` (it must outlive this). Not copyable or movable (the visibility test refers
  // to the members). An empty soup lights everything.
  CastShadow(const TriangleSoup& soup, const Vec3& lightDirection);
  CastShadow(const CastShadow&) = delete;
  CastShadow& operator=(const CastShadow&) = delete;

  // Whether the light reaches p (on or near the surface). lightCos: the cosine between
  // the surface normal and the direction toward the light, in (0, 1] (the tolerance
  // grows toward grazing light, as the view's does toward the silhouette).
  bool lit(const Vec3& p, double lightCos) const;
  const Camera& lightCamera() const { return camera_; }

 private:
  Camera camera_;
  DepthBuffer depth_;
  StrokeVisibility tolerance_;
};

// `tone` (toneAt at p) with the cast shadow: where the surface faces the light
// (tone.light > 0) and the light does not reach p, the tone cosine becomes 0 (the tonal
// value map's darkest tone) and the level is classified again (a shadow, unless in the
// silhouette band). Elsewhere unchanged: a surface facing away from the light is
// already at the darkest tone.
Tone withCastShadow(Tone tone, const Vec3& p, const CastShadow& shadow, const IllustrationParams& params);

}  // namespace hatch
