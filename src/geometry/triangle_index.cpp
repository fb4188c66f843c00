// TriangleIndex: a bounding-volume hierarchy over triangle boxes (binned SAH
// build, flat depth-first node array) answering exact closest-point queries.
//
// Exactness: every candidate triangle is measured with the same kernel as
// closestPointOnTriangle, and the best is the lexicographic minimum of
// (squared distance, triangle index). A subtree is skipped only when its box is
// farther than the current best plus a rounding slack, so the answer equals a
// brute-force loop over all triangles whatever the traversal order.

#include "hatch/geometry/triangle_index.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "closest_point_impl.h"
#include "triangle_index_access.h"
#include "hatch/core/error.h"

namespace hatch {

namespace {

constexpr int kLeafSize = 4;        // triangles per leaf at most (unless all centroids coincide)
constexpr int kBins = 16;           // SAH bins per split
constexpr int kMaxSahDepth = 48;    // below this depth splits fall back to the object median
constexpr int kStackSize = 128;     // > kMaxSahDepth + log2(INT_MAX)
constexpr double kSlackRel = 1e-10; // rounding slack on pruning, relative to the scene + query scale
// Subtrees above this depth with at least kParallelItems items are built as separate
// tasks and appended in order: the same arrays as a sequential build, for any thread count.
constexpr int kParallelDepth = 4;
constexpr int kParallelItems = 4096;

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  double halfArea() const {
    if (!(hi.x() >= lo.x())) return 0.0;
    const Vec3 d = hi - lo;
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  }
};

// Flat node: inner nodes have count == 0, the left child right after them and the
// right child at `first`; leaves cover tris_[first, first + count).
struct Node {
  double lo[3], hi[3];
  int first = 0;
  int count = 0;
};

// A triangle during the build: its box (its centroid is the box's centre, recomputed
// where needed: the same bits every time, in less memory to stream per level).
struct BuildItem {
  Box box;
  int triangle;
  double centroid(int axis) const { return 0.5 * (box.lo[axis] + box.hi[axis]); }
  Vec3 centroid() const { return 0.5 * (box.lo + box.hi); }
};

// items[begin, end) with the bounds of their boxes and of their centroids.
struct Range {
  int begin = 0, end = 0;
  Box box, cbox;
  int size() const { return end - begin; }
};

// Range [begin, end) of `items`, its bounds measured.
Range measuredRange(const std::vector<BuildItem>& items, int begin, int end) {
  Range r{begin, end, {}, {}};
  for (int i = begin; i < end; ++i) {
    r.box.grow(items[i].box);
    r.cbox.grow(items[i].centroid());
  }
  return r;
}

// A subtree's nodes in depth-first order, inner nodes' children relative to itself. A
// leaf's triangles are its range of the build's items, whose order is the leaf order.
struct Subtree {
  std::vector<Node> nodes;
  // Appends `sub` and returns the index of its root here.
  int append(const Subtree& sub) {
    const int nodeBase = static_cast<int>(nodes.size());
    for (Node node : sub.nodes) {
      if (node.count == 0) node.first += nodeBase;
      nodes.push_back(node);
    }
    return nodeBase;
  }
};

// (b - a) x (c - a), normalised; zero if degenerate.
Vec3 triangleNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

// A ball holding triangle (a, b, c): centred on the centroid, its radius the farthest
// corner's distance rounded up (by far more than the rounding of either distance).
Eigen::Vector4d enclosingBall(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 m = (a + b + c) / 3.0;
  const double r = std::sqrt(std::max({(a - m).squaredNorm(), (b - m).squaredNorm(), (c - m).squaredNorm()}));
  return Eigen::Vector4d(m.x(), m.y(), m.z(), r * (1.0 + 1e-12) + 1e-300);
}

}  // namespace

struct TriangleIndex::Impl {
  std::vector<Vec3> corners;   // 3 per input triangle, input order (during the build only)
  std::vector<Node> nodes;
  std::vector<std::array<Vec3, 3>> leafTris;  // corners in leaf order
  std::vector<int> leafIds;                   // input triangle index in leaf order
  std::vector<Vec3> leafPlane;  // unit normal per leaf triangle, zero where too thin to prune with
  std::vector<Eigen::Vector4d> leafBall;  // per leaf triangle: a ball holding it (centre, radius)
  std::vector<Vec3> leafNormal;  // normal(t) in leaf order (also SurfacePoint::normal)
  double sceneScale = 0.0;                    // max |coordinate| + box diagonal

