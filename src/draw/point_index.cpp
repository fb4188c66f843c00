#include "point_index.h"

#include <algorithm>

namespace hatch::detail {

namespace {
constexpr int kLeafSize = 8;
}

PointIndex::PointIndex(const std::vector<Vec2>& points)
    : points_(points), slotOf_(points.size(), -1), leafOf_(points.size(), -1) {
  entries_.reserve(points_.size());
  Cell all{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
           {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  for (size_t i = 0; i < points_.size(); ++i) {
    entries_.push_back({points_[i], static_cast<int>(i), 1});
    for (int a = 0; a < 2; ++a) {
      all.lo[a] = std::min(all.lo[a], points_[i][a]);
      all.hi[a] = std::max(all.hi[a], points_[i][a]);
    }
  }
  if (!points_.empty()) {
    nodes_.reserve(4 * points_.size() / kLeafSize + 4);
    build(0, static_cast<int>(points_.size()), -1, all);
    for (size_t i = 0; i < entries_.size(); ++i) slotOf_[static_cast<size_t>(entries_[i].id)] = static_cast<int>(i);
    live_.resize(nodes_.size());
    for (size_t n = 0; n < nodes_.size(); ++n) live_[n] = nodes_[n].end - nodes_[n].begin;
  }
}

// `cell` bounds the range (not tightly); it only chooses the split axis. Tight boxes
// are computed at the leaves and merged upwards, so each level costs one nth_element.
int PointIndex::build(int begin, int end, int parent, const Cell& cell) {
  const int self = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.begin = begin;
  node.end = end;
  node.parent = parent;
  if (end - begin <= kLeafSize) {
    node.lo[0] = node.lo[1] = std::numeric_limits<double>::infinity();
    node.hi[0] = node.hi[1] = -std::numeric_limits<double>::infinity();
    for (int i = begin; i < end; ++i) {
      const Entry& e = entries_[static_cast<size_t>(i)];
      leafOf_[static_cast<size_t>(e.id)] = self;
      for (int a = 0; a < 2; ++a) {
        node.lo[a] = std::min(node.lo[a], e.p[a]);
        node.hi[a] = std::max(node.hi[a], e.p[a]);
      }
    }
    nodes_[static_cast<size_t>(self)] = node;
    return self;
  }
  // Split at the median of the cell's wider axis (ties by id: the layout is deterministic)
  const int axis = (cell.hi[0] - cell.lo[0]) >= (cell.hi[1] - cell.lo[1]) ? 0 : 1;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(entries_.begin() + begin, entries_.begin() + mid, entries_.begin() + end,
                   [axis](const Entry& a, const Entry& b) {
                     return a.p[axis] < b.p[axis] || (a.p[axis] == b.p[axis] && a.id < b.id);
                   });
  const double split = entries_[static_cast<size_t>(mid)].p[axis];
  Cell lower = cell, upper = cell;
  lower.hi[axis] = split;
  upper.lo[axis] = split;
  node.left = build(begin, mid, self, lower);
  node.right = build(mid, end, self, upper);
  const Node& l = nodes_[static_cast<size_t>(node.left)];
  const Node& r = nodes_[static_cast<size_t>(node.right)];
  for (int a = 0; a < 2; ++a) {
    node.lo[a] = std::min(l.lo[a], r.lo[a]);
    node.hi[a] = std::max(l.hi[a], r.hi[a]);
  }
  nodes_[static_cast<size_t>(self)] = node;
  return self;
}

void PointIndex::setLive(const std::vector<char>& live) {
  for (Entry& e : entries_) e.live = static_cast<size_t>(e.id) < live.size() && live[static_cast<size_t>(e.id)] ? 1 : 0;
  // Children are created after their parent: a reverse sweep sees children first
  for (size_t n = nodes_.size(); n-- > 0;) {
    const Node& node = nodes_[n];
    int count = 0;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) count += entries_[static_cast<size_t>(i)].live;
    } else {
      count = live_[static_cast<size_t>(node.left)] + live_[static_cast<size_t>(node.right)];
    }
    live_[n] = count;
  }
}

std::vector<int> PointIndex::treeOrder() const {
  std::vector<int> ids;
  ids.reserve(entries_.size());
  for (const Entry& e : entries_) ids.push_back(e.id);
  return ids;
}

void PointIndex::remove(int id) {
  Entry& e = entries_[static_cast<size_t>(slotOf_[static_cast<size_t>(id)])];
  if (!e.live) return;
  e.live = 0;
  for (int n = leafOf_[static_cast<size_t>(id)]; n >= 0; n = nodes_[static_cast<size_t>(n)].parent)
    --live_[static_cast<size_t>(n)];
}

double PointIndex::boxDist2(const Node& n, const Vec2& q) {
  const double dx = std::max({n.lo[0] - q.x(), 0.0, q.x() - n.hi[0]});
  const double dy = std::max({n.lo[1] - q.y(), 0.0, q.y() - n.hi[1]});
  return dx * dx + dy * dy;
}

void PointIndex::Best::offer(double dist2, int pid) {
  if (!admits(dist2)) return;
  // Insertion by distance, after the equal ones already found
  int at = count;
  while (at > 0 && d2[at - 1] > dist2) --at;
  if (at >= k) return;
  const int last = std::min(count, k - 1);
  for (int i = last; i > at; --i) {
    d2[i] = d2[i - 1];
    id[i] = id[i - 1];
  }
  d2[at] = dist2;
  id[at] = pid;
  count = std::min(count + 1, k);
}

void PointIndex::search(int index, const Vec2& q, Best& best) const {
  const Node& node = nodes_[static_cast<size_t>(index)];
  if (node.left < 0) {
    for (int i = node.begin; i < node.end; ++i) {
      const Entry& e = entries_[static_cast<size_t>(i)];
      if (e.live) best.offer((e.p - q).squaredNorm(), e.id);
    }
    return;
  }
  // Nearer child first; skip children that are empty or farther than the current limit
  const Node& l = nodes_[static_cast<size_t>(node.left)];
  const Node& r = nodes_[static_cast<size_t>(node.right)];
  const int liveL = live_[static_cast<size_t>(node.left)], liveR = live_[static_cast<size_t>(node.right)];
  const double dl = liveL > 0 ? boxDist2(l, q) : std::numeric_limits<double>::infinity();
  const double dr = liveR > 0 ? boxDist2(r, q) : std::numeric_limits<double>::infinity();
  const bool leftFirst = dl <= dr;
  const int first = leftFirst ? node.left : node.right, second = leftFirst ? node.right : node.left;
  const double d1 = leftFirst ? dl : dr, d2 = leftFirst ? dr : dl;
  const bool live1 = (leftFirst ? liveL : liveR) > 0, live2 = (leftFirst ? liveR : liveL) > 0;
  if (live1 && best.admits(d1)) search(first, q, best);
  if (live2 && best.admits(d2)) search(second, q, best);
}

int PointIndex::nearest(const Vec2& q, double maxDist2) const {
  if (liveCount() == 0) return -1;
  Best best;
  best.bound = maxDist2;
  search(0, q, best);
  return best.count == 0 ? -1 : best.id[0];
}

int PointIndex::kNearest(const Vec2& q, int k, int* out, double maxDist2) const {
  if (liveCount() == 0 || k <= 0) return 0;
  Best best;
  best.k = std::min(k, kMaxK);
  best.bound = maxDist2;
  search(0, q, best);
  std::copy(best.id, best.id + best.count, out);
  return best.count;
}

}  // namespace hatch::detail
