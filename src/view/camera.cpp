// Camera framing and the model -> drawing transform (gluLookAt / gluPerspective /
// glOrtho conventions; see include/hatch/view/camera.h).
#include "hatch/view/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "hatch/mesh/weld.h"

namespace hatch {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSlack = 1.05;  // near/far bracket the bounding sphere by 5% of R

struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 1.0;
};

// Bounding sphere of the referenced vertices (centre = bounding-box centre).
Sphere boundingSphere(const TriangleSoup& soup) {
  Sphere s;
  const std::optional<Bounds> box = referencedBounds(soup);
  if (!box) return s;  // nothing referenced: unit sphere
  s.centre = 0.5 * (box->lo + box->hi);
  double r2 = 0.0;
  const int n = static_cast<int>(soup.positions.size());
  for (const Tri& t : soup.triangles)
    for (int k : t)
      if (k >= 0 && k < n) r2 = std::max(r2, (soup.positions[k] - s.centre).squaredNorm());
  s.radius = r2 > 0.0 ? std::sqrt(r2) : 1.0;
  if (!std::isfinite(s.radius) || !s.centre.allFinite()) usageError("model coordinates are not finite");
  return s;
}

Vec3 upAxis(char up) {
  if (up == 'y' || up == 'Y') return Vec3::UnitY();
  if (up == 'z' || up == 'Z') return Vec3::UnitZ();
  usageError(std::string("up axis must be 'y' or 'z', not '") + up + "'");
}

// y-up frame -> the model's frame: identity for y-up, +90 degrees about X for z-up.
Vec3 fromYUp(const Vec3& v, char up) {
  if (up == 'y' || up == 'Y') return v;
  return Vec3(v.x(), -v.z(), v.y());
}

// Unit eye direction (from target toward the eye) and page-up vector for --view.
void viewAngles(double azDeg, double elDeg, char up, Vec3& dir, Vec3& pageUp) {
  const double az = azDeg * kPi / 180.0, el = elDeg * kPi / 180.0;
  dir = fromYUp(Vec3(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)), up);
  pageUp = fromYUp(Vec3(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el)), up);
}

// gluLookAt: rows s, u, -f with translation.
Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 perspective(double fovyRad, double aspect, double n, double f) {
  const double c = 1.0 / std::tan(0.5 * fovyRad);
  Mat4 m = Mat4::Zero();
  m(0, 0) = c / aspect;
  m(1, 1) = c;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = 2.0 / (r - l);
  m(1, 1) = 2.0 / (t - b);
  m(2, 2) = -2.0 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

// Page-up vector for an explicit eye: the model's up axis, or the el = +-90 fallback.
Vec3 explicitUp(const Vec3& forward, char up) {
  const Vec3 u = upAxis(up);
  if (forward.cross(u).norm() > 1e-9) return u;
  Vec3 dir, pageUp;
  viewAngles(0.0, forward.dot(u) < 0 ? 90.0 : -90.0, up, dir, pageUp);
  return pageUp;
}

void validate(const CameraParams& p, double width, double height) {
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
    usageError("drawing size must be positive and finite");
  if (!p.orthographic && !(p.fovDeg > 0.0 && p.fovDeg < 180.0))
    usageError("field of view must lie in (0, 180) degrees");
  if (!std::isfinite(p.azimuthDeg) || !std::isfinite(p.elevationDeg) || !std::isfinite(p.margin))
    usageError("view angles and margin must be finite");
  if ((p.eye && !p.eye->allFinite()) || (p.target && !p.target->allFinite()))
    usageError("eye and target must be finite");
  upAxis(p.up);
}

}  // namespace

Vec3 Camera::toDrawing(const Vec3& p) const {
  const Eigen::Vector4d c = view * p.homogeneous();
  const Eigen::Vector4d clip = projection * c;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return Vec3(0.5 * (nx + 1.0) * width, 0.5 * (1.0 - ny) * height, -c.z());
}