  // The build's items and a scratch array of the same size (disjoint ranges per subtree).
  struct Build {
    std::vector<BuildItem> items, scratch;
  };
  void build(std::vector<BuildItem>& items);
  int buildNode(Build& b, const Range& range, int depth, Subtree& out) const;
  void splitAt(Build& b, const Range& range, int depth, Range& left, Range& right) const;
  void fillLeaves();
  bool splitSah(Build& b, const Range& range, Range& left, Range& right) const;
  std::vector<int> slotOf;      // per input triangle: its place in leaf order (leafTris, leafPlane)

  template <class Visit>
  void traverse(const Vec3& p, const double& bound, Visit&& visitLeaf) const;
  SurfacePoint query(const Vec3& p, int hint) const;
  void near(const Vec3& p, double radius, size_t limit, std::vector<std::pair<double, int>>& out) const;
  SurfacePoint closestAmong(const Vec3& p, const int* ids, int count, const float* from, double moved,
                            int first) const;
  template <class Query>
  bool measure(Query& c, int t) const;  // c.consider(triangle t) if t is one; whether it was
};

namespace {

double boxDistance2(const Node& n, const Vec3& p) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = n.lo[k] - p[k], above = p[k] - n.hi[k];
    const double d = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
    d2 += d * d;
  }
  return d2;
}

// Unit normal used to prune by plane distance: |n.(p - a)| is a lower bound of the
// distance to the triangle. Its direction error is ~eps / sin(angle at a); only
// triangles with sin(angle) > 1e-4 get one (error < 1e-12 |p - a|, far below the
// pruning slack), thinner ones get zero, which never prunes.
Vec3 pruningNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (!(n2 > 1e-8 * ab.squaredNorm() * ac.squaredNorm())) return Vec3::Zero();
  return n / std::sqrt(n2);
}

}  // namespace

// Binned SAH along the widest centroid axis: partitions the range (stably, through the
// scratch array) into `left` and `right`, their bounds from the bins' (min and max are
// exact, so they equal a pass over the items); false if no bin boundary separates them.
bool TriangleIndex::Impl::splitSah(Build& b, const Range& range, Range& left, Range& right) const {
  const Vec3 ext = range.cbox.hi - range.cbox.lo;
  int axis = 0;
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  if (!(ext[axis] > 0.0)) return false;
  const double lo = range.cbox.lo[axis], scale = kBins / ext[axis];
  auto binOf = [&](const BuildItem& it) {
    return std::min(kBins - 1, static_cast<int>((it.centroid(axis) - lo) * scale));
  };
  std::array<Box, kBins> boxes, cboxes;
  std::array<int, kBins> counts{};
  for (int i = range.begin; i < range.end; ++i) {
    const BuildItem& it = b.items[i];
    const int k = binOf(it);
    boxes[k].grow(it.box);
    cboxes[k].grow(it.centroid());
    ++counts[k];
  }
  // Sweep: cost of splitting after bin k = A_left * N_left + A_right * N_right.
  std::array<double, kBins> leftCost{};
  Box acc;
  int n = 0;
  for (int k = 0; k < kBins - 1; ++k) {
    acc.grow(boxes[k]);
    n += counts[k];
    leftCost[k] = acc.halfArea() * n;
  }
  acc = Box();
  n = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  int bestBin = -1;
  for (int k = kBins - 1; k > 0; --k) {
    acc.grow(boxes[k]);
    n += counts[k];
    const double cost = leftCost[k - 1] + acc.halfArea() * n;
    if (n < range.size() && n > 0 && cost < bestCost) {
      bestCost = cost;
      bestBin = k;
    }
  }
  if (bestBin < 0) return false;
  // Stable partition: the left items move forward in place, the right ones wait in the scratch.
  int w = range.begin, r = range.begin;
  for (int i = range.begin; i < range.end; ++i) {
    const BuildItem& it = b.items[i];
    if (binOf(it) < bestBin)
      b.items[w++] = it;
    else
      b.scratch[r++] = it;
  }
  std::copy(b.scratch.begin() + range.begin, b.scratch.begin() + r, b.items.begin() + w);
  left = Range{range.begin, w, {}, {}};
  right = Range{w, range.end, {}, {}};
  for (int k = 0; k < kBins; ++k) {
    Range& side = k < bestBin ? left : right;
    side.box.grow(boxes[k]);
    side.cbox.grow(cboxes[k]);
  }
  return true;
}

