// Neighbour search: nanoflann kd-tree radius queries in Hilbert-curve order
// (DEPENDENCIES.md, nanoflann: random query order is ~5x slower).
//
// One kd-tree query serves a group of consecutive points (the Hilbert order keeps them
// close): the ball of radius r + (the group's bounding radius) about the group's
// centre holds every neighbour of every member. Its candidates, sorted by index once,
// are narrowed the same way for each sub-group of a few consecutive points, and each
// point then keeps the sub-group's candidates with d2 < r^2, d2 computed as
// nanoflann's L2_Simple metric does (sum of squared coordinate differences, x then y
// then z): the lists are exactly those of one radius query per point.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include <nanoflann.hpp>
#include <omp.h>

#include "geometry/morton.h"
#include "geometry/point_cloud.h"
#include "sph_internal.h"

namespace hatch::detail {

namespace {

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, detail::PointCloud>, detail::PointCloud, 3,
                                                   std::uint32_t>;

#if NANOFLANN_VERSION >= 0x150
using SearchParameters = nanoflann::SearchParameters;
#else
using SearchParameters = nanoflann::SearchParams;
#endif

constexpr long kBlock = 256;           // points per parallel task: fixed, so nothing depends on the thread count
// Measured at 20k-100k points, ~50 neighbours each (bench neighbours/N):
constexpr long kGroupMax = 128;        // points per kd-tree query at most
constexpr double kGroupReach = 2.0;    // a group's bounding box half-diagonal stays under kGroupReach * r
constexpr long kSubgroupMax = 8;       // points sharing one narrowed candidate list at most
constexpr double kSubgroupReach = 0.5; // the same bound for a sub-group
constexpr int kLeafSize = 96;          // kd-tree leaf size (the queries are few and large)
constexpr long kOutSlice = 48;         // arena entries per point for its neighbours (~43 with the default skin)
constexpr long kBlockSlice = 16;       // and for its pair blocks (~11.4; no block overflowed at 20k or 1M)

// Result set keeping only the indices (no distance pairs, no sorting).
struct IndexResultSet {
  double radius2;
  std::vector<std::uint32_t>& out;
  size_t size() const { return out.size(); }
  bool full() const { return true; }
  bool addPoint(double d2, std::uint32_t index) {
    if (d2 < radius2) out.push_back(index);
    return true;
  }
  double worstDist() const { return radius2; }
  void init() { out.clear(); }
};

// Candidates in increasing index order, with their coordinates side by side; the
// arrays only grow (no zero-filling from group to group); the first `size` are in use.
struct Candidates {
  std::vector<std::uint32_t> index;
  std::vector<double> x, y, z, d2;
  size_t size = 0;
  void reserve(size_t m) {
    if (index.size() >= m) return;
    index.resize(m);
    x.resize(m);
    y.resize(m);
    z.resize(m);
    d2.resize(m);
  }
};

// An int array that only grows, uninitialised (written before read, no zero-filling),
// first in a slice of a shared arena (huge pages: one fault for many blocks' outputs),
// then, if that is too small, on the heap; the first `used` entries are in use.
struct Growing {
  int* data = nullptr;
  std::unique_ptr<int[]> heap;
  size_t used = 0, capacity = 0;
  void reset(int* slice, size_t size) {  // start over in the arena's slice
    if (!heap || heap.get() != data) { data = slice; capacity = size; }
    used = 0;
  }
  int* room(size_t m) {  // room for m more entries at data[used]
    if (used + m > capacity) {
      capacity = std::max(2 * capacity, used + m);
      std::unique_ptr<int[]> grown(new int[capacity]);
      std::copy_n(data, used, grown.get());
      heap = std::move(grown);
      data = heap.get();
    }
    return data + used;
  }
};

// Per-thread scratch: the kd-tree query's answer, the group's candidates, and those of
// the sub-group in hand.
struct Scratch {
  std::vector<std::uint32_t> found;
  Candidates group, sub;
};

// Per-block output (the neighbours of the block's points and their pair blocks,
// concatenated), with the scratch of the thread working on it.
struct BlockWork {
  Growing out, blocks;
  Scratch* scratch = nullptr;
};

// The end of the group starting at `begin`: consecutive points while the group's
// bounding box half-diagonal stays under `reach`, at most `most`, within [begin, end).
long groupEnd(const std::vector<Vec3>& p, long begin, long end, long most, double reach) {
  Vec3 lo = p[begin], hi = p[begin];
  long k = begin + 1;
  for (; k < end && k - begin < most; ++k) {
    const Vec3 l = lo.cwiseMin(p[k]), h = hi.cwiseMax(p[k]);
    if (!(0.25 * (h - l).squaredNorm() <= reach * reach)) break;
    lo = l;
    hi = h;
  }
  return k;
}

// The centre of p[begin, end)'s bounding box and r + the group's bounding radius
// about it, with a margin for rounding: the ball holds every neighbour of every member.
double groupBall(const std::vector<Vec3>& p, long begin, long end, double r, Vec3& centre) {
  Vec3 lo = p[begin], hi = p[begin];
  for (long k = begin + 1; k < end; ++k) { lo = lo.cwiseMin(p[k]); hi = hi.cwiseMax(p[k]); }
  centre = 0.5 * (lo + hi);
  double bound2 = 0.0;
  for (long k = begin; k < end; ++k) bound2 = std::max(bound2, (p[k] - centre).squaredNorm());
  return (r + std::sqrt(bound2)) * (1.0 + 1e-9) + 1e-300;
}

// c holds the points `index[0, m)` of p (with their coordinates).
void fillCandidates(const std::vector<Vec3>& p, const std::uint32_t* index, size_t m, Candidates& c) {
  c.reserve(m);
  c.size = m;
  for (size_t k = 0; k < m; ++k) {
    const Vec3& q = p[index[k]];
    c.index[k] = index[k];
    c.x[k] = q.x();
    c.y[k] = q.y();
    c.z[k] = q.z();
  }
}

// All points within r of some member of p[begin, end): one nanoflann ball query, sorted.
void queryGroup(const KdTree& tree, const std::vector<Vec3>& p, long begin, long end, double r, Scratch& w) {
  Vec3 centre;
  const double reach = groupBall(p, begin, end, r, centre);
  IndexResultSet result{reach * reach, w.found};  // nanoflann: the radius is squared
  result.init();
  tree.findNeighbors(result, centre.data(), SearchParameters(32, 0.0f, false));
  std::sort(w.found.begin(), w.found.end());
  fillCandidates(p, w.found.data(), w.found.size(), w.group);
}

// The candidates [from, to) with d2 < r2, in order: their indices to dst (room for
// to - from), returns how many. d2 is nanoflann's L2_Simple distance to q (x, then y,
// then z: the same bits as its queries; the build does not contract to FMA).
template <class Out>
long selectWithin(Candidates& c, size_t from, size_t to, const Vec3& q, double r2, Out* dst) {
  const double qx = q.x(), qy = q.y(), qz = q.z();
  const double *__restrict x = c.x.data(), *__restrict y = c.y.data(), *__restrict z = c.z.data();
  const std::uint32_t* __restrict index = c.index.data();
  double* __restrict d2 = c.d2.data();
  for (size_t k = from; k < to; ++k) {  // vectorised
    const double dx = qx - x[k], dy = qy - y[k], dz = qz - z[k];
    d2[k] = dx * dx + dy * dy + dz * dz;
  }
  long count = 0;
  for (size_t k = from; k < to; ++k) {  // branch-free compaction
    dst[count] = static_cast<Out>(index[k]);
    count += d2[k] < r2;
  }
  return count;
}

// The group's candidates within the ball of the sub-group p[begin, end), into w.sub.
void narrowToSubgroup(const std::vector<Vec3>& p, long begin, long end, double r, Scratch& w) {
  Vec3 centre;
  const double reach = groupBall(p, begin, end, r, centre);
  w.found.resize(w.group.size);
  const long m = selectWithin(w.group, 0, w.group.size, centre, reach * reach, w.found.data());
  fillCandidates(p, w.found.data(), m, w.sub);
}

// The neighbours of point i among w.sub (itself skipped), appended to w.out; how many.
long appendNeighbours(const Vec3& pi, long i, double r2, BlockWork& w) {
  Candidates& c = w.scratch->sub;
  const std::uint32_t self = static_cast<std::uint32_t>(i);
  const size_t at = std::lower_bound(c.index.begin(), c.index.begin() + c.size, self) - c.index.begin();
  const size_t after = at + (at < c.size && c.index[at] == self);
  int* dst = w.out.room(c.size);
  const long before = selectWithin(c, 0, at, pi, r2, dst);
  const long count = before + selectWithin(c, after, c.size, pi, r2, dst + before);
  w.out.used += count;
  return count;
}

// The distinct pair blocks slotOf[j] / kPairBlock (slotOf empty: j / kPairBlock) of the
// last `count` neighbours appended to w.out (ascending, since slotOf ascends), appended
// to w.blocks; how many.
long appendBlocks(const std::vector<int>& slotOf, long count, BlockWork& w) {
  const int* nb = w.out.data + w.out.used - count;
  int* dst = w.blocks.room(count);
  long c = 0;
  for (long k = 0, last = -1; k < count; ++k) {
    const long b = (slotOf.empty() ? nb[k] : slotOf[nb[k]]) / kPairBlock;
    dst[c] = static_cast<int>(b);
    c += b != last;
    last = b;
  }
  w.blocks.used += c;
  return c;
}

// The neighbours of the points of block b: a kd-tree query per group, the group's
// candidates narrowed per sub-group, then the exact test per point; counts into
// offset[i + 1] and blockOffset[i + 1].
void searchBlock(const KdTree& tree, const std::vector<Vec3>& p, long b, double radius, const std::vector<int>& slotOf,
                 NeighbourList& list, BlockWork& w) {
  const long n = static_cast<long>(p.size());
  const long begin = b * kBlock, end = std::min(n, begin + kBlock);
  const double r = std::abs(radius), r2 = radius * radius;
  for (long g = begin; g < end;) {
    const long ge = groupEnd(p, g, end, kGroupMax, kGroupReach * r);
    queryGroup(tree, p, g, ge, r, *w.scratch);
    for (long s = g; s < ge;) {
      const long se = groupEnd(p, s, ge, kSubgroupMax, kSubgroupReach * r);
      narrowToSubgroup(p, s, se, r, *w.scratch);
      for (long i = s; i < se; ++i) {
        const long count = appendNeighbours(p[i], i, r2, w);
        list.offset[i + 1] = count;
        list.blockOffset[i + 1] = appendBlocks(slotOf, count, w);
      }
      s = se;
    }
    g = ge;
  }
}

// The counts in offset[1..n] into offsets (prefix sums).
void sumCounts(detail::BigVector<long>& offset) {
  for (size_t i = 1; i < offset.size(); ++i) offset[i] += offset[i - 1];
}

// Offsets from the counts (sumCounts), and the blocks' lists, in order, into `out`
// (resized, its storage reused).
void concatenate(const std::vector<BlockWork>& work, Growing BlockWork::*part, detail::BigVector<long>& offset,
                 detail::BigVector<int>& out) {
  const long n = static_cast<long>(offset.size()) - 1;
  sumCounts(offset);
  if (static_cast<long>(out.capacity()) < offset[n]) out.reserve(offset[n] + offset[n] / 8);  // room to grow
  out.resize(offset[n]);
  std::vector<long> at(work.size() + 1, 0);
  for (size_t b = 0; b < work.size(); ++b) at[b + 1] = at[b] + static_cast<long>((work[b].*part).used);
#pragma omp parallel for schedule(static)
  for (long b = 0; b < static_cast<long>(work.size()); ++b)
    std::copy_n((work[b].*part).data, (work[b].*part).used, out.data() + at[b]);
}

}  // namespace

std::vector<int> hilbertOrder(const std::vector<Vec3>& points) {
  const long n = static_cast<long>(points.size());
  std::vector<int> order(n);
  if (n == 0) return order;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::pair<std::uint64_t, int>> keyed(n);  // (key, index): distinct, so any sort is stable
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3 u = (points[i] - lo) / extent * 2097151.0;
    keyed[i] = {detail::hilbertKey(static_cast<std::uint64_t>(u.x()), static_cast<std::uint64_t>(u.y()),
                           static_cast<std::uint64_t>(u.z())),
                static_cast<int>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (long k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

std::vector<int> pairSlots(const std::vector<Vec3>& points, double span) {
  const long n = static_cast<long>(points.size());
  std::vector<int> slotOf(n);
  long slot = 0, blockStart = 0;  // next slot; first slot of the current block
  Vec3 origin = Vec3::Zero();
  for (long i = 0; i < n; ++i) {
    const bool full = slot - blockStart == kPairBlock;
    if (full || (slot > blockStart && (points[i] - origin).cwiseAbs().maxCoeff() > span)) {
      slot = blockStart + kPairBlock;  // pad the rest of the block
      blockStart = slot;
    }
    if (slot == blockStart) origin = points[i];
    slotOf[i] = static_cast<int>(slot++);
  }
  return slotOf;
}

struct NeighbourWorkspace::Blocks {
  std::vector<BlockWork> work;
  std::vector<Scratch> scratch;              // one per thread
  detail::BigVector<int> outArena, blockArena;  // kOutSlice, kBlockSlice entries per point
};
NeighbourWorkspace::NeighbourWorkspace() : blocks_(std::make_unique<Blocks>()) {}
NeighbourWorkspace::~NeighbourWorkspace() = default;

void findNeighbours(const std::vector<Vec3>& points, double radius, const std::vector<int>& slotOf,
                    NeighbourList& list, NeighbourWorkspace& workspace, bool withIndex) {
  const long n = static_cast<long>(points.size());
  list.radius = radius;
  list.offset.resize(n + 1);  // counts written by searchBlock
  list.blockOffset.resize(n + 1);
  list.offset[0] = list.blockOffset[0] = 0;
  list.index.clear();
  list.block.clear();
  if (n == 0) return;
  detail::PointCloud cloud{points};
  const KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));  // builds in the constructor

  // Query block by block; each block owns its workspace and output (kept from call to call).
  const long blocks = (n + kBlock - 1) / kBlock;
  NeighbourWorkspace::Blocks& ws = *workspace.blocks_;
  ws.work.resize(blocks);
  ws.scratch.resize(omp_get_max_threads());
  ws.outArena.resize(blocks * kBlock * kOutSlice);
  ws.blockArena.resize(blocks * kBlock * kBlockSlice);
  std::vector<BlockWork>& work = ws.work;
#pragma omp parallel for schedule(dynamic, 1)
  for (long b = 0; b < blocks; ++b) {
    BlockWork& w = work[b];
    w.scratch = &ws.scratch[omp_get_thread_num()];
    w.out.reset(ws.outArena.data() + b * kBlock * kOutSlice, kBlock * kOutSlice);
    w.blocks.reset(ws.blockArena.data() + b * kBlock * kBlockSlice, kBlock * kBlockSlice);
    searchBlock(tree, points, b, radius, slotOf, list, w);
  }
  if (withIndex)
    concatenate(work, &BlockWork::out, list.offset, list.index);
  else
    sumCounts(list.offset);
  concatenate(work, &BlockWork::blocks, list.blockOffset, list.block);
}

NeighbourList findNeighbours(const std::vector<Vec3>& points, double radius, const std::vector<int>& slotOf) {
  NeighbourList list;
  NeighbourWorkspace workspace;
  findNeighbours(points, radius, slotOf, list, workspace, true);
  return list;
}

}  // namespace hatch::detail
