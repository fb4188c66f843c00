#pragma once
// Private to hatch_seed: a uniform hash grid over 3D points (model units) for
// fixed-radius neighbour scans, with points ordered along a Morton (Z-) curve of
// their cells so that neighbouring queries touch neighbouring memory.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include "hatch/core/types.h"
#include "core/big_buffer.h"
#include "geometry/morton.h"
#include "seed_internal.h"  // kMinParallel

namespace hatch::detail {

inline std::uint64_t mortonKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return hatch::detail::mortonKey(static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy),
                          static_cast<std::uint64_t>(iz));
}

inline std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Sorts (key, index) pairs whose indices are 0, 1, ..., n-1 in order into the order
// std::sort would give (by key, then index): a stable LSD radix sort on the key bits
// in use, 11 bits a pass, over a fixed number of blocks (per-block histograms), so
// the result does not depend on the thread count.
inline void radixSortKeyed(BigVector<std::pair<std::uint64_t, int>>& a) {
  constexpr int kRadix = 11, kBlocks = 16;
  constexpr size_t kBuckets = size_t(1) << kRadix;
  const long n = static_cast<long>(a.size());
  if (n < 2) return;
  std::uint64_t used = 0;
  for (const auto& e : a) used |= e.first;
  const int bits = 64 - std::countl_zero(used);
  BigVector<std::pair<std::uint64_t, int>> tmp(a.size());
  std::vector<size_t> slot(kBlocks * kBuckets);
  auto blockBegin = [n](int b) { return n * b / kBlocks; };
  for (int shift = 0; shift < bits; shift += kRadix) {
    std::fill(slot.begin(), slot.end(), size_t(0));
#pragma omp parallel for schedule(static) if(n >= kMinParallel)
    for (int b = 0; b < kBlocks; ++b)
      for (long i = blockBegin(b); i < blockBegin(b + 1); ++i)
        ++slot[b * kBuckets + ((a[i].first >> shift) & (kBuckets - 1))];
    size_t sum = 0;  // exclusive prefix: digit-major, block-minor (stable)
    for (size_t d = 0; d < kBuckets; ++d)
      for (int b = 0; b < kBlocks; ++b) {
        const size_t c = slot[b * kBuckets + d];
        slot[b * kBuckets + d] = sum;
        sum += c;
      }
#pragma omp parallel for schedule(static) if(n >= kMinParallel)
    for (int b = 0; b < kBlocks; ++b)
      for (long i = blockBegin(b); i < blockBegin(b + 1); ++i)
        tmp[slot[b * kBuckets + ((a[i].first >> shift) & (kBuckets - 1))]++] = a[i];
    a.swap(tmp);
  }
}

class PointGrid {
 public:
  // `points` (a contiguous container of Vec3) must outlive the grid, unmoved. `cell`
  // > 0 (model units); it is enlarged if the points' extent would need more than 2^20
  // cells along an axis.
  template <class Points>
  PointGrid(const Points& points, double cell) : points_(points.data()), n_(points.size()) {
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
  const BigVector<int>& order() const { return order_; }

  // The grid `from` would be over its points copied in from.order() (to `sorted`):
  // the same cells, identity order; what PointGrid(sorted, from.cell()) would build.
  template <class Points>
  PointGrid(const Points& sorted, const PointGrid& from)
      : points_(sorted.data()), n_(sorted.size()), cell_(from.cell_), origin_(from.origin_),
        cellKeys_(from.cellKeys_), cellStart_(from.cellStart_), table_(from.table_), mask_(from.mask_) {
    order_.resize(n_);
    cellOf_.resize(n_);
#pragma omp parallel for schedule(static) if(static_cast<long>(n_) >= kMinParallel)
    for (long k = 0; k < static_cast<long>(n_); ++k)
      order_[k] = static_cast<int>(k), cellOf_[k] = from.cellOf_[from.order_[k]];
  }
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

  // The same visits, in the same order, as forEachInOctant(points[i], f) for one of
  // the grid's own points, from a table of each cell's 27 neighbours (built once,
  // on the first call of buildNeighbours(), which must precede this).
  template <class F>
  void forEachInOctantOf(int i, F&& f) const {
    anyInOctantOf(i, [&](int j) {
      f(j);
      return false;
    });
  }

  // True if pred(j) holds for some point j that forEachInOctantOf(i, ...) visits; stops at
  // the first one (the same visits, in the same order, up to it).
  template <class Pred>
  bool anyInOctantOf(int i, Pred&& pred) const {
    const int c = cellOf_[i];
    int off[3];
    for (int a = 0; a < 3; ++a) {
      const double u = (points_[i][a] - origin_[a]) / cell_;
      off[a] = u - std::floor(u) < 0.5 ? 0 : 1;  // first neighbour index along the axis: -1 or 0, plus 1
    }
    const int* nb = &neighbours_[size_t(27) * c];
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int n = nb[(off[2] + dz) * 9 + (off[1] + dy) * 3 + off[0] + dx];
          if (n < 0) continue;
          for (int k = cellStart_[n]; k < cellStart_[n + 1]; ++k)
            if (pred(order_[k])) return true;
        }
    return false;
  }

