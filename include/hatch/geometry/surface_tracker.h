#pragma once
// Closest points on the surface for many points that each move a little between
// queries (the SPH particles, collided once per step). Each point keeps the few
// triangles near the place where its list was last built; a query within the
// list's reach of that place is answered from them alone, bit for bit the answer
// of TriangleIndex::closest() (same arithmetic, same tie rule). Farther queries
// rebuild the point's list. Distances in model units.

#include <cstddef>
#include <memory>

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

  ~SurfaceTracker();
  SurfaceTracker(SurfaceTracker&&) noexcept;
  SurfaceTracker& operator=(SurfaceTracker&&) noexcept;

  size_t size() const;        // point slots
  const TriangleIndex& index() const;
  long rebuilds() const;      // list builds over all slots so far
  long listAnswers() const;   // queries answered from a list (the rest went to the BVH)

  static constexpr int kCapacity = 12;  // triangles per list
  static_assert(kCapacity <= 255, "list lengths are kept in a byte");

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hatch
