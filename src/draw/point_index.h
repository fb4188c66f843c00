#pragma once
// A static 2D kd-tree over a fixed point set with deletion: each node counts its
// live points, so searches skip emptied subtrees. Used by path merging and ordering
// (draw/paths.cpp) to find the nearest remaining stroke endpoint in O(log n).
// Internal to the draw module (not installed in include/).
//
// Points are in drawing units. Ids are indices into the vector given to the
// constructor. Among points at exactly the same distance the first one met by the
// traversal wins (subtrees that cannot be strictly nearer are skipped, so thousands
// of coincident points cost O(log n), not O(n)); the tree layout depends only on
// the points (median splits, ties by id), so results are deterministic.
// An empty point set is valid: every query returns "none".

#include <limits>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

class PointIndex {
 public:
  static constexpr int kMaxK = 16;  // largest k for kNearest

  explicit PointIndex(const std::vector<Vec2>& points);

  size_t size() const { return points_.size(); }
  size_t liveCount() const { return live_.empty() ? 0 : static_cast<size_t>(live_[0]); }
  bool isLive(int id) const { return entries_[static_cast<size_t>(slotOf_[static_cast<size_t>(id)])].live != 0; }
  const Vec2& point(int id) const { return points_[static_cast<size_t>(id)]; }
  // All ids in leaf order: consecutive ids are spatially close (good query order).
  std::vector<int> treeOrder() const;

  // Marks `id` as removed (no-op if already removed). O(depth).
  void remove(int id);
  // Replaces the live set (live[id] != 0: live; missing entries: removed). O(n).
  void setLive(const std::vector<char>& live);

  // The nearest live point with squared distance <= maxDist2, or -1.
  int nearest(const Vec2& q, double maxDist2 = std::numeric_limits<double>::infinity()) const;

  // Up to k (<= kMaxK) nearest live points with squared distance <= maxDist2,
  // written to out, nearest first; returns how many.
  int kNearest(const Vec2& q, int k, int* out,
               double maxDist2 = std::numeric_limits<double>::infinity()) const;

 private:
  struct Entry {
    Vec2 p;
    int id;
    int live;  // 1 until removed
  };
  struct Node {
    double lo[2], hi[2];     // bounding box of the node's points
    int begin = 0, end = 0;  // range in entries_
    int left = -1, right = -1, parent = -1;
  };
  struct Best {  // sorted (distance, id) candidates, at most k
    double d2[kMaxK];
    int id[kMaxK];
    int count = 0, k = 1;
    double bound;  // squared distance a candidate must not exceed
    void offer(double dist2, int pid);
    // Could a point (or box) at squared distance d still enter the result?
    bool admits(double d) const { return count < k ? d <= bound : d < d2[count - 1]; }
  };

  struct Cell {
    double lo[2], hi[2];
  };
  int build(int begin, int end, int parent, const Cell& cell);
  void search(int node, const Vec2& q, Best& best) const;
  static double boxDist2(const Node& n, const Vec2& q);

  std::vector<Vec2> points_;   // by id
  std::vector<Entry> entries_; // grouped by leaf
  std::vector<int> slotOf_;    // point id -> index in entries_
  std::vector<int> leafOf_;    // point id -> leaf node
  std::vector<Node> nodes_;
  std::vector<int> live_;      // node -> live points in its subtree (apart: cache-friendly)
};

}  // namespace hatch::detail