Vec3 Camera::fromDrawing(double x, double y, double depth) const {
  const double nx = 2.0 * x / width - 1.0, ny = 1.0 - 2.0 * y / height;
  // Camera space: x_c = (nx * w - P03) / P00 with w = depth (perspective) or 1 (ortho).
  const double w = orthographic ? 1.0 : depth;
  const Vec3 c((nx * w - projection(0, 3) - projection(0, 2) * -depth) / projection(0, 0),
               (ny * w - projection(1, 3) - projection(1, 2) * -depth) / projection(1, 1), -depth);
  const Eigen::Matrix3d r = view.block<3, 3>(0, 0);
  return r.transpose() * (c - view.block<3, 1>(0, 3));
}

Vec3 Camera::viewDirection(const Vec3& p) const {
  if (orthographic) return forward;
  const Vec3 d = p - eye;
  const double n = d.norm();
  return n > 0 ? Vec3(d / n) : forward;
}

Camera makeCamera(const TriangleSoup& soup, const CameraParams& params, double width, double height) {
  validate(params, width, height);
  const Sphere sphere = boundingSphere(soup);
  const double R = sphere.radius;
  const double shorter = std::min(width, height);
  const double margin = params.margin < 0 ? 0.05 * shorter : params.margin;
  if (2.0 * margin >= shorter) usageError("margin leaves no room for the drawing");
  const Vec3 target = params.target.value_or(sphere.centre);
  // Frame the sphere around the target that encloses the bounding sphere.
  const double framed = R + (sphere.centre - target).norm();

  // Eye direction and page-up vector.
  Vec3 dir, pageUp;
  if (params.eye) {
    if ((*params.eye - target).norm() <= 1e-12 * R) usageError("eye and target coincide");
    dir = (*params.eye - target).normalized();
    pageUp = explicitUp(-dir, params.up);
  } else {
    viewAngles(params.azimuthDeg, params.elevationDeg, params.up, dir, pageUp);
  }

  // Eye position: explicit, or at the framing distance (perspective) / outside the sphere (ortho).
  const double fovy = params.fovDeg * kPi / 180.0;
  const double t = std::tan(0.5 * fovy);
  const double halfAngle = std::atan(t * (shorter - 2.0 * margin) / height);
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.orthographic = params.orthographic;
  if (params.eye) cam.eye = *params.eye;
  else if (params.orthographic) cam.eye = target + 2.0 * framed * dir;
  else cam.eye = target + framed / std::sin(halfAngle) * dir;
  cam.forward = -dir;
  cam.view = lookAt(cam.eye, target, pageUp);

  // near/far bracket the sphere along the viewing axis.
  const double centreDepth = (sphere.centre - cam.eye).dot(cam.forward);
  cam.farPlane = centreDepth + kSlack * R;
  cam.nearPlane = centreDepth - kSlack * R;
  if (!params.orthographic) cam.nearPlane = std::max(cam.nearPlane, 1e-4 * R);
  if (!(cam.farPlane > cam.nearPlane)) usageError("the model lies behind the eye");

  if (params.orthographic) {
    const double scale = (shorter - 2.0 * margin) / (2.0 * framed);  // drawing units per model unit
    const double hw = 0.5 * width / scale, hh = 0.5 * height / scale;
    cam.projection = ortho(-hw, hw, -hh, hh, cam.nearPlane, cam.farPlane);
  } else {
    cam.projection = perspective(fovy, width / height, cam.nearPlane, cam.farPlane);
  }
  return cam;
}

std::string cameraJson(const Camera& camera) {
  std::string out;
  char buf[40];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out += buf;
  };
  auto matrix = [&](const char* name, const Mat4& m) {
    out += std::string("\"") + name + "\": [";
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        if (r || c) out += ", ";
        num(m(r, c));
      }
    out += "]";
  };
  out += "{\"width\": ";
  num(camera.width);
  out += ", \"height\": ";
  num(camera.height);
  out += ", ";
  matrix("view", camera.view);
  out += ", ";
  matrix("projection", camera.projection);
  out += std::string(", \"orthographic\": ") + (camera.orthographic ? "true" : "false") + "}\n";
  return out;
}

}  // namespace hatch
