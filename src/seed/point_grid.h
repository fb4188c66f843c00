#pragma once
// Private to hatch_seed: a uniform hash grid over 3D points (model units) for
// fixed-radius neighbour scans, with points ordered along a Morton (Z-) curve of
// their cells so that neighbouring queries touch neighbouring memory.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/geometry/morton.h"

namespace hatch::detail {

inline std::uint64_t mortonKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return hatch::mortonKey(static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy), static_cast<std::uint64_t>(iz));
}

inline std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class PointGrid {
 public:
  // `points` must outlive the grid. `cell` > 0 (model units); it is enlarged if the
  // points' extent would need more than 2^20 cells along an axis.
  PointGrid(const std::vector<Vec3>& points, double cell) : points_(points) {
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (!points.empty()) lo = hi = points[0];
    for (const Vec3& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    cell_ = std::max(cell, (hi - lo).maxCoeff() / double(1 << 20));
    if (!(cell_ > 0.0)) cell_ = 1.0;
    origin_ = lo - Vec3::Constant(cell_);  // one spare cell below, so neighbour coords stay >= 0
    build();
  }

  // Point indices in cell (Morton) order: a good order to process queries in.
  const std::vector<int>& order() const { return order_; }
  double cell() const { return cell_; }
  // Non-empty cells in Morton order: key and the range [cellBegin(c), cellBegin(c+1)) of order().
  int cellCount() const { return static_cast<int>(cellKeys_.size()); }
  std::uint64_t cellKey(int c) const { return cellKeys_[c]; }
  int cellBegin(int c) const { return cellStart_[c]; }

  // Calls f(j) for every point j in the 2 x 2 x 2 cells nearest q: they hold every
  // point within cell / 2 of q.
  template <class F>
  void forEachInOctant(const Vec3& q, F&& f) const {
    std::int64_t base[3];
    for (int a = 0; a < 3; ++a) {
      const double u = (q[a] - origin_[a]) / cell_;
      const double c = std::floor(u);
      base[a] = c < 0.0 ? -2 : (c >= double(kMaxCoord) ? kMaxCoord + 1 : static_cast<std::int64_t>(c));
      if (u - c < 0.5) --base[a];
    }
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const std::int64_t x = base[0] + dx, y = base[1] + dy, z = base[2] + dz;
          if (x < 0 || y < 0 || z < 0 || x >= kMaxCoord || y >= kMaxCoord || z >= kMaxCoord) continue;
          const int c = findCell(mortonKey(x, y, z));
          if (c < 0) continue;
          for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) f(order_[i]);
        }
  }

  // Calls f(j) for every point j in the (2k+1)^3 cells around q's cell (k >= 1 covers
  // every point within k x cell of q). Visits cells, and points within a cell, in a
  // fixed order.
  template <class F>
  void forEachNear(const Vec3& q, int k, F&& f) const {
    const std::int64_t cx = coord(q.x(), 0), cy = coord(q.y(), 1), cz = coord(q.z(), 2);
    for (std::int64_t dz = -k; dz <= k; ++dz)
      for (std::int64_t dy = -k; dy <= k; ++dy)
        for (std::int64_t dx = -k; dx <= k; ++dx) {
          const std::int64_t x = cx + dx, y = cy + dy, z = cz + dz;
          if (x < 0 || y < 0 || z < 0 || x >= kMaxCoord || y >= kMaxCoord || z >= kMaxCoord) continue;
          const int c = findCell(mortonKey(x, y, z));
          if (c < 0) continue;
          for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) f(order_[i]);
        }
  }

 private:
  static constexpr std::int64_t kMaxCoord = 1 << 21;

  std::int64_t coord(double v, int axis) const {
    const double c = std::floor((v - origin_[axis]) / cell_);
    return c < 0.0 ? -2 : (c >= double(kMaxCoord) ? kMaxCoord + 1 : static_cast<std::int64_t>(c));
  }
  std::uint64_t keyOf(const Vec3& p) const { return mortonKey(coord(p.x(), 0), coord(p.y(), 1), coord(p.z(), 2)); }

  void build() {
    const size_t n = points_.size();
    std::vector<std::pair<std::uint64_t, int>> keyed(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < static_cast<long>(n); ++i) keyed[i] = {keyOf(points_[i]), static_cast<int>(i)};
    if (!std::is_sorted(keyed.begin(), keyed.end())) std::sort(keyed.begin(), keyed.end());
    order_.resize(n);
    std::vector<std::uint64_t> keys(n);
    for (size_t i = 0; i < n; ++i) order_[i] = keyed[i].second, keys[i] = keyed[i].first;
    // Cells: runs of equal keys; an open-addressing table from key to cell.
    for (size_t i = 0; i < n; ++i)
      if (i == 0 || keys[i] != keys[i - 1]) {
        cellKeys_.push_back(keys[i]);
        cellStart_.push_back(static_cast<int>(i));
      }
    cellStart_.push_back(static_cast<int>(n));
    size_t cap = 16;
    while (cap < 2 * cellKeys_.size()) cap *= 2;
    mask_ = cap - 1;
    table_.assign(cap, -1);
    for (size_t c = 0; c < cellKeys_.size(); ++c) {
      size_t h = splitMix64(cellKeys_[c]) & mask_;
      while (table_[h] >= 0) h = (h + 1) & mask_;
      table_[h] = static_cast<int>(c);
    }
  }

  int findCell(std::uint64_t key) const {
    for (size_t h = splitMix64(key) & mask_;; h = (h + 1) & mask_) {
      const int c = table_[h];
      if (c < 0) return -1;
      if (cellKeys_[c] == key) return c;
    }
  }

  const std::vector<Vec3>& points_;
  double cell_ = 1.0;
  Vec3 origin_ = Vec3::Zero();
  std::vector<int> order_;
  std::vector<std::uint64_t> cellKeys_;
  std::vector<int> cellStart_;
  std::vector<int> table_;
  size_t mask_ = 0;
};

// Points copied into the Morton order of their cells (`cell` model units):
// points[k] = input[original[k]]. A PointGrid over them then walks memory in order.
struct CellSortedPoints {
  std::vector<Vec3> points;
  std::vector<int> original;
};

inline CellSortedPoints sortIntoCells(const std::vector<Vec3>& input, double cell) {
  CellSortedPoints out;
  const PointGrid grid(input, cell);
  out.original = grid.order();
  out.points.resize(input.size());
  for (size_t k = 0; k < input.size(); ++k) out.points[k] = input[out.original[k]];
  return out;
}

}  // namespace hatch::detail
