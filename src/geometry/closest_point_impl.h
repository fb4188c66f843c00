#pragma once
// Private to hatch_geometry: the closest-point kernel, inline so that the BVH
// traversal and the public closestPointOnTriangle run the very same arithmetic
// (the BVH's answers then agree bit for bit with a brute-force loop).

#include <cmath>

#include <Eigen/Geometry>

#include "hatch/core/types.h"

namespace hatch::detail {

// Closest point to p on segment [a, b]; `t` receives the parameter in [0, 1].
// A zero-length segment returns a with t = 0.
inline Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b, double* t) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  *t = s;
  return a + s * ab;
}

// Degenerate (collinear or repeated-corner) triangle: the nearest of its three edges.
inline Vec3 closestOnDegenerate(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* bary) {
  double t0, t1, t2;
  const Vec3 q0 = closestOnSegment(p, a, b, &t0);
  const Vec3 q1 = closestOnSegment(p, b, c, &t1);
  const Vec3 q2 = closestOnSegment(p, c, a, &t2);
  const double d0 = (p - q0).squaredNorm(), d1 = (p - q1).squaredNorm(), d2 = (p - q2).squaredNorm();
  if (d0 <= d1 && d0 <= d2) {
    *bary = Vec3(1.0 - t0, t0, 0.0);
    return q0;
  }
  if (d1 <= d2) {
    *bary = Vec3(0.0, 1.0 - t1, t1);
    return q1;
  }
  *bary = Vec3(t2, 0.0, 1.0 - t2);
  return q2;
}

// A triangle is treated as degenerate when sin^2 of its angle at a is below this
// (sin < 1e-8): the nearest edge is then within 1e-8 x the edge length of the
// true answer, and Ericson's interior division would lose more than that.
inline constexpr double kDegenerateSin2 = 1e-16;

// Ericson, Real-Time Collision Detection (2005), 5.1.5 "Closest point on triangle to point":
// Voronoi-region tests on the vertices and edges, then the face interior.
inline Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* bary) {
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (!(n2 > kDegenerateSin2 * ab.squaredNorm() * ac.squaredNorm())) return closestOnDegenerate(p, a, b, c, bary);
  // Vertex region A.
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    *bary = Vec3(1.0, 0.0, 0.0);
    return a;
  }
  // Vertex region B.
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    *bary = Vec3(0.0, 1.0, 0.0);
    return b;
  }
  // Edge region AB.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    *bary = Vec3(1.0 - v, v, 0.0);
    return a + v * ab;
  }
  // Vertex region C.
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    *bary = Vec3(0.0, 0.0, 1.0);
    return c;
  }
  // Edge region AC.
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    *bary = Vec3(1.0 - w, 0.0, w);
    return a + w * ac;
  }
  // Edge region BC.
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    *bary = Vec3(0.0, 1.0 - w, w);
    return b + w * (c - b);
  }
  // Face interior. Ericson divides vb, vc by va + vb + vc, which cancels badly for
  // far or thin cases; the equivalent triple products (ap x ac).n / |n|^2 and
  // (ab x ap).n / |n|^2 lose only eps / sin(angle).
  const double v = ap.cross(ac).dot(n) / n2;
  const double w = ab.cross(ap).dot(n) / n2;
  *bary = Vec3(1.0 - v - w, v, w);
  return a + v * ab + w * ac;
}

}  // namespace hatch::detail
