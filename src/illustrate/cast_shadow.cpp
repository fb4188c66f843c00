// Cast shadows (past the paper): a shadow map along the light, read with the view's
// visibility tolerance (cast_shadow.h).
#include "hatch/illustrate/cast_shadow.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "hatch/mesh/weld.h"

namespace hatch {
namespace {

// An orthographic camera looking along `lightDirection` at the bounding sphere, the
// square page kShadowMapPixels drawing units wide (one depth pixel per unit).
Camera lightCameraFor(const TriangleSoup& soup, const Vec3& lightDirection) {
  const Bounds box = computeBounds(soup);
  const double reach = std::max(1.0, 2.0 * box.diagonal());
  CameraParams cp;
  cp.orthographic = true;
  cp.target = box.center();
  cp.eye = box.center() - reach * lightDirection.normalized();
  cp.margin = 0.01 * kShadowMapPixels;
  return makeCamera(soup, cp, kShadowMapPixels, kShadowMapPixels);
}

}  // namespace

CastShadow::CastShadow(const TriangleSoup& soup, const Vec3& lightDirection)
    : camera_(lightCameraFor(soup, lightDirection)), depth_(soup, camera_, 1.0), tolerance_(soup, camera_, depth_) {}

bool CastShadow::lit(const Vec3& p, double lightCos) const {
  return depth_.visible(p, tolerance_.toleranceAt(p, lightCos));
}

Tone withCastShadow(Tone tone, const Vec3& p, const CastShadow& shadow, const IllustrationParams& params) {
  if (!(tone.light > 0.0) || shadow.lit(p, tone.light)) return tone;
  tone.light = 0.0;
  tone.level = classifyTone(tone.view, tone.light, params);
  return tone;
}

}  // namespace hatch
