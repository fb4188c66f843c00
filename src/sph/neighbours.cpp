// Neighbour search: nanoflann kd-tree radius queries in Morton (Z-)order
// (DEPENDENCIES.md, nanoflann: random query order is ~5x slower).

#include <algorithm>
#include <cstdint>
#include <numeric>

#include <nanoflann.hpp>

#include "hatch/geometry/morton.h"
#include "hatch/geometry/point_cloud.h"
#include "sph_internal.h"

namespace hatch {

namespace {


using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3,
                                                   std::uint32_t>;

#if NANOFLANN_VERSION >= 0x150
using SearchParameters = nanoflann::SearchParameters;
#else
using SearchParameters = nanoflann::SearchParams;
#endif

// Result set keeping only the indices (no distance pairs, no sorting).
struct IndexResultSet {
  double radius2;
  std::vector<int>& out;
  size_t size() const { return out.size(); }
  bool full() const { return true; }
  bool addPoint(double d2, std::uint32_t index) {
    if (d2 < radius2) out.push_back(static_cast<int>(index));
    return true;
  }
  double worstDist() const { return radius2; }
  void init() { out.clear(); }
};

constexpr long kBlock = 1024;  // query block: fixed, so the assembly does not depend on threads

}  // namespace

std::vector<int> mortonOrder(const std::vector<Vec3>& points) {
  const long n = static_cast<long>(points.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n == 0) return order;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::uint64_t> code(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3 u = (points[i] - lo) / extent * 2097151.0;
    code[i] = mortonKey(static_cast<std::uint64_t>(u.x()), static_cast<std::uint64_t>(u.y()),
                        static_cast<std::uint64_t>(u.z()));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

NeighbourList findNeighbours(const std::vector<Vec3>& points, double radius) {
  const long n = static_cast<long>(points.size());
  NeighbourList list;
  list.radius = radius;
  list.offset.assign(n + 1, 0);
  if (n == 0) return list;
  PointCloud cloud{points};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));  // builds in the constructor
  const SearchParameters params(32, 0.0f, false);

  // Query block by block; each block owns its buffer.
  const long blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<int>> blockIndex(blocks);
#pragma omp parallel for schedule(dynamic, 4)
  for (long b = 0; b < blocks; ++b) {
    std::vector<int> found;
    std::vector<int>& out = blockIndex[b];
    for (long i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      IndexResultSet result{radius * radius, found};  // nanoflann: the radius is squared
      result.init();
      tree.findNeighbors(result, points[i].data(), params);
      std::sort(found.begin(), found.end());
      long count = 0;
      for (int j : found)
        if (j != i) { out.push_back(j); ++count; }
      list.offset[i + 1] = count;
    }
  }

  // Assemble the compressed lists (prefix sum, then copy block by block).
  for (long i = 0; i < n; ++i) list.offset[i + 1] += list.offset[i];
  list.index.resize(list.offset[n]);
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b)
    std::copy(blockIndex[b].begin(), blockIndex[b].end(), list.index.begin() + list.offset[b * kBlock]);
  return list;
}

}  // namespace hatch
