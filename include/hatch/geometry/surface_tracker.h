#pragma once
// Closest points on the surface for many points that each move a little between
// queries (the SPH particles, collided once per step). Each point keeps the few
// triangles near the place where its list was last built; a query within the
// list's reach of that place is answered from them alone, bit for bit the answer
// of TriangleIndex::closest() (same arithmetic, same tie rule). Farther queries
// rebuild the point's list. Distances in model units.

#include <cstdint>
#include <vector>

#include "hatch/core/big_buffer.h"
#include "hatch/geometry/triangle_index.h"

namespace hatch {

class SurfaceTracker {
 public:
  // `points` slots; `reach` (> 0, model units): how far a point may move from where its
  // list was built before the list is rebuilt (the list then holds every triangle within
  // twice that of the surface, capped at kCapacity nearest). The surface must outlive it.
  SurfaceTracker(const TriangleIndex& surface, double reach, size_t points);

  // surface.closest(p) for point slot i, bit for bit. `hint` as for closest(p, hint).
  // Safe to call concurrently for distinct slots.
  SurfacePoint closest(size_t i, const Vec3& p, int hint = -1);

  size_t size() const { return count_.size(); }
  const TriangleIndex& index() const { return surface_; }
  long rebuilds() const;      // list builds over all slots so far
  long listAnswers() const;   // queries answered from a list (the rest went to the BVH)

  static constexpr int kCapacity = 12;  // triangles per list
  static_assert(kCapacity <= 255, "list lengths are kept in a byte");

 private:
  SurfacePoint rebuild(size_t i, const Vec3& p, int hint);

  const TriangleIndex& surface_;
  double reach_;
  // (huge-page arrays: big_buffer.h)
  detail::BigVector<Vec3> anchor_;      // where slot i's list was built
  detail::BigVector<double> valid2_;    // squared distance from anchor within which the list is exact
  detail::BigVector<int> triangles_;    // kCapacity per slot, nearest first
  detail::BigVector<double> distance_;  // their distances from the anchor
  std::vector<std::uint8_t> count_;   // list length per slot (0: no list)
  std::vector<std::uint8_t> backoff_; // queries to answer with the BVH before trying a list again
  std::vector<std::int32_t> builds_;  // per slot, summed by rebuilds()
  std::vector<std::int32_t> answers_; // per slot, summed by listAnswers()
};

}  // namespace hatch
