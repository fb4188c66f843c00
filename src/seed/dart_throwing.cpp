// Even candidates and Poisson-disk thinning for SeedingMode::Uniform:
// stratified area sampling of the input triangles, then deterministic dart
// throwing (random sequential adsorption in a seeded order) at a calibrated radius,
// then weighted sample elimination (Yuksel 2015) of the small surplus.

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Geometry>

#include "point_grid.h"
#include "seed_internal.h"

namespace hatch::detail {

namespace {

// A uniform double in [0, 1) from (seed, index, stream).
double hash01(unsigned seed, std::uint64_t index, std::uint64_t stream) {
  const std::uint64_t h = splitMix64(splitMix64((std::uint64_t(seed) << 8 | stream) ^ 0x5eedULL) ^ index);
  return double(h >> 11) * 0x1.0p-53;
}

constexpr double kSurplus = 0.04;       // dart throwing aims at (1 + kSurplus) x target, elimination trims
constexpr double kRadiusGuess = 0.635;  // first radius x sqrt(A / aim): bunny, 3 candidates per particle, kept ~aim
constexpr int kMaxPasses = 5;

// One dart-throwing pass: candidates in `order`, kept when no kept point is closer than r.
// The grid (over pts, with buildNeighbours) must have cells >= 2r.
std::vector<int> throwDarts(const BigVector<Vec3>& pts, const BigVector<int>& order, const PointGrid& grid,
                            double r) {
  BigVector<char> kept(pts.size(), 0);
  std::vector<int> out;
  const double r2 = r * r;
  for (int i : order) {
    const bool taken = grid.anyInOctantOf(i, [&](int j) { return kept[j] && (pts[j] - pts[i]).squaredNorm() < r2; });
    if (!taken) {
      kept[i] = 1;
      out.push_back(i);
    }
  }
  return out;
}

// Prefer a pass with at least `target` points, the fewest such; else the most.
bool better(const std::vector<int>& a, const std::vector<int>& b, int target) {
  if (b.empty()) return true;
  const bool ea = static_cast<int>(a.size()) >= target, eb = static_cast<int>(b.size()) >= target;
  if (ea != eb) return ea;
  return ea ? a.size() < b.size() : a.size() > b.size();
}

}  // namespace

namespace {

// upper_bound(prefix, u) - 1 (the triangle whose prefix range holds u) for a
// non-decreasing `prefix` with prefix[0] = 0, through a table of bucket edges over
// [0, total): the same answer as one binary search over the whole array, with only
// the few entries between two bucket edges to search (the full search missed the
// cache at every step on millions of triangles).
class AreaLookup {
 public:
  explicit AreaLookup(const BigVector<double>& prefix) : prefix_(prefix) {
    const size_t nt = prefix.size() - 1;
    total_ = prefix[nt];
    buckets_ = std::max<size_t>(1, nt / 8);
    // first_[b] = upper_bound(prefix, edge(b)); first_[buckets_] = end.
    first_.resize(buckets_ + 1);
    size_t i = 0;
    for (size_t b = 0; b < buckets_; ++b) {
      const double e = edge(b);
      while (i < prefix.size() && prefix[i] <= e) ++i;
      first_[b] = i;
    }
    first_[buckets_] = prefix.size();
  }
  // The bucket whose edges hold u, and the range of prefix entries to search in it.
  size_t bucketOf(double u) const {  // u in [0, total)
    size_t b = std::min(buckets_ - 1, static_cast<size_t>(u / total_ * double(buckets_)));
    while (b > 0 && u < edge(b)) --b;  // now edge(b) <= u < edge(b + 1) (or b is the last)
    while (b + 1 < buckets_ && u >= edge(b + 1)) ++b;
    return b;
  }
  const size_t* range(size_t b) const { return &first_[b]; }  // [range[0], range[1])
  const double* entry(size_t i) const { return &prefix_[i]; }
  size_t upperBound(double u, size_t b) const {
    return std::upper_bound(prefix_.begin() + first_[b], prefix_.begin() + first_[b + 1], u) - prefix_.begin();
  }

