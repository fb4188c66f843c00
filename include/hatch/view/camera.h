#pragma once
// The camera: model coordinates (as in the input file) -> drawing coordinates.
// Conventions (also those of --camera-out):
//   view:       model -> camera, camera looks down -Z, +Y up on the page.
//   projection: camera -> clip, OpenGL convention (NDC z in [-1, 1], near -> -1).
//   NDC -> drawing: x: -1 -> 0, +1 -> width;  y: +1 -> 0, -1 -> height.

#include <optional>
#include <string>

#include "hatch/core/types.h"

namespace hatch {

struct CameraParams {
  double azimuthDeg = 30.0;     // degrees, about the up axis, from +Z toward +X
  double elevationDeg = 20.0;   // degrees above the horizontal plane
  char up = 'y';                // 'y' or 'z': the model's up axis
  std::optional<Vec3> eye;      // model coordinates; with `target`, overrides the view angles
  std::optional<Vec3> target;   // model coordinates; default: bounding-box centre
  double fovDeg = 30.0;         // vertical field of view, degrees (perspective only)
  bool orthographic = false;
  double margin = -1.0;         // drawing units left free around the bounding sphere;
                                // < 0: 5% of the shorter page side
};

struct Camera {
  Mat4 view = Mat4::Identity();
  Mat4 projection = Mat4::Identity();
  double width = 800, height = 800;  // drawing (viewBox) size
  bool orthographic = false;
  Vec3 eye = Vec3::Zero();       // model coordinates (ortho: a point behind the scene on the axis)
  Vec3 forward = Vec3::UnitZ();  // unit viewing axis, model coordinates
  double nearPlane = 0.1, farPlane = 10.0;  // camera-space distances along -Z

  // Model point -> (x, y) drawing coordinates and z = camera-space depth (distance
  // along the viewing axis, model units; larger is farther).
  Vec3 toDrawing(const Vec3& p) const;
  // Unit direction from the eye toward p (orthographic: `forward`).
  Vec3 viewDirection(const Vec3& p) const;
};

// Frames the bounding sphere of the soup (centre = bounding-box centre) so that
// it fills the drawing minus the margin. Throws Error(Usage) on a degenerate setup
// (eye == target, up parallel to the view, non-positive size or fov).
Camera makeCamera(const TriangleSoup& soup, const CameraParams& params, double width, double height);

// The --camera-out JSON: {"width", "height", "view": [16], "projection": [16], "orthographic"}.
std::string cameraJson(const Camera& camera);

}  // namespace hatch
