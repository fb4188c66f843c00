#pragma once
// Internal to the view module: the smooth contour of Hertzmann & Zorin 2000 ("Illustrating
// smooth surfaces", section 4.1): the zero set of g(p) = n(p) . (p - eye) (orthographic:
// n(p) . forward), with n interpolated linearly inside each triangle from vertex normals,
// so g is linear there and its zero set is one straight segment per triangle whose
// corners change sign.
//
// Vertex normals are taken per smoothing group: the corners of a vertex joined through
// smooth edges share one normal (the angle-weighted mean of their faces' normals). An
// edge is smooth when exactly two triangles meet there, wound consistently (they run
// along it in opposite directions), with normals less than kSplitAngleDeg apart. Across
// a smooth edge both triangles see the same g at its ends, so the contour crosses it at
// one point, shared by the two triangles' segments (the key that chains them). Every
// other edge (boundary, non-manifold, creased, a non-orientable seam) is where the
// interpolation is undefined: a segment ends there, and the outline keeps the mesh-edge
// contour test on it. A lone triangle (a soup) has a constant normal, a constant-sign g
// and no segment.

#include <vector>

#include "edge_map.h"
#include "hatch/core/types.h"
#include "hatch/view/camera.h"

namespace hatch::detail {

constexpr double kSplitAngleDeg = 60.0;  // normals further apart than this are not averaged

// One straight piece of the contour inside triangle `tri`, model coordinates. keyA / keyB:
// the smooth edge it crosses at that end (the same id for the segment on the other side),
// or -1 at an edge where the contour stops.
struct ContourSegment {
  int tri;
  Vec3 a, b;
  int keyA, keyB;
};

// Which edges are smooth, and an orientation of the triangles (flip +1 or -1 times the
// right-hand-rule normal; 0 for triangles the map does not use) under which both
// triangles of every smooth edge agree.
struct SmoothParts {
  std::vector<char> smooth;       // per edge of the map
  std::vector<signed char> flip;  // per triangle
  std::vector<Vec3> normal;       // per triangle: unit right-hand-rule normal (zero if degenerate)
};

// The rule above, winding-free: two triangles whose windings disagree still make a
// smooth edge when one of them can be flipped to agree (soups with flipped faces get the
// same contour as the consistently wound mesh); the flips come from a breadth-first walk
// over such edges, and an edge where the walk disagrees (a non-orientable seam) is not
// smooth. Deterministic.
SmoothParts smoothParts(const TriangleSoup& mesh, const EdgeMap& map);

// What the contour needs of the mesh whatever the view: each triangle corner's edge
// (f[k] -> f[k+1], an index into map.edges, -1 on unusable triangles) and its
// smoothing group's unit normal.
struct ContourNormals {
  std::vector<int> edgeOf;
  std::vector<Vec3> normal;
};
ContourNormals contourNormals(const TriangleSoup& mesh, const EdgeMap& map, const SmoothParts& parts);

// The contour segments of every usable triangle, in triangle order. Deterministic.
std::vector<ContourSegment> smoothContour(const TriangleSoup& mesh, const ContourNormals& normals,
                                          const SmoothParts& parts, const Camera& camera);

// Triangle -> the sorted triangles sharing a vertex with it or with one of those (its two
// rings): the surface that lies in front of a contour near itself at grazing angles.
class TriangleRings {
 public:
  TriangleRings(const TriangleSoup& mesh, const EdgeMap& map);
  std::vector<int> twoRing(int tri) const;

 private:
  const TriangleSoup& mesh_;
  std::vector<int> start_, tris_;  // vertex -> incident usable triangles (CSR)
};

}  // namespace hatch::detail