// Builds the range into `out` (appended); returns its root's index in `out`.
int TriangleIndex::Impl::buildNode(Build& b, const Range& range, int depth, Subtree& out) const {
  const int index = static_cast<int>(out.nodes.size());
  out.nodes.emplace_back();
  for (int k = 0; k < 3; ++k) {
    out.nodes[index].lo[k] = range.box.lo[k];
    out.nodes[index].hi[k] = range.box.hi[k];
  }
  const int count = range.size();
  if (count <= kLeafSize) {
    out.nodes[index].first = range.begin;
    out.nodes[index].count = count;
    return index;
  }
  Range left, right;
  splitAt(b, range, depth, left, right);
  int rightRoot;
  if (depth < kParallelDepth && count >= kParallelItems) {
    Subtree leftTree, rightTree;
#pragma omp task default(shared)
    buildNode(b, left, depth + 1, leftTree);
    buildNode(b, right, depth + 1, rightTree);
#pragma omp taskwait
    out.append(leftTree);
    rightRoot = out.append(rightTree);
  } else {
    buildNode(b, left, depth + 1, out);
    rightRoot = buildNode(b, right, depth + 1, out);
  }
  out.nodes[index].first = rightRoot;
  out.nodes[index].count = 0;
  return index;
}

// SAH split, or the object median along the widest centroid axis where SAH finds none
// (index order breaks ties: deterministic).
void TriangleIndex::Impl::splitAt(Build& b, const Range& range, int depth, Range& left, Range& right) const {
  if (depth < kMaxSahDepth && splitSah(b, range, left, right)) return;
  const Vec3 ext = range.cbox.hi - range.cbox.lo;
  int axis = 0;
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const int mid = range.begin + range.size() / 2;
  std::nth_element(b.items.begin() + range.begin, b.items.begin() + mid, b.items.begin() + range.end,
                   [axis](const BuildItem& x, const BuildItem& y) {
                     const double cx = x.centroid(axis), cy = y.centroid(axis);
                     return cx < cy || (cx == cy && x.triangle < y.triangle);
                   });
  left = measuredRange(b.items, range.begin, mid);
  right = measuredRange(b.items, mid, range.end);
}

void TriangleIndex::Impl::build(std::vector<BuildItem>& items) {
  Subtree tree;
  tree.nodes.reserve(2 * items.size() / kLeafSize + 2);
  const int n = static_cast<int>(items.size());
  Build b{std::move(items), {}};
  if (n > 0) {
    b.scratch.resize(n);
    const Range all = measuredRange(b.items, 0, n);
#pragma omp parallel
#pragma omp single
    buildNode(b, all, 0, tree);
  }
  nodes = std::move(tree.nodes);
  leafIds.resize(n);
  for (int i = 0; i < n; ++i) leafIds[i] = b.items[i].triangle;
  fillLeaves();
  corners = std::vector<Vec3>();  // leafTris holds them now
}

// The per-leaf-triangle arrays, each slot on its own.
void TriangleIndex::Impl::fillLeaves() {
  const int n = static_cast<int>(leafIds.size());
  leafTris.resize(n);
  leafPlane.resize(n);
  leafBall.resize(n);
  leafNormal.resize(n);
  slotOf.assign(n, -1);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const int t = leafIds[i];
    const Vec3 &a = corners[3 * t], &b = corners[3 * t + 1], &c = corners[3 * t + 2];
    slotOf[t] = i;
    leafTris[i] = {a, b, c};
    leafPlane[i] = pruningNormal(a, b, c);
    leafBall[i] = enclosingBall(a, b, c);
    leafNormal[i] = triangleNormal(a, b, c);
  }
}

namespace {

// The running answer of a closest-point query: the lexicographic minimum of
// (squared distance, triangle index) over the triangles considered so far.
struct Closest {
  Vec3 p;
  double slack;
  const Vec3* normals;  // per leaf slot
  SurfacePoint best;
  double bestD2 = std::numeric_limits<double>::infinity();
  int bestId = std::numeric_limits<int>::max();
  int bestSlot = -1;
  double bound = std::numeric_limits<double>::infinity();  // (sqrt(bestD2) + slack)^2

  Closest(const Vec3& query, double sceneScale, const Vec3* leafNormals)
      : p(query), slack(kSlackRel * (sceneScale + query.cwiseAbs().maxCoeff())), normals(leafNormals) {}