  // For every non-empty cell, the indices of the 27 cells around it (-1 if empty),
  // z-major; needed by forEachInOctantOf.
  void buildNeighbours() {
    const long nc = static_cast<long>(cellKeys_.size());
    neighbours_.assign(size_t(27) * nc, -1);
    // The 13 neighbours past the cell in z-major order by lookup (each axis's three spread
    // coordinates once; mortonKey is their OR), the cell itself without one; then each found
    // pair fills the other cell's mirror entry (26 - k), which only that pair writes.
#pragma omp parallel for schedule(static) if(nc >= kMinParallel)
    for (long c = 0; c < nc; ++c) {
      const Eigen::Matrix<std::int64_t, 3, 1> at = cellCoord(c);
      std::uint64_t spread[3][3];
      bool inside[3][3];
      for (int a = 0; a < 3; ++a)
        for (int d = 0; d < 3; ++d) {
          const std::int64_t v = at[a] + d - 1;
          inside[a][d] = v >= 0 && v < kMaxCoord;
          spread[a][d] = inside[a][d] ? spreadBits(static_cast<std::uint64_t>(v)) << a : 0;
        }
      int* nb = &neighbours_[27 * c];
      nb[13] = static_cast<int>(c);
      for (int k = 14; k < 27; ++k) {
        const int dz = k / 9, dy = k / 3 % 3, dx = k % 3;
        if (inside[0][dx] && inside[1][dy] && inside[2][dz])
          nb[k] = findCell(spread[0][dx] | spread[1][dy] | spread[2][dz]);
      }
    }
#pragma omp parallel for schedule(static) if(nc >= kMinParallel)
    for (long c = 0; c < nc; ++c)
      for (int k = 14; k < 27; ++k) {
        const int n = neighbours_[27 * c + k];
        if (n >= 0) neighbours_[size_t(27) * n + 26 - k] = static_cast<int>(c);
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
  // Integer coordinates of cell c (inverse of the Morton key).
  static std::uint64_t compactBits(std::uint64_t x) {  // inverse of spreadBits
    x &= 0x1249249249249249ULL;
    x = (x | x >> 2) & 0x10c30c30c30c30c3ULL;
    x = (x | x >> 4) & 0x100f00f00f00f00fULL;
    x = (x | x >> 8) & 0x1f0000ff0000ffULL;
    x = (x | x >> 16) & 0x1f00000000ffffULL;
    x = (x | x >> 32) & 0x1fffffULL;
    return x;
  }
  Eigen::Matrix<std::int64_t, 3, 1> cellCoord(long c) const {
    const std::uint64_t key = cellKeys_[c];
    return {static_cast<std::int64_t>(compactBits(key)), static_cast<std::int64_t>(compactBits(key >> 1)),
            static_cast<std::int64_t>(compactBits(key >> 2))};
  }
  std::uint64_t keyOf(const Vec3& p) const { return mortonKey(coord(p.x(), 0), coord(p.y(), 1), coord(p.z(), 2)); }

  void build() {
    const size_t n = n_;
    BigVector<std::pair<std::uint64_t, int>> keyed(n);
#pragma omp parallel for schedule(static) if(static_cast<long>(n) >= kMinParallel)
    for (long i = 0; i < static_cast<long>(n); ++i) keyed[i] = {keyOf(points_[i]), static_cast<int>(i)};
    if (!std::is_sorted(keyed.begin(), keyed.end())) radixSortKeyed(keyed);  // = std::sort: indices ascend
    order_.resize(n);
#pragma omp parallel for schedule(static) if(static_cast<long>(n) >= kMinParallel)
    for (long i = 0; i < static_cast<long>(n); ++i) order_[i] = keyed[i].second;
    // Cells: runs of equal keys; an open-addressing table from key to cell.
    cellOf_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      if (i == 0 || keyed[i].first != keyed[i - 1].first) {
        cellKeys_.push_back(keyed[i].first);
        cellStart_.push_back(static_cast<int>(i));
      }
      cellOf_[keyed[i].second] = static_cast<int>(cellKeys_.size()) - 1;
    }
    cellStart_.push_back(static_cast<int>(n));
    size_t cap = 16;
    while (cap < 4 * cellKeys_.size()) cap *= 2;  // load <= 1/4: a miss (most neighbours are empty) is short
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

  const Vec3* points_;
  size_t n_;
  double cell_ = 1.0;
  Vec3 origin_ = Vec3::Zero();
  BigVector<int> order_;
  BigVector<std::uint64_t> cellKeys_;
  BigVector<int> cellStart_;
  BigVector<int> table_;
  size_t mask_ = 0;
  BigVector<int> cellOf_;      // cell of each point (index into points_)
  BigVector<int> neighbours_;  // buildNeighbours(): 27 per cell
};

// Points copied into the Morton order of their cells (`cell` model units):
// points[k] = input[original[k]], and the PointGrid over them (it walks memory in order).
struct CellSortedPoints {
  BigVector<Vec3> points;
  BigVector<int> original;
  std::unique_ptr<PointGrid> grid;  // over `points`
};

template <class Points>
CellSortedPoints sortIntoCells(const Points& input, double cell) {
  CellSortedPoints out;
  const PointGrid grid(input, cell);
  out.original = grid.order();
  out.points.resize(input.size());
#pragma omp parallel for schedule(static) if(static_cast<long>(input.size()) >= kMinParallel)
  for (long k = 0; k < static_cast<long>(input.size()); ++k) out.points[k] = input[out.original[k]];
  out.grid = std::make_unique<PointGrid>(out.points, grid);
  return out;
}

}  // namespace hatch::detail
