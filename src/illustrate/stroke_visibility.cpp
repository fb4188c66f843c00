// Stroke visibility: every stroke sample against the depth buffer (past the paper).
#include "hatch/illustrate/stroke_visibility.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "hatch/mesh/weld.h"

namespace hatch {

StrokeVisibility::StrokeVisibility(const TriangleSoup& soup, const Camera& camera, const DepthBuffer& depth,
                                   std::optional<double> tolerance)
    : soup_(soup), camera_(camera), depth_(depth) {
  inverseViewProjection_ = (camera.projection * camera.view).inverse();
  right_ = camera.view.block<1, 3>(0, 0).transpose().normalized();
  base_ = tolerance ? *tolerance : 2e-3 * referencedBounds(soup).value_or(Bounds{}).diagonal();
}

double StrokeVisibility::modelPerDrawingUnit(const Vec3& p) const {
  const double eps = std::max(1e-9, 1e-6 * std::max(1.0, (p - camera_.eye).norm()));
  const double units = (camera_.toDrawing(p + eps * right_) - camera_.toDrawing(p)).head<2>().norm();
  return units > 0.0 ? eps / units : 0.0;
}

double StrokeVisibility::toleranceAt(const Vec3& p, double viewCos) const {
  const double c = std::clamp(viewCos, 1e-3, 1.0);
  const double tanAngle = std::sqrt(std::max(0.0, 1.0 - c * c)) / c;
  const double pixel = modelPerDrawingUnit(p) / depth_.pixelsPerUnit();
  return base_ + std::min(1.5 * pixel * tanAngle, 8.0 * base_);
}

bool StrokeVisibility::visible(const Vec3& p, double viewCos) const {
  const Vec3 q = camera_.toDrawing(p);
  if (!q.allFinite() || q.x() < 0.0 || q.y() < 0.0 || q.x() > camera_.width || q.y() > camera_.height)
    return false;
  if (!std::isfinite(depth_.depthAt(q.x(), q.y()))) return false;  // off the model
  return depth_.visible(p, toleranceAt(p, viewCos));
}

SurfacePoint StrokeVisibility::surfaceAt(double x, double y) const {
  SurfacePoint s;
  const int t = depth_.triangleAt(x, y);
  if (t < 0 || t >= static_cast<int>(soup_.triangles.size())) return s;
  // The ray through (x, y): NDC at the near and far planes, back to model space.
  const double nx = 2.0 * x / camera_.width - 1.0, ny = 1.0 - 2.0 * y / camera_.height;
  Eigen::Vector4d a = inverseViewProjection_ * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  Eigen::Vector4d b = inverseViewProjection_ * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const Vec3 o = a.head<3>() / a.w(), d = b.head<3>() / b.w() - o;
  const Tri& f = soup_.triangles[t];
  const Vec3 &p0 = soup_.positions[f[0]], &p1 = soup_.positions[f[1]], &p2 = soup_.positions[f[2]];
  const Vec3 n = (p1 - p0).cross(p2 - p0);
  const double denom = n.dot(d);
  // Ray-plane hit (a grazing triangle: the point nearest the ray's middle), then clamped to the triangle.
  const Vec3 hit = std::abs(denom) > 1e-300 ? Vec3(o + (n.dot(p0 - o) / denom) * d) : Vec3(o + 0.5 * d);
  s.position = closestPointOnTriangle(hit, p0, p1, p2, &s.barycentric);
  s.triangle = t;
  s.distance = (s.position - hit).norm();
  return s;
}

std::vector<std::pair<size_t, size_t>> keptRuns(const std::vector<bool>& keep) {
  std::vector<std::pair<size_t, size_t>> runs;
  size_t i = 0;
  while (i < keep.size()) {
    if (!keep[i]) { ++i; continue; }
    size_t j = i;
    while (j < keep.size() && keep[j]) ++j;
    if (j - i >= 2) runs.emplace_back(i, j);
    i = j;
  }
  return runs;
}

}  // namespace hatch
