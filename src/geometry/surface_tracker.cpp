// SurfaceTracker: per-point candidate triangle lists for repeated closest-point queries.
//
// Exactness: a list built at anchor a, where the surface is at distance d0, holds every
// triangle within r >= d0 of a (r >= d0 + 2 reach, or less when capped). For a query p
// with |p - a| <= delta = (r - d0) / 2, the closest triangle T* of p satisfies
// dist(a, T*) <= dist(p, T*) + delta <= dist(p, T_a) + delta <= d0 + 2 delta = r,
// where T_a is a's closest triangle, so T* is in the list; the lexicographic minimum of
// (squared distance, index) over the list is then the BVH's answer. A rounding slack,
// relative to the coordinates' magnitude, is taken off delta.

#include "hatch/geometry/surface_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/big_buffer.h"
#include "hatch/core/error.h"
#include "triangle_index_access.h"

namespace hatch {

namespace {

constexpr double kSlackRel = 1e-9;    // rounding slack relative to |coordinates| + r
constexpr double kMinUsefulReach = 0.1;  // a capped list reaching less than this x reach is not kept
constexpr std::uint8_t kBackoff = 8;  // BVH queries before a point with no useful list tries again

}  // namespace

// The per-slot lists, in huge-page arrays (big_buffer.h).
struct SurfaceTracker::Impl {
  Impl(const TriangleIndex& surface, double reach, size_t points);
  SurfacePoint closest(size_t i, const Vec3& p, int hint);
  SurfacePoint rebuild(size_t i, const Vec3& p, int hint);

  const TriangleIndex& surface_;
  double reach_;
  detail::BigVector<Vec3> anchor_;      // where slot i's list was built
  detail::BigVector<double> valid2_;    // squared distance from anchor within which the list is exact
  detail::BigVector<int> triangles_;    // kCapacity per slot, nearest first
  detail::BigVector<float> distance_;   // their distances from the anchor, rounded down (floatBelow)
  std::vector<std::uint8_t> count_;   // list length per slot (0: no list)
  std::vector<std::uint8_t> backoff_; // queries to answer with the BVH before trying a list again
  std::vector<std::int32_t> builds_;  // per slot, summed by rebuilds()
  std::vector<std::int32_t> answers_; // per slot, summed by listAnswers()
};

SurfaceTracker::SurfaceTracker(const TriangleIndex& surface, double reach, size_t points)
    : impl_(std::make_unique<Impl>(surface, reach, points)) {}
SurfaceTracker::~SurfaceTracker() = default;
SurfaceTracker::SurfaceTracker(SurfaceTracker&&) noexcept = default;
SurfaceTracker& SurfaceTracker::operator=(SurfaceTracker&&) noexcept = default;

SurfacePoint SurfaceTracker::closest(size_t i, const Vec3& p, int hint) { return impl_->closest(i, p, hint); }
size_t SurfaceTracker::size() const { return impl_->count_.size(); }
const TriangleIndex& SurfaceTracker::index() const { return impl_->surface_; }

SurfaceTracker::Impl::Impl(const TriangleIndex& surface, double reach, size_t points)
    : surface_(surface),
      reach_(reach),
      anchor_(points, Vec3::Zero()),
      valid2_(points, -1.0),
      triangles_(points * kCapacity, -1),
      distance_(points * kCapacity, 0.0f),
      count_(points, 0),
      backoff_(points, 0),
      builds_(points, 0),
      answers_(points, 0) {
  if (!(reach > 0.0) || !std::isfinite(reach))
    throw Error(Error::Kind::Usage, "", "SurfaceTracker: reach must be positive");
}

SurfacePoint SurfaceTracker::Impl::closest(size_t i, const Vec3& p, int hint) {
  const int* list = triangles_.data() + i * kCapacity;
  if (count_[i] > 0) {
    const double moved2 = (p - anchor_[i]).squaredNorm();
    if (moved2 <= valid2_[i]) {
      // dist(p, T) >= dist(anchor, T) - |p - anchor|: far list entries need no measuring.
      const double moved = std::sqrt(moved2) + kSlackRel * (p.cwiseAbs().maxCoeff() + reach_);
      answers_[i] += 1;
      // Last time's triangle first: usually the answer, so the rest is cut or pruned at once.
      return detail::closestAmong(surface_, p, list, count_[i], distance_.data() + i * kCapacity, moved, hint);
    }
    hint = list[0];  // last time's nearest triangle
  }
  if (backoff_[i] > 0 || hint < 0 || static_cast<size_t>(hint) >= surface_.size()) {
    if (backoff_[i] > 0) --backoff_[i];
    count_[i] = 0;
    return surface_.closest(p, hint);
  }
  return rebuild(i, p, hint);
}

// A new list at p: the triangles within d_hint + 2 reach, where d_hint (the hint
// triangle's distance) bounds the surface's distance d0 from above, so the list holds
// every triangle within d0 + 2 reach, the closest one first.
SurfacePoint SurfaceTracker::Impl::rebuild(size_t i, const Vec3& p, int hint) {
  thread_local std::vector<std::pair<double, int>> found;
  double bound = detail::closestAmong(surface_, p, &hint, 1).distance;  // >= the surface's distance d0
  if (bound > 2.0 * reach_) bound = surface_.closest(p, hint).distance;  // a far hint: ask the BVH for d0
  double r = bound + 2.0 * reach_;
  surface_.near(p, r, found, kCapacity + 1);  // one more than a list holds, to cut at a change of distance
  size_t k = found.size();
  if (k > static_cast<size_t>(kCapacity)) {
    // Keep the nearest ones, cut between two different distances: the list is then
    // exactly the triangles within r = the last kept distance (any triangle nearer
    // than found[kCapacity] is among the found).
    k = kCapacity;
    while (k > 0 && !(found[k - 1].first < found[k].first)) --k;
    r = k > 0 ? found[k - 1].first : 0.0;
  }
  builds_[i] += 1;
  int* list = triangles_.data() + i * kCapacity;
  for (size_t m = 0; m < k; ++m) {
    list[m] = found[m].second;
    distance_[i * kCapacity + m] = detail::floatBelow(found[m].first);
  }
  if (k == 0) {  // a non-finite point, or more than kCapacity triangles tied at the nearest distance
    count_[i] = 0;
    backoff_[i] = kBackoff;  // the BVH for a while
    return surface_.closest(p, hint);
  }
  const double delta = 0.5 * (r - found[0].first) - kSlackRel * (p.cwiseAbs().maxCoeff() + r);
  if (delta >= kMinUsefulReach * reach_) {
    count_[i] = static_cast<std::uint8_t>(k);
    anchor_[i] = p;
    valid2_[i] = delta * delta;
  } else {
    count_[i] = 0;  // too many triangles close by: the BVH is cheaper here for a while
    backoff_[i] = kBackoff;
  }
  // near() measured them all: the answer is among those at the least distance (only a
  // tie of distances, not of squared distances, leaves more than one to measure again).
  int ties = 1;
  while (static_cast<size_t>(ties) < k && found[ties].first == found[0].first) ++ties;
  return detail::closestAmong(surface_, p, list, ties);
}

long SurfaceTracker::rebuilds() const { return std::accumulate(impl_->builds_.begin(), impl_->builds_.end(), 0L); }
long SurfaceTracker::listAnswers() const {
  return std::accumulate(impl_->answers_.begin(), impl_->answers_.end(), 0L);
}

}  // namespace hatch
