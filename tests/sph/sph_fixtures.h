#pragma once
// Test-only particle sets for the sph tests: one particle per distinct vertex
// position with mass = rho0 (1) x a third of the incident triangle areas
// (SPH-NOTES, "Normalisation on a surface"), and spacing = mean edge length.

#include <cmath>
#include <map>
#include <tuple>

#include <Eigen/Geometry>

#include "hatch/core/types.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/core/particles.h"

namespace hatch::test {

inline ParticleSet vertexParticles(const TriangleSoup& soup, const TriangleIndex& surface) {
  std::map<std::tuple<double, double, double>, int> slot;  // merge exactly coincident vertices
  std::vector<int> vertexSlot(soup.positions.size(), -1);
  ParticleSet p;
  for (const Tri& t : soup.triangles)
    for (int v : t) {
      if (vertexSlot[v] >= 0) continue;
      const Vec3& x = soup.positions[v];
      auto [it, fresh] = slot.try_emplace({x.x(), x.y(), x.z()}, static_cast<int>(p.position.size()));
      if (fresh) { p.position.push_back(x); p.mass.push_back(0.0); }
      vertexSlot[v] = it->second;
    }
  double edges = 0.0;
  for (const Tri& t : soup.triangles) {
    const Vec3 a = soup.positions[t[0]], b = soup.positions[t[1]], c = soup.positions[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int v : t) p.mass[vertexSlot[v]] += area / 3.0;
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  p.spacing = edges / (3.0 * soup.triangles.size());
  const size_t n = p.position.size();
  p.velocity.assign(n, Vec3::Zero());
  p.triangle.resize(n);
  p.normal.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const SurfacePoint s = surface.closest(p.position[i]);
    p.position[i] = s.position;
    p.triangle[i] = s.triangle;
    p.normal[i] = surface.normal(s.triangle);
  }
  return p;
}

}  // namespace hatch::test