 private:
  double edge(size_t b) const { return total_ * (double(b) / double(buckets_)); }
  const BigVector<double>& prefix_;
  double total_ = 0.0;
  size_t buckets_ = 1;
  BigVector<size_t> first_;
};

}  // namespace

AreaSamples sampleByArea(const TriangleSoup& soup, long count, unsigned seed) {
  // Prefix sums of the triangle areas; candidate j picks a uniformly distributed
  // point of the total area. Independent draws, not strata: stratifying along the
  // triangle order spread candidates more evenly inside small triangles than inside
  // large ones, and dart throwing then kept 5% more particles per unit area on the
  // finely triangulated half of unevenSphere().
  const long nt = static_cast<long>(soup.triangles.size());
  BigVector<double> prefix(nt + 1, 0.0);
  auto corner = [&](size_t t, int k) -> const Vec3& { return soup.positions[soup.triangles[t][k]]; };
#pragma omp parallel for schedule(static) if(nt >= kMinParallel)
  for (long t = 0; t < nt; ++t)  // areas (each its own slot), then summed in order
    prefix[t + 1] = 0.5 * (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
  for (long t = 0; t < nt; ++t) prefix[t + 1] += prefix[t];
  AreaSamples out;
  out.area = prefix[nt];
  if (count <= 0 || !(prefix[nt] > 0.0)) return out;
  out.position.resize(count);
  out.triangle.resize(count);
  const double total = prefix[nt];
  const AreaLookup lookup(prefix);
  const double below = std::nextafter(total, 0.0);  // the largest u
  // By batches of candidates, each step's memory prefetched for the whole batch before the
  // step reads it (bucket, prefix entries, triangle, corners: on millions of triangles each
  // was a cache miss in turn); every candidate is computed as alone, writing its own slot.
  constexpr long kBatch = 32;
#pragma omp parallel for schedule(static) if(count >= kMinParallel)
  for (long j0 = 0; j0 < count; j0 += kBatch) {
    const int n = static_cast<int>(std::min(kBatch, count - j0));
    double u[kBatch];
    size_t b[kBatch], t[kBatch];
    for (int k = 0; k < n; ++k) {
      u[k] = std::min(hash01(seed, j0 + k, 0) * total, below);
      b[k] = lookup.bucketOf(u[k]);
      __builtin_prefetch(lookup.range(b[k]));
    }
    for (int k = 0; k < n; ++k) __builtin_prefetch(lookup.entry(lookup.range(b[k])[0]));
    for (int k = 0; k < n; ++k) {
      t[k] = std::min<size_t>(nt - 1, lookup.upperBound(u[k], b[k]) - 1);
      __builtin_prefetch(&soup.triangles[t[k]]);
    }
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) __builtin_prefetch(&corner(t[k], c));
    for (int k = 0; k < n; ++k) {
      const long j = j0 + k;
      const double s = std::sqrt(hash01(seed, j, 1)), v = hash01(seed, j, 2);
      out.position[j] = (1.0 - s) * corner(t[k], 0) + (s * (1.0 - v)) * corner(t[k], 1) + (s * v) * corner(t[k], 2);
      out.triangle[j] = static_cast<int>(t[k]);
    }
  }
  return out;
}

namespace {

// The dart-throwing order: blocks of 2^kBlockBits grid cells a side (contiguous runs
// of the Morton order) one after another, the candidates of a block in a seeded
// random order. Random within a block keeps the adsorption unbiased; blocks in turn
// keep memory local (a fully random order is 10x slower: a cache miss per neighbour).
constexpr int kBlockBits = 3;

BigVector<int> throwingOrder(const PointGrid& grid, const BigVector<int>& original, unsigned seed) {
  BigVector<int> order;
  order.reserve(original.size());
  std::vector<std::pair<std::uint64_t, int>> run;
  for (int c = 0; c < grid.cellCount();) {
    const std::uint64_t block = grid.cellKey(c) >> (3 * kBlockBits);
    int end = c;
    while (end < grid.cellCount() && grid.cellKey(end) >> (3 * kBlockBits) == block) ++end;
    run.clear();
    for (int k = grid.cellBegin(c); k < grid.cellBegin(end); ++k) {
      const int i = grid.order()[k];
      run.push_back({splitMix64((std::uint64_t(seed) << 32) ^ std::uint64_t(original[i]) ^ 0xda7ULL), i});
    }
    std::sort(run.begin(), run.end());
    for (const auto& e : run) order.push_back(e.second);
    c = end;
  }
  return order;
}

}  // namespace

std::vector<int> poissonDiskSample(const BigVector<Vec3>& input, int target, double area, unsigned seed) {
  const int m = static_cast<int>(input.size());
  if (target >= m) return eliminateSamples(input, target, 1.0, seed);  // keeps all
  // Calibrate the radius over a few passes: with 3 candidates per particle the kept
  // count scales about as r^-1.4 (measured on the bunny), not r^-2 (saturation).
  const double aim = (1.0 + kSurplus) * target;
  double r = kRadiusGuess * std::sqrt(area / aim), cell = 0.0;
  CellSortedPoints sorted;
  BigVector<int> order;
  std::vector<int> best;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    if (2.0 * r > cell) {  // (re)build with room for later, larger radii
      cell = 2.6 * r;
      sorted = sortIntoCells(input, cell);
      sorted.grid->buildNeighbours();
      order = throwingOrder(*sorted.grid, sorted.original, seed);
    }
    std::vector<int> kept = throwDarts(sorted.points, order, *sorted.grid, r);
    for (int& k : kept) k = sorted.original[k];
    const double n = double(kept.size());
    if (better(kept, best, target)) best = std::move(kept);
    if (n >= target && n <= (1.0 + 2.0 * kSurplus) * target) break;
    r *= std::pow(n / aim, 1.0 / 1.4);
  }
  // Trim the surplus with weighted elimination at the Poisson spacing of `target`.
  BigVector<Vec3> bestPts(best.size());
  for (size_t k = 0; k < best.size(); ++k) bestPts[k] = input[best[k]];
  const std::vector<int> trimmed = eliminateSamples(bestPts, target, poissonSpacing(area, target), seed);
  std::vector<int> out(trimmed.size());
  for (size_t k = 0; k < trimmed.size(); ++k) out[k] = best[trimmed[k]];
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hatch::detail
