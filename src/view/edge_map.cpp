// Edge -> incident triangles map (handles boundary, manifold and 3+ face edges).
#include "edge_map.h"

#include <algorithm>
#include <array>
#include <tuple>

#include <Eigen/Geometry>

namespace hatch::detail {
namespace {

// Counting sort of items by key in [0, n): returns bucket starts (size n + 1) and
// fills `order` with item indices, stable inside a bucket.
template <class KeyOf>
std::vector<int> bucketSort(int items, int n, KeyOf key, std::vector<int>& order) {
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  for (int k = 0; k < items; ++k) ++start[key(k) + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1);
  order.assign(items, 0);
  for (int k = 0; k < items; ++k) order[fill[key(k)]++] = k;
  return start;
}

}  // namespace

std::vector<char> usableTriangles(const TriangleSoup& mesh) {
  const int nt = static_cast<int>(mesh.triangles.size());
  const int nv = static_cast<int>(mesh.positions.size());
  std::vector<char> usable(nt, 0);
  std::vector<std::array<int, 3>> sorted(nt);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    std::array<int, 3> f = mesh.triangles[t];
    std::sort(f.begin(), f.end());
    sorted[t] = f;
    if (f[0] < 0 || f[2] >= nv || f[0] == f[1] || f[1] == f[2]) continue;
    const Tri& g = mesh.triangles[t];
    const Vec3 n = (mesh.positions[g[1]] - mesh.positions[g[0]]).cross(mesh.positions[g[2]] - mesh.positions[g[0]]);
    usable[t] = n.squaredNorm() > 0;
  }
  // Repeats: bucket by the smallest vertex, sort each bucket by (triple, index).
  std::vector<int> order;
  auto key = [&](int t) { return usable[t] ? sorted[t][0] : 0; };
  const int buckets = std::max(nv, 1);
  std::vector<int> start = bucketSort(nt, buckets, key, order);
  // Each bucket touches only its own triangles.
#pragma omp parallel for schedule(dynamic, 256)
  for (int v = 0; v < buckets; ++v) {
    auto lo = order.begin() + start[v], hi = order.begin() + start[v + 1];
    std::sort(lo, hi, [&](int x, int y) { return std::tie(sorted[x], x) < std::tie(sorted[y], y); });
    int kept = -1;  // last usable triangle of the bucket
    for (auto it = lo; it != hi; ++it) {
      if (!usable[*it]) continue;
      if (kept >= 0 && sorted[*it] == sorted[kept]) usable[*it] = 0;
      else kept = *it;
    }
  }
  return usable;
}

EdgeMap buildEdgeMap(const TriangleSoup& mesh, const std::vector<char>& usable) {
  EdgeMap map;
  const int nt = static_cast<int>(mesh.triangles.size());
  const int nv = std::max(1, static_cast<int>(mesh.positions.size()));
  // The sides of the usable triangles bucketed by their lower vertex (counting sort), in
  // triangle order inside a bucket, each beside its upper vertex.
  struct Entry {
    int upper;
    Side side;
  };
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0);
  for (int t = 0; t < nt; ++t)
    if (usable[t])
      for (int k = 0; k < 3; ++k) ++start[std::min(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]) + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<Entry> bucket(start[nv]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < nt; ++t) {
    if (!usable[t]) continue;
    const Tri& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      bucket[fill[std::min(a, b)]++] = {std::max(a, b), {t, a, b}};
    }
  }
  // Inside a bucket by (upper vertex, triangle): a stable sort by the upper vertex, since the
  // sides come in triangle order (and one triangle has one side per vertex pair).
  auto byUpper = [](const Entry& x, const Entry& y) { return x.upper < y.upper; };
#pragma omp parallel for schedule(dynamic, 256)
  for (int v = 0; v < nv; ++v) {
    Entry* lo = bucket.data() + start[v];
    Entry* hi = bucket.data() + start[v + 1];
    if (hi - lo > 32) {
      std::stable_sort(lo, hi, byUpper);
      continue;
    }
    for (Entry* i = lo + 1; i < hi; ++i)  // insertion sort: a few sides a vertex
      for (Entry* j = i; j > lo && byUpper(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
  }
  // Edges: the runs of one upper vertex in each bucket.
  map.sides.resize(bucket.size());
  for (int v = 0; v < nv; ++v)
    for (int i = start[v]; i < start[v + 1]; ++i) {
      const int b = bucket[i].upper;
      if (i == start[v] || bucket[i - 1].upper != b) map.edges.push_back({v, b, i, 0});
      map.sides[i] = bucket[i].side;
      ++map.edges.back().count;
    }
  return map;
}

}  // namespace hatch::detail
