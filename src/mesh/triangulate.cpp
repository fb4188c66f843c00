// Polygon triangulation for the loader (contract in scan.h).
// Strictly convex polygons get a fan from their first vertex; others ear clipping in the
// plane of the Newell normal, O(n^2), which is plenty for the polygons mesh files
// hold. Both keep the polygon's winding in every triangle.

#include <cmath>

#include "scan.h"

namespace hatch::detail {
namespace {

// Newell's normal of a (possibly non-planar) polygon; zero if it is degenerate.
Vec3 newellNormal(const std::vector<Vec3>& p, const std::vector<int>& poly) {
  Vec3 n = Vec3::Zero();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = p[poly[i]];
    const Vec3& b = p[poly[(i + 1) % poly.size()]];
    n += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  return n;
}

// 2D coordinates in the plane perpendicular to the dominant axis of `n`,
// oriented so that the polygon is counter-clockwise.
std::vector<Vec2> project(const std::vector<Vec3>& p, const std::vector<int>& poly, const Vec3& n) {
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double flip = n[axis] < 0 ? -1.0 : 1.0;
  std::vector<Vec2> q;
  q.reserve(poly.size());
  for (int i : poly) q.emplace_back(p[i][u], flip * p[i][v]);
  return q;
}

double cross2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Strictly convex: a fan of it has no zero-area triangle. Flat corners (collinear
// neighbours, e.g. a T-junction vertex on an edge) go to ear clipping instead.
bool isStrictlyConvex(const std::vector<Vec2>& q, double flat) {
  for (size_t i = 0; i < q.size(); ++i)
    if (cross2(q[i], q[(i + 1) % q.size()], q[(i + 2) % q.size()]) <= flat) return false;
  return true;
}

// Cross products below this count as zero: 1e-12 of the polygon's squared extent
// (rounding makes flat corners of a rotated polygon slightly convex or reflex).
double flatThreshold(const std::vector<Vec2>& q) {
  Vec2 lo = q[0], hi = q[0];
  for (const Vec2& p : q) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 1e-12 * (hi - lo).squaredNorm();
}

// Inside or on the boundary (a vertex on the ear's diagonal blocks the ear too),
// except at the ear's own corners.
bool blocksEar(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, double flat) {
  if (p == a || p == b || p == c) return false;
  return cross2(a, b, p) >= -flat && cross2(b, c, p) >= -flat && cross2(c, a, p) >= -flat;
}

// Ear clipping over the counter-clockwise polygon `q` (indices into `poly`).
void earClip(const std::vector<Vec2>& q, const std::vector<int>& poly, double flat, std::vector<Tri>& out) {
  std::vector<size_t> ring(q.size());
  for (size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  while (ring.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < ring.size() && !clipped; ++k) {
      const size_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k], c = ring[(k + 1) % ring.size()];
      if (cross2(q[a], q[b], q[c]) <= flat) continue;  // reflex or flat corner
      bool empty = true;
      for (size_t r : ring)
        if (r != a && r != b && r != c && blocksEar(q[r], q[a], q[b], q[c], flat)) { empty = false; break; }
      if (!empty) continue;
      out.push_back({poly[a], poly[b], poly[c]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // self-intersecting: fan what is left
  }
  for (size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({poly[ring[0]], poly[ring[k]], poly[ring[k + 1]]});
}

}  // namespace

bool triangulatePolygon(const std::vector<Vec3>& positions, std::span<const int> polygon, std::vector<Tri>& out) {
  // Drop repeated consecutive indices (cyclically): (a, b, b, c) is the triangle (a, b, c).
  std::vector<int> poly;
  poly.reserve(polygon.size());
  for (int v : polygon)
    if (poly.empty() || poly.back() != v) poly.push_back(v);
  while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  if (poly.size() < 3) return false;
  if (poly.size() == 3) {
    out.push_back({poly[0], poly[1], poly[2]});
    return true;
  }
  const Vec3 n = newellNormal(positions, poly);
  std::vector<Vec2> q;
  if (n.squaredNorm() > 0) q = project(positions, poly, n);
  const double flat = q.empty() ? 0.0 : flatThreshold(q);
  if (q.empty() || isStrictlyConvex(q, flat)) {
    for (size_t k = 1; k + 1 < poly.size(); ++k) out.push_back({poly[0], poly[k], poly[k + 1]});
  } else {
    earClip(q, poly, flat, out);
  }
  return true;
}

}  // namespace hatch::detail