  // Triangle `id`, corners `tri`, at leaf slot `slot`.
  void consider(const std::array<Vec3, 3>& tri, int id, int slot) {
    Vec3 bary;
    const Vec3 q = detail::closestOnTriangle(p, tri[0], tri[1], tri[2], &bary);
    const double d2 = (p - q).squaredNorm();
    if (d2 < bestD2 || (d2 == bestD2 && id < bestId)) {
      bestD2 = d2;
      bestId = id;
      bestSlot = slot;
      best.position = q;
      best.barycentric = bary;
      const double r = std::sqrt(d2) + slack;
      bound = r * r;
    }
  }
  // |plane.(p - a)| bounds the distance to the triangle from below (zero plane: no bound).
  bool prunedByPlane(const Vec3& plane, const Vec3& a) const {
    const double h = plane.dot(p - a);
    return h * h > bound;
  }
  SurfacePoint answer() const {
    if (bestId == std::numeric_limits<int>::max()) return SurfacePoint();  // non-finite query or no triangle
    SurfacePoint out = best;
    out.triangle = bestId;
    out.normal = normals[bestSlot];
    out.distance = std::sqrt(bestD2);
    return out;
  }
};

}  // namespace

template <class Query>
bool TriangleIndex::Impl::measure(Query& c, int t) const {
  if (t < 0 || static_cast<size_t>(t) >= slotOf.size()) return false;
  c.consider(leafTris[slotOf[t]], t, slotOf[t]);
  return true;
}

template <class Visit>
void TriangleIndex::Impl::traverse(const Vec3& p, const double& bound, Visit&& visitLeaf) const {
  if (nodes.empty()) return;
  std::array<std::pair<int, double>, kStackSize> stack;
  int top = 0;
  stack[top++] = {0, boxDistance2(nodes[0], p)};
  while (top > 0) {
    auto [ni, nd] = stack[--top];
    if (nd > bound) continue;
    while (true) {
      const Node& node = nodes[ni];
      if (node.count > 0) {
        visitLeaf(node);
        break;
      }
      int a = ni + 1, b = node.first;
      double da = boxDistance2(nodes[a], p), db = boxDistance2(nodes[b], p);
      if (db < da) {
        std::swap(a, b);
        std::swap(da, db);
      }
      if (da > bound) break;
      if (db <= bound) stack[top++] = {b, db};
      ni = a;
    }
  }
}

SurfacePoint TriangleIndex::Impl::query(const Vec3& p, int hint) const {
  Closest c(p, sceneScale, leafNormal.data());
  measure(c, hint);
  traverse(p, c.bound, [&](const Node& node) {
    // The hint makes the bound tight: most leaf triangles are pruned by plane distance.
    for (int i = node.first; i < node.first + node.count; ++i) {
      if (leafIds[i] == hint) continue;  // measured first
      if (c.prunedByPlane(leafPlane[i], leafTris[i][0])) continue;
      c.consider(leafTris[i], leafIds[i], i);
    }
  });
  return c.answer();
}

// With `limit` pairs found, the farthest of them (the top of the max-heap `out`) is the
// new radius: a triangle farther than it cannot displace one (ties go to the lower index,
// which the heap's pair order decides).
void TriangleIndex::Impl::near(const Vec3& p, double radius, size_t limit,
                               std::vector<std::pair<double, int>>& out) const {
  out.clear();
  if (limit == 0) return;
  const double r2 = radius * radius;
  const double slack = kSlackRel * (sceneScale + p.cwiseAbs().maxCoeff());
  double reach = radius + slack, bound = reach * reach;
  traverse(p, bound, [&](const Node& node) {
    for (int i = node.first; i < node.first + node.count; ++i) {
      // Pruned when the triangle's ball, or its plane, is farther than the radius.
      const Eigen::Vector4d& ball = leafBall[i];
      const double far = reach + ball[3];
      if ((p - ball.head<3>()).squaredNorm() > far * far) continue;
      const double h = leafPlane[i].dot(p - leafTris[i][0]);
      if (h * h > bound) continue;
      Vec3 bary;
      const double d2 =
          (p - detail::closestOnTriangle(p, leafTris[i][0], leafTris[i][1], leafTris[i][2], &bary)).squaredNorm();
      if (d2 > r2) continue;
      const std::pair<double, int> found(std::sqrt(d2), leafIds[i]);
      if (out.size() < limit) {
        out.push_back(found);
        if (out.size() < limit) continue;
        std::make_heap(out.begin(), out.end());
      } else if (found < out.front()) {
        std::pop_heap(out.begin(), out.end());
        out.back() = found;
        std::push_heap(out.begin(), out.end());
      } else {
        continue;
      }
      reach = out.front().first + slack;
      bound = reach * reach;
    }
  });
  std::sort(out.begin(), out.end());
}

