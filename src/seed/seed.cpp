// Particle seeding, paper section 4 "Initialization": Loop-refine the input (the
// base mesh), take the refined vertices as particles (SeedingMode::Loop), or thin
// them to an even Poisson-disk set (SeedingMode::Uniform, the default here).

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/seed/seed.h"
#include "point_grid.h"
#include "seed_internal.h"

namespace hatch {

namespace {

constexpr double kRho0 = 1.0;  // rest density; the solver rescales masses (SPH-NOTES)

double soupArea(const TriangleSoup& soup) {
  double a = 0.0;
  for (const Tri& f : soup.triangles)
    a += 0.5 * (soup.positions[f[1]] - soup.positions[f[0]]).cross(soup.positions[f[2]] - soup.positions[f[0]]).norm();
  return a;
}

double longestEdge(const RefinedMesh& m) {
  double e2 = 0.0;
  for (const Tri& f : m.triangles)
    for (int k = 0; k < 3; ++k) e2 = std::max(e2, (m.positions[f[k]] - m.positions[f[(k + 1) % 3]]).squaredNorm());
  return std::sqrt(e2);
}

// Closest input-surface point of every refined vertex, queried in Morton order
// (cache-friendly BVH walks); each query writes its own slot.
std::vector<SurfacePoint> projectOntoSurface(const std::vector<Vec3>& positions, const TriangleIndex& surface) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!positions.empty()) lo = hi = positions[0];
  for (const Vec3& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const detail::PointGrid grid(positions, std::max((hi - lo).maxCoeff(), 1e-300) / double(1 << 16));
  const std::vector<int>& order = grid.order();
  std::vector<SurfacePoint> out(positions.size());
#pragma omp parallel for schedule(dynamic, 4096)
  for (long k = 0; k < static_cast<long>(order.size()); ++k) out[order[k]] = surface.closest(positions[order[k]]);
  return out;
}

// A third of each incident triangle's area (on the projected positions), per vertex.
std::vector<double> vertexAreas(const std::vector<Tri>& triangles, const std::vector<SurfacePoint>& proj) {
  std::vector<double> area(proj.size(), 0.0);
  for (const Tri& f : triangles) {
    const Vec3& a = proj[f[0]].position;
    const double third = (proj[f[1]].position - a).cross(proj[f[2]].position - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[f[k]] += third;
  }
  return area;
}

ParticleSet makeParticles(const std::vector<SurfacePoint>& proj, const std::vector<int>& ids,
                          const std::vector<double>& area, const TriangleIndex& surface, double totalArea) {
  ParticleSet ps;
  const size_t n = ids.size();
  ps.position.resize(n);
  ps.triangle.resize(n);
  ps.normal.resize(n);
  ps.mass.resize(n);
  ps.velocity.assign(n, Vec3::Zero());
  ps.density.assign(n, kRho0);
  ps.pressure.assign(n, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const SurfacePoint& sp = proj[ids[k]];
    ps.position[k] = sp.position;
    ps.triangle[k] = sp.triangle;
    ps.normal[k] = surface.normal(sp.triangle);
    ps.mass[k] = kRho0 * area[k];
  }
  ps.spacing = n > 0 ? std::sqrt(totalArea / double(n)) : 0.0;
  return ps;
}

}  // namespace

double poissonSpacing(double totalArea, int particles) {
  if (!(totalArea > 0.0) || particles < 1) return 0.0;
  return 2.0 * std::sqrt(totalArea / (2.0 * std::sqrt(3.0) * particles));
}

int chooseLoopLevel(const RefinedMesh& control, double totalArea, const SeedParams& params) {
  if (params.levels >= 0) return params.levels;
  if (params.particles < 1) throw Error(Error::Kind::Usage, "", "seeding needs at least one particle");
  auto fits = [&](int l) { return loopVertexCount(control, l) <= kMaxRefinedVertices; };
  const bool uniform = params.mode == SeedingMode::Uniform;
  // Smallest level with enough vertices (Loop: the target; Uniform: the oversampled target).
  const double need = uniform ? kUniformMinOversample * params.particles : double(params.particles);
  int level = 0;
  while (double(loopVertexCount(control, level)) < need && fits(level + 1)) ++level;
  if (!uniform) return level;
  // Uniform: refine further until the longest edge (estimated as the control mesh's
  // longest / 2^level) is no longer than the Poisson spacing, within the caps.
  const double spacing = poissonSpacing(totalArea, params.particles);
  const double edge0 = longestEdge(control);
  const double maxVerts = std::min(double(kMaxRefinedVertices), kUniformMaxOversample * params.particles);
  while (edge0 / std::ldexp(1.0, level) > spacing && double(loopVertexCount(control, level + 1)) <= maxVerts) ++level;
  return level;
}

ParticleSet seedParticles(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params) {
  if (soup.triangles.empty()) throw Error(Error::Kind::Runtime, "", "seeding: the mesh has no faces");
  if (surface.size() != soup.triangles.size())
    throw Error(Error::Kind::Usage, "", "seeding: the TriangleIndex was not built from this mesh");
  const double totalArea = soupArea(soup);
  const RefinedMesh control = loopControlMesh(soup, params.weldTolerance);
  if (control.triangles.empty() || !(totalArea > 0.0))
    throw Error(Error::Kind::Runtime, "", "seeding: the mesh has no face with non-zero area");
  // Refine, then project every refined vertex back onto the input (Loop moves them off it).
  const RefinedMesh refined = detail::loopRefineControl(control, chooseLoopLevel(control, totalArea, params));
  const std::vector<SurfacePoint> proj = projectOntoSurface(refined.positions, surface);
  const std::vector<double> area = vertexAreas(refined.triangles, proj);
  std::vector<int> ids;
  if (params.mode == SeedingMode::Loop) {
    ids.resize(proj.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    return makeParticles(proj, ids, area, surface, totalArea);
  }
  // Uniform: Poisson-disk thinning, then each kept particle gets the area of the
  // candidates nearest to it (a discrete Voronoi cell).
  std::vector<Vec3> candidates(proj.size());
  for (size_t i = 0; i < proj.size(); ++i) candidates[i] = proj[i].position;
  const double spacing = poissonSpacing(totalArea, params.particles);
  ids = detail::eliminateSamples(candidates, params.particles, spacing, params.seed);
  const std::vector<int> owner = detail::nearestKept(candidates, ids, spacing);
  std::vector<double> cellArea(ids.size(), 0.0);
  for (size_t i = 0; i < owner.size(); ++i) cellArea[owner[i]] += area[i];
  return makeParticles(proj, ids, cellArea, surface, totalArea);
}

}  // namespace hatch
