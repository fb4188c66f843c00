#pragma once
// Exact closest-point queries against the triangles of a soup (a BVH over the
// triangles). Correct for soups, non-manifold input and points near sharp edges.
// All positions and distances are in model coordinates / model units.

#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "hatch/core/types.h"

namespace hatch {

namespace detail {
struct TriangleIndexAccess;
}  // namespace detail

struct SurfacePoint {
  Vec3 position = Vec3::Zero();  // closest point on the surface, model coordinates
  int triangle = -1;             // index into soup.triangles
  Vec3 barycentric = Vec3::Zero();
  double distance = 0.0;         // |query - position|
  Vec3 normal = Vec3::Zero();    // in TriangleIndex's answers: normal(triangle), stored beside its corners
};

// Closest point to p on triangle (a, b, c): Ericson, Real-Time Collision Detection 5.1.5.
// Returns the point; `bary` receives its barycentric coordinates (weights of a, b, c,
// each in [0, 1], summing to 1). Degenerate triangles (repeated corners, collinear, or
// an angle with sin < 1e-8) are handled as their nearest edge, so the answer is
// always finite; a triangle with all corners equal returns a.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* bary = nullptr);

class TriangleIndex {
 public:
  // Keeps a copy of the triangle corners. Degenerate triangles are allowed (closest
  // point still exact). Empty soups give an index whose queries return triangle -1.
  // Throws Error(Runtime) if a triangle indexes a vertex out of range.
  explicit TriangleIndex(const TriangleSoup& soup);
  ~TriangleIndex();
  TriangleIndex(TriangleIndex&&) noexcept;
  TriangleIndex& operator=(TriangleIndex&&) noexcept;

  // Exact closest point over all triangles. Ties are broken by the lowest triangle
  // index so the answer does not depend on traversal order. Thread-safe (const).
  // A NaN p returns triangle -1 (an infinite one: some triangle, at infinite distance).
  SurfacePoint closest(const Vec3& p) const;
  // The same answer as closest(p), bit for bit, usually faster when `hint` (any
  // triangle index, e.g. last step's) is near the answer. hint < 0 or out of range is ignored.
  SurfacePoint closest(const Vec3& p, int hint) const;
  // Every triangle at distance <= radius from p (measured as closest() measures it):
  // (distance, triangle) pairs in increasing order, replacing `out`'s contents. With a
  // `limit`, only the first `limit` of those pairs (the nearest, ties by lower index),
  // found without measuring the farther triangles.
  void near(const Vec3& p, double radius, std::vector<std::pair<double, int>>& out,
            size_t limit = std::numeric_limits<size_t>::max()) const;
  // Unit right-hand-rule normal of triangle t ((b-a) x (c-a), normalised; zero if degenerate
  // or t out of range).
  Vec3 normal(int t) const;
  size_t size() const;  // number of triangles (degenerate ones included)

 private:
  friend struct detail::TriangleIndexAccess;  // the solver's queries: src/geometry/triangle_index_access.h
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hatch
