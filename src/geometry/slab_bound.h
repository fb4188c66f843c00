#pragma once
// Private to hatch_geometry: a cheap lower bound of the distance from a point to a
// triangle, used to skip exact closest-point evaluations (closestOnTriangle, ~200
// instructions) that cannot win.
//
// The bound. With n the triangle's unit normal and, for each edge k (from corner u_k to
// the next corner), m_k the unit in-plane normal of the edge pointing away from the
// triangle, the triangle is the part of its plane inside the three edge slabs
// m_k.(x - u_k) <= 0. For p and any point x of the triangle, with p' = p - (n.(p - a)) n
// the projection of p on the plane,
//   |p - x|^2 = (n.(p - a))^2 + |p' - x|^2  and  |p' - x| >= m_k.(p' - x) >= m_k.(p - u_k)
// (m_k is a unit vector in the plane, so m_k.p' = m_k.p, and m_k.(x - u_k) <= 0). Hence
//   L^2 = (n.(p - a))^2 + max(0, max_k m_k.(p - u_k))^2 <= dist(p, T)^2,
// with equality when p projects inside the triangle or beside one edge (only the corner
// regions are underestimated): nearly-coplanar neighbours on a smooth surface, which
// the plane distance alone cannot tell apart, are told apart by their edge slabs.
//
// Rounding. The computed n and m_k differ from the exact unit vectors by ~eps / sin(angle
// at a) (n from (b - a) x (c - a), whose factors are exact to eps relative; m_k = edge x n
// normalised, with no cancellation since the edge is perpendicular to n). Only triangles
// with sin(angle at a) > 1e-4 get a bound (as pruningNormal: direction error < ~1e-12);
// the four dot products then err by < ~1e-12 (|p| + |corners|), a hundredth of the
// callers' pruning slack (1e-10 x (scene scale + |p|)). Thinner triangles get all-zero
// rows: L = 0, which never prunes.
//
// Layout: the four rows (n; m_0, m_1, m_2) as columns x, y, z and offsets w (n.a,
// m_k.u_k), so that the four dot products are two-wide vector operations.

#include <algorithm>
#include <cmath>

#include "hatch/core/types.h"

namespace hatch::detail {

struct SlabBound {
  double x[4] = {0, 0, 0, 0}, y[4] = {0, 0, 0, 0}, z[4] = {0, 0, 0, 0}, w[4] = {0, 0, 0, 0};

  // L^2 for p (see above): 0 for the thin triangles, NaN for a non-finite p.
  double lowerBound2(const Vec3& p) const {
    double v[4];
    for (int j = 0; j < 4; ++j) v[j] = x[j] * p.x() + y[j] * p.y() + z[j] * p.z() - w[j];
    const double s = std::max(std::max(0.0, v[1]), std::max(v[2], v[3]));
    return v[0] * v[0] + s * s;
  }
  // Whether the triangle has a bound (a unit normal row); thin ones have all-zero rows.
  bool bounded() const { return x[0] != 0.0 || y[0] != 0.0 || z[0] != 0.0; }
};

// Minimum sin^2 of the angle at a for a triangle to get a bound (see above).
inline constexpr double kBoundSin2 = 1e-8;

inline SlabBound slabBound(const Vec3& a, const Vec3& b, const Vec3& c) {
  SlabBound s;
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 cross = ab.cross(ac);
  const double n2 = cross.squaredNorm();
  if (!(n2 > kBoundSin2 * ab.squaredNorm() * ac.squaredNorm())) return s;  // thin: never prunes
  const Vec3 n = cross / std::sqrt(n2);
  const Vec3 from[3] = {a, b, c}, edge[3] = {ab, c - b, a - c};
  auto row = [&s](int j, const Vec3& r, const Vec3& at) {
    s.x[j] = r.x();
    s.y[j] = r.y();
    s.z[j] = r.z();
    s.w[j] = r.dot(at);
  };
  row(0, n, a);
  for (int k = 0; k < 3; ++k) row(k + 1, edge[k].cross(n).normalized(), from[k]);  // outward (right-hand winding)
  return s;
}

}  // namespace hatch::detail