SurfacePoint TriangleIndex::Impl::closestAmong(const Vec3& p, const int* ids, int count, const float* from,
                                               double moved, int first) const {
  Closest c(p, sceneScale, leafNormal.data());
  // from[k] beyond this: no closer triangle follows.
  auto cutAfterBest = [&] { return std::sqrt(c.bestD2) + moved + 2.0 * c.slack; };
  const bool hinted = measure(c, first);
  double cut = hinted ? cutAfterBest() : std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    if (from && from[k] > cut) break;
    const int t = ids[k];
    if (t == first) continue;  // measured first
    const int slot = slotOf[t];  // listed: a valid index
    const std::array<Vec3, 3>& tri = leafTris[slot];
    if ((hinted || k > 0) && c.prunedByPlane(leafPlane[slot], tri[0])) continue;
    const int before = c.bestId;
    c.consider(tri, t, slot);
    if (c.bestId != before) cut = cutAfterBest();
  }
  return c.answer();
}

TriangleIndex::TriangleIndex(const TriangleSoup& soup) : impl_(std::make_unique<Impl>()) {
  const int n = static_cast<int>(soup.triangles.size());
  const int nv = static_cast<int>(soup.positions.size());
  for (int t = 0; t < n; ++t)
    for (int v : soup.triangles[t])
      if (v < 0 || v >= nv)
        throw Error(Error::Kind::Runtime, "", "TriangleIndex: triangle " + std::to_string(t) + " indexes vertex " +
                                                  std::to_string(v) + " out of range");
  impl_->corners.resize(3 * static_cast<size_t>(n));
  std::vector<BuildItem> items(n);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    Box b;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = soup.positions[soup.triangles[t][k]];
      impl_->corners[3 * static_cast<size_t>(t) + k] = p;
      b.grow(p);
    }
    items[t] = {b, t};
  }
  Box all;
  for (const BuildItem& it : items) all.grow(it.box);
  if (n > 0)
    impl_->sceneScale = std::max(all.lo.cwiseAbs().maxCoeff(), all.hi.cwiseAbs().maxCoeff()) + (all.hi - all.lo).norm();
  impl_->build(items);
}

TriangleIndex::~TriangleIndex() = default;
TriangleIndex::TriangleIndex(TriangleIndex&&) noexcept = default;
TriangleIndex& TriangleIndex::operator=(TriangleIndex&&) noexcept = default;

SurfacePoint TriangleIndex::closest(const Vec3& p) const { return impl_->query(p, -1); }
SurfacePoint TriangleIndex::closest(const Vec3& p, int hint) const { return impl_->query(p, hint); }
void TriangleIndex::near(const Vec3& p, double radius, std::vector<std::pair<double, int>>& out,
                         size_t limit) const {
  impl_->near(p, radius, limit, out);
}
SurfacePoint detail::TriangleIndexAccess::closestAmong(const TriangleIndex& index, const Vec3& p, const int* ids,
                                                      int count, const float* from, double moved, int first) {
  return index.impl_->closestAmong(p, ids, count, from, moved, first);
}

std::uint64_t detail::TriangleIndexAccess::layoutHash(const TriangleIndex& index) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto add = [&](const void* data, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i) h = (h ^ static_cast<const unsigned char*>(data)[i]) * 0x100000001b3ull;
  };
  for (const Node& n : index.impl_->nodes) {
    add(n.lo, sizeof n.lo);
    add(n.hi, sizeof n.hi);
    add(&n.first, sizeof n.first);
    add(&n.count, sizeof n.count);
  }
  add(index.impl_->leafIds.data(), index.impl_->leafIds.size() * sizeof(int));
  return h;
}

size_t TriangleIndex::size() const { return impl_->slotOf.size(); }

Vec3 TriangleIndex::normal(int t) const {
  return t >= 0 && static_cast<size_t>(t) < impl_->slotOf.size() ? impl_->leafNormal[impl_->slotOf[t]] : Vec3::Zero();
}

void detail::TriangleIndexAccess::prefetch(const TriangleIndex& index, int t) {
  const TriangleIndex::Impl& m = *index.impl_;
  if (t < 0 || static_cast<size_t>(t) >= m.slotOf.size()) return;
  const int slot = m.slotOf[t];
  const char* tri = reinterpret_cast<const char*>(&m.leafTris[slot]);  // 72 bytes: up to three lines
  __builtin_prefetch(tri);
  __builtin_prefetch(tri + 36);
  __builtin_prefetch(tri + sizeof(m.leafTris[slot]) - 1);
  __builtin_prefetch(&m.leafPlane[slot]);
  __builtin_prefetch(&m.leafNormal[slot]);
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* bary) {
  Vec3 local;
  const Vec3 q = detail::closestOnTriangle(p, a, b, c, &local);
  if (bary) *bary = local;
  return q;
}

}  // namespace hatch
