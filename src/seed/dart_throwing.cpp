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
constexpr double kRadiusGuess = 0.70;   // first radius: kRadiusGuess x sqrt(A / target), measured with 3 candidates each
constexpr int kMaxPasses = 5;

// One dart-throwing pass: candidates in `order`, kept when no kept point is closer than r.
// The grid's cell must be >= 2r.
std::vector<int> throwDarts(const std::vector<Vec3>& pts, const std::vector<int>& order, const PointGrid& grid,
                            double r) {
  std::vector<char> kept(pts.size(), 0);
  std::vector<int> out;
  const double r2 = r * r;
  for (int i : order) {
    bool free = true;
    grid.forEachInOctant(pts[i], [&](int j) {
      if (free && kept[j] && (pts[j] - pts[i]).squaredNorm() < r2) free = false;
    });
    if (free) {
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

AreaSamples sampleByArea(const TriangleSoup& soup, long count, unsigned seed) {
  // Prefix sums of the triangle areas; candidate j picks a uniformly distributed
  // point of the total area. Independent draws, not strata: stratifying along the
  // triangle order spread candidates more evenly inside small triangles than inside
  // large ones, and dart throwing then kept 5% more particles per unit area on the
  // finely triangulated half of unevenSphere().
  const size_t nt = soup.triangles.size();
  std::vector<double> prefix(nt + 1, 0.0);
  auto corner = [&](size_t t, int k) -> const Vec3& { return soup.positions[soup.triangles[t][k]]; };
  for (size_t t = 0; t < nt; ++t)
    prefix[t + 1] = prefix[t] + 0.5 * (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
  AreaSamples out;
  if (count <= 0 || !(prefix[nt] > 0.0)) return out;
  out.position.resize(count);
  out.triangle.resize(count);
  const double total = prefix[nt];
#pragma omp parallel for schedule(static)
  for (long j = 0; j < count; ++j) {
    const double u = std::min(hash01(seed, j, 0) * total, std::nextafter(total, 0.0));
    const size_t t = std::min<size_t>(nt - 1, std::upper_bound(prefix.begin(), prefix.end(), u) - prefix.begin() - 1);
    const double s = std::sqrt(hash01(seed, j, 1)), v = hash01(seed, j, 2);
    out.position[j] = (1.0 - s) * corner(t, 0) + (s * (1.0 - v)) * corner(t, 1) + (s * v) * corner(t, 2);
    out.triangle[j] = static_cast<int>(t);
  }
  return out;
}

std::vector<int> poissonDiskSample(const std::vector<Vec3>& pts, int target, double area, unsigned seed) {
  const int m = static_cast<int>(pts.size());
  if (target >= m) return eliminateSamples(pts, target, 1.0, seed);  // keeps all
  // A seeded order: candidates sorted by a hash of (seed, index).
  std::vector<std::pair<std::uint64_t, int>> keyed(m);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < m; ++i) keyed[i] = {splitMix64((std::uint64_t(seed) << 32) ^ std::uint64_t(i) ^ 0xda7ULL), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order(m);
  for (int i = 0; i < m; ++i) order[i] = keyed[i].second;
  // Calibrate the radius: the kept count scales about as 1 / r^2.
  const double aim = (1.0 + kSurplus) * target;
  double r = kRadiusGuess * std::sqrt(area / aim);
  std::vector<int> best;
  double cell = 0.0;
  std::unique_ptr<PointGrid> grid;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    if (2.0 * r > cell) {
      cell = 2.6 * r;  // room for later, larger radii without a rebuild
      grid = std::make_unique<PointGrid>(pts, cell);
    }
    std::vector<int> kept = throwDarts(pts, order, *grid, r);
    const bool enough = static_cast<int>(kept.size()) >= target;
    if (better(kept, best, target)) best = kept;
    if (enough && kept.size() <= (1.0 + 2.0 * kSurplus) * target) break;
    r *= std::sqrt(double(kept.size()) / aim);
  }
  // Trim the surplus with weighted elimination at the Poisson spacing of `target`.
  std::vector<Vec3> bestPts(best.size());
  for (size_t k = 0; k < best.size(); ++k) bestPts[k] = pts[best[k]];
  const std::vector<int> trimmed = eliminateSamples(bestPts, target, poissonSpacing(area, target), seed);
  std::vector<int> out(trimmed.size());
  for (size_t k = 0; k < trimmed.size(); ++k) out[k] = best[trimmed[k]];
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hatch::detail
