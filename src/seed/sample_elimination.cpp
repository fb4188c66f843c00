// Weighted sample elimination, Yuksel, "Sample Elimination for Generating Poisson
// Disk Sample Sets", Computer Graphics Forum 34(2), 2015: section 3 (weights,
// eq. 1, alpha = 8, neighbourhood 2 r_max).
//
// Yuksel's weight limiting (section 3.2: d^ = max(d, 2 r_min)) is left out: it is
// meant for dense random input, while here the input is a dart-throwing set only a
// few percent larger than the target (poissonDiskSample). Measured with the Loop
// vertices of unevenSphere() as input: with limiting, close pairs survive (min/mean
// nearest-neighbour distance 0.17, 0.75 without).

#include <algorithm>
#include <cmath>
#include <limits>

#include "point_grid.h"
#include "seed_internal.h"

namespace hatch::detail {

namespace {


// Indexed binary max-heap on (weight, tie) over point ids; supports decrease-key.
class EliminationHeap {
 public:
  EliminationHeap(const BigVector<double>& weight, const BigVector<std::uint64_t>& tie)
      : w_(weight), tie_(tie), heap_(weight.size()), pos_(weight.size()) {
    for (size_t i = 0; i < heap_.size(); ++i) heap_[i] = static_cast<int>(i), pos_[i] = static_cast<int>(i);
    for (long i = static_cast<long>(heap_.size()) / 2 - 1; i >= 0; --i) siftDown(i);
  }
  int top() const { return heap_[0]; }
  void pop() {
    const int topId = heap_[0], last = heap_.back();
    heap_.pop_back();
    pos_[topId] = -1;
    if (heap_.empty()) return;
    heap_[0] = last;
    pos_[last] = 0;
    siftDown(0);
  }
  // Call after weight[id] decreased.
  void decreased(int id) { siftDown(pos_[id]); }

 private:
  bool above(int a, int b) const { return w_[a] > w_[b] || (w_[a] == w_[b] && tie_[a] > tie_[b]); }
  void siftDown(long i) {
    const long n = static_cast<long>(heap_.size());
    const int id = heap_[i];
    while (true) {
      long c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n && above(heap_[c + 1], heap_[c])) ++c;
      if (!above(heap_[c], id)) break;
      heap_[i] = heap_[c];
      pos_[heap_[i]] = static_cast<int>(i);
      i = c;
    }
    heap_[i] = id;
    pos_[id] = static_cast<int>(i);
  }
  const BigVector<double>& w_;
  const BigVector<std::uint64_t>& tie_;
  BigVector<int> heap_, pos_;
};

}  // namespace

std::vector<int> eliminateSamples(const BigVector<Vec3>& input, int target, double radius, unsigned seed) {
  const int m = static_cast<int>(input.size());
  std::vector<int> kept;
  if (target >= m) {
    kept.resize(m);
    for (int i = 0; i < m; ++i) kept[i] = i;
    return kept;
  }
  // Work on a copy in cell order (neighbours close in memory); ties by original index.
  // Cells of 2 x radius: the 2 x 2 x 2 cells nearest a point hold its neighbourhood.
  const CellSortedPoints sorted = sortIntoCells(input, 2.0 * radius);
  const BigVector<Vec3>& points = sorted.points;
  PointGrid& grid = *sorted.grid;
  grid.buildNeighbours();
  const double r2 = radius * radius;
  auto weight = [&](double d2) {  // eq. 1, (1 - d / radius)^alpha with alpha = 8
    const double x = 1.0 - std::sqrt(d2) / radius, x2 = x * x, x4 = x2 * x2;
    return x4 * x4;
  };
  // Initial weights: every neighbour within radius (each point writes its own slot).
  BigVector<double> w(m, 0.0);
#pragma omp parallel for schedule(static) if(m >= kMinParallel)
  for (int i = 0; i < m; ++i) {
    double sum = 0.0;
    grid.forEachInOctantOf(i, [&](int j) {
      const double d2 = (points[j] - points[i]).squaredNorm();
      if (j != i && d2 < r2) sum += weight(d2);
    });
    w[i] = sum;
  }
  BigVector<std::uint64_t> tie(m);
#pragma omp parallel for schedule(static) if(m >= kMinParallel)
  for (int i = 0; i < m; ++i) tie[i] = splitMix64((std::uint64_t(seed) << 32) ^ std::uint64_t(sorted.original[i]));
  // Eliminate the heaviest point until `target` remain; its neighbours get lighter.
  EliminationHeap heap(w, tie);
  BigVector<char> alive(m, 1);
  for (int left = m; left > target; --left) {
    const int i = heap.top();
    heap.pop();
    alive[i] = 0;
    grid.forEachInOctantOf(i, [&](int j) {
      if (!alive[j]) return;
      const double d2 = (points[j] - points[i]).squaredNorm();
      if (d2 < r2) {
        w[j] -= weight(d2);
        heap.decreased(j);
      }
    });
  }
  for (int i = 0; i < m; ++i)
    if (alive[i]) kept.push_back(sorted.original[i]);
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace hatch::detail
