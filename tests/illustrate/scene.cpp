#include "scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <unordered_map>

#include "hatch/view/shading.h"

namespace hatch::test {
namespace {

struct Grid3 {
  double cell;
  std::unordered_map<long long, std::vector<Vec3>> cells;
  long long key(int x, int y, int z) const {
    return (static_cast<long long>(x) * 73856093LL) ^ (static_cast<long long>(y) * 19349663LL) ^
           (static_cast<long long>(z) * 83492791LL);
  }
  int c(double v) const { return static_cast<int>(std::floor(v / cell)); }
  bool near(const Vec3& p, double r) const {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(key(c(p.x()) + dx, c(p.y()) + dy, c(p.z()) + dz));
          if (it == cells.end()) continue;
          for (const Vec3& q : it->second)
            if ((q - p).squaredNorm() < r * r) return true;
        }
    return false;
  }
  void add(const Vec3& p) { cells[key(c(p.x()), c(p.y()), c(p.z()))].push_back(p); }
};

}  // namespace

ParticleSet sampleParticles(const TriangleSoup& soup, const TriangleIndex& index, int count, const Vec3& gravity) {
  std::vector<double> area(soup.triangles.size());
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    const Tri& f = soup.triangles[t];
    area[t] =
        0.5 * (soup.positions[f[1]] - soup.positions[f[0]]).cross(soup.positions[f[2]] - soup.positions[f[0]]).norm();
  }
  std::vector<double> cdf(area.size());
  std::partial_sum(area.begin(), area.end(), cdf.begin());
  const double total = cdf.back();
  const double spacing = std::sqrt(2.0 * total / (std::sqrt(3.0) * count));
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Grid3 grid{spacing, {}};
  ParticleSet ps;
  for (int k = 0; k < 6 * count; ++k) {
    const auto drawn = std::lower_bound(cdf.begin(), cdf.end(), uni(rng) * total);
    const size_t t = std::min(area.size() - 1, static_cast<size_t>(drawn - cdf.begin()));
    double a = uni(rng), b = uni(rng);
    if (a + b > 1.0) { a = 1.0 - a; b = 1.0 - b; }
    const Tri& f = soup.triangles[t];
    const Vec3 p = soup.positions[f[0]] + a * (soup.positions[f[1]] - soup.positions[f[0]]) +
                   b * (soup.positions[f[2]] - soup.positions[f[0]]);
    if (grid.near(p, 0.85 * spacing)) continue;
    grid.add(p);
    const Vec3 n = index.normal(static_cast<int>(t));
    ps.position.push_back(p);
    ps.triangle.push_back(static_cast<int>(t));
    ps.normal.push_back(n);
    ps.velocity.push_back(gravity - gravity.dot(n) * n);  // computeProjectedGravityField semantics
  }
  const size_t n = ps.position.size();
  ps.mass.assign(n, total / n);
  ps.density.assign(n, 1.0);
  ps.pressure.assign(n, 0.0);
  ps.spacing = std::sqrt(2.0 * total / (std::sqrt(3.0) * n));
  ps.smoothingLength = 1.3 * ps.spacing;
  return ps;
}

Scene makeScene(TriangleSoup soup, const CameraParams& view, int count) {
  Scene s;
  s.soup = std::move(soup);
  s.index = std::make_unique<TriangleIndex>(s.soup);
  s.camera = makeCamera(s.soup, view, kPage, kPage);
  s.depth = std::make_unique<DepthBuffer>(s.soup, s.camera, 2048.0 / kPage);
  s.particles = sampleParticles(s.soup, *s.index, count, s.camera.forward);
  return s;
}

IllustrationParams defaultParams(StrokeStyle style) {
  IllustrationParams p;
  p.style = style;
  p.unitsPerMm = kUnitsPerMm;
  return p;
}

Illustration illustrateScene(const Scene& scene, const IllustrationParams& params) {
  return illustrate(scene.soup, *scene.index, scene.particles, scene.camera, *scene.depth, params);
}

}  // namespace hatch::test
