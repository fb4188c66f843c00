#pragma once
// The camera: model coordinates (as in the input file) -> drawing coordinates.
// Conventions (also those of --camera-out):
//   view:       model -> camera, camera looks down -Z, +Y up on the page (gluLookAt).
//   projection: camera -> clip, OpenGL convention (NDC z in [-1, 1], near -> -1)
//               (gluPerspective / glOrtho).
//   NDC -> drawing: x: -1 -> 0, +1 -> width;  y: +1 -> 0, -1 -> height.
//
// View angles (--view AZ,EL, degrees). The eye lies in direction d from the target:
//   up = 'y': d = (sin az cos el,  sin el,          cos az cos el)
//             azimuth about +Y from +Z toward +X; az = 0, el = 0 looks along -Z.
//   up = 'z': d = (sin az cos el, -cos az cos el,   sin el)
//             azimuth about +Z from -Y toward +X; az = 0, el = 0 looks along +Y
//             (the usual "front" view of z-up models, as in Blender).
// The z-up convention is the y-up one rotated by +90 degrees about X, so a model
// rotated from y-up to z-up gives the same picture with the same angles.
// The page's up vector is d/d(el): (for y-up) (-sin az sin el, cos el, -cos az sin el),
// equal to gluLookAt's with the model's up axis whenever |el| < 90 and continuous at
// el = +-90 (looking straight down, the +Z (y-up) / -Y (z-up) side is at the page bottom).
//
// Framing: the bounding sphere has centre = bounding-box centre of the referenced
// vertices and radius R = largest distance of a referenced vertex from it (an empty
// soup frames the unit sphere at the origin; R = 0 is replaced by 1).
// The target is always at the page centre; the framed sphere is the one around the
// target enclosing the bounding sphere, radius R' = R + |centre - target| (= R by default).
//   * angles (no eye): perspective puts the eye at distance D = R' / sin(a), a = the
//       smaller of the half-angles that the page minus the margin subtends vertically
//       and horizontally (fovDeg is the full page height), so the framed sphere just
//       fits the shorter side minus the margin.
//     Orthographic: the scale maps R' to half the shorter side minus the margin.
//   * explicit eye: the eye and fovDeg are kept, the framing is whatever they give
//     (perspective); orthographic keeps the eye and fits the framed sphere by scale.
//     An eye straight above/below the target along the up axis uses the same
//     fallback page-up vector as el = +-90 with az = 0.
// near/far bracket the bounding sphere with 5% slack (perspective near >= 1e-4 R).

#include <optional>
#include <string>

#include "hatch/core/types.h"

namespace hatch {

struct CameraParams {
  double azimuthDeg = 30.0;     // degrees, about the up axis, from +Z toward +X (y-up; see above)
  double elevationDeg = 20.0;   // degrees above the horizontal plane
  char up = 'y';                // 'y' or 'z': the model's up axis
  std::optional<Vec3> eye;      // model coordinates; with `target`, overrides the view angles
  std::optional<Vec3> target;   // model coordinates; default: bounding-box centre
  double fovDeg = 30.0;         // vertical field of view of the whole page, degrees
                                // (perspective only; must lie in (0, 180))
  bool orthographic = false;
  double margin = -1.0;         // drawing units left free around the bounding sphere;
                                // < 0: 5% of the shorter page side
};

struct Camera {
  Mat4 view = Mat4::Identity();
  Mat4 projection = Mat4::Identity();
  double width = 800, height = 800;  // drawing (viewBox) size
  bool orthographic = false;
  Vec3 eye = Vec3::Zero();       // model coordinates (ortho: a point on the axis, outside the sphere,
                                 // on the viewer's side unless an explicit eye says otherwise)
  Vec3 forward = Vec3::UnitZ();  // unit viewing axis, model coordinates
  double nearPlane = 0.1, farPlane = 10.0;  // camera-space distances along -Z

  // Model point -> (x, y) drawing coordinates and z = camera-space depth (distance
  // along the viewing axis, model units; larger is farther). Perspective: meaningless
  // for points at or behind the eye plane (depth <= 0).
  Vec3 toDrawing(const Vec3& p) const;
  // Inverse of toDrawing: drawing (x, y) and camera-space depth -> model point.
  Vec3 fromDrawing(double x, double y, double depth) const;
  // Unit direction from the eye toward p (orthographic: `forward`).
  Vec3 viewDirection(const Vec3& p) const;
};

// Frames the bounding sphere of the soup (centre = bounding-box centre) so that
// it fills the drawing minus the margin. Throws Error(Usage) on a degenerate setup:
// eye == target, non-positive or non-finite size, fov outside (0, 180) (perspective),
// a margin leaving no room, an up axis other than 'y'/'z', non-finite angles.
Camera makeCamera(const TriangleSoup& soup, const CameraParams& params, double width, double height);

// The --camera-out JSON: {"width", "height", "view": [16], "projection": [16], "orthographic"},
// matrices row-major, numbers printed with %.17g (they reproduce the doubles exactly).
std::string cameraJson(const Camera& camera);

}  // namespace hatch
