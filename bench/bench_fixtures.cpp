// Benchmark inputs (see bench_fixtures.h).

#include "bench_fixtures.h"

#include <sys/resource.h>

#include <cmath>
#include <map>
#include <numbers>

namespace hatch::bench {

TriangleSoup icosphere(int level) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleSoup s;
  for (const Vec3& v :
       {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t), Vec3(0, -1, -t),
        Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
    s.positions.push_back(v.normalized());
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, fresh] = mid.try_emplace(key, static_cast<int>(s.positions.size()));
      if (fresh) s.positions.push_back((0.5 * (s.positions[a] + s.positions[b])).normalized());
      return it->second;
    };
    std::vector<Tri> next;
    for (const Tri& f : s.triangles) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.insert(next.end(), {Tri{f[0], ab, ca}, Tri{f[1], bc, ab}, Tri{f[2], ca, bc}, Tri{ab, bc, ca}});
    }
    s.triangles = std::move(next);
  }
  return s;
}

ParticleSet fibonacciParticles(long n, const TriangleIndex& surface) {
  ParticleSet p;
  p.position.resize(n);
  p.velocity.assign(n, Vec3::Zero());
  p.triangle.resize(n);
  p.normal.resize(n);
  p.mass.assign(n, 4.0 * std::numbers::pi / n);
  p.spacing = std::sqrt(4.0 * std::numbers::pi / n);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const SurfacePoint s = surface.closest(Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z));
    p.position[i] = s.position;
    p.triangle[i] = s.triangle;
    p.normal[i] = surface.normal(s.triangle);
  }
  return p;
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux: kilobytes
}

}  // namespace hatch::bench
