#pragma once
// Internal to the library: the TriangleIndex queries that serve only the solver's
// per-particle triangle lists (SurfaceTracker, the SPH collision pass).

#include <cmath>
#include <cstdint>

#include "hatch/geometry/triangle_index.h"

namespace hatch::detail {

struct TriangleIndexAccess {
  static SurfacePoint closestAmong(const TriangleIndex& index, const Vec3& p, const int* ids, int count,
                                   const float* from, double moved, int first);
  static void prefetch(const TriangleIndex& index, int t);
  // FNV-1a 64 of the hierarchy's layout (node boxes, links, leaf order): for tests.
  static std::uint64_t layoutHash(const TriangleIndex& index);
};

// index.closest(p) over the listed triangles, and `first` when given (>= 0; measured first,
// else ids[0]; the others pruned by plane distance): bit for bit closest(p) whenever they
// hold its triangle. Nothing to measure returns triangle -1. With `from` (ascending),
// from[k] - moved bounds the distance from p to ids[k] from below (from[k]: its distance
// from a point q, moved >= |p - q|, or less: floatBelow), and the list is cut where that
// exceeds the best distance (plus a rounding slack).
inline SurfacePoint closestAmong(const TriangleIndex& index, const Vec3& p, const int* ids, int count,
                                 const float* from = nullptr, double moved = 0.0, int first = -1) {
  return TriangleIndexAccess::closestAmong(index, p, ids, count, from, moved, first);
}

// The largest float not above d (d >= 0): a list's distances kept in half the memory, still
// lower bounds (closestAmong's `from`).
inline float floatBelow(double d) {
  const float f = static_cast<float>(d);
  return static_cast<double>(f) > d ? std::nextafter(f, 0.0f) : f;
}

// Starts loading what measuring triangle t reads (a hint for the cache; t may be anything).
inline void prefetchTriangle(const TriangleIndex& index, int t) { TriangleIndexAccess::prefetch(index, t); }

}  // namespace hatch::detail
