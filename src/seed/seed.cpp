// Particle seeding, paper section 4 "Initialization": Loop-refine the input (the
// base mesh) and take the refined vertices as particles (SeedingMode::Loop), or
// sample the input evenly and thin to a Poisson-disk set (SeedingMode::Uniform,
// the default here).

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

// Closest input-surface point of every refined vertex, queried in Morton order
// (cache-friendly BVH walks), each with the previous answer of its chunk as the hint (the
// same answers, bit for bit: TriangleIndex::closest); each query writes its own slot.
template <class Points>
detail::BigVector<SurfacePoint> projectOntoSurface(const Points& positions, const TriangleIndex& surface) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!positions.empty()) lo = hi = positions[0];
  for (const Vec3& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // (The order only affects speed; cells of 1/1024 of the extent: 30-bit keys, a cheap sort.)
  const detail::PointGrid grid(positions, std::max((hi - lo).maxCoeff(), 1e-300) / double(1 << 10));
  const auto& order = grid.order();
  detail::BigVector<SurfacePoint> out(positions.size());
  const long n = static_cast<long>(order.size()), chunk = 4096;
#pragma omp parallel for schedule(dynamic, 1) if(n >= detail::kMinParallel)
  for (long c = 0; c < (n + chunk - 1) / chunk; ++c) {
    int hint = -1;
    for (long k = c * chunk; k < std::min(n, (c + 1) * chunk); ++k) {
      out[order[k]] = surface.closest(positions[order[k]], hint);
      hint = out[order[k]].triangle;
    }
  }
  return out;
}

// A third of each incident triangle's area (on the projected positions), per vertex.
std::vector<double> vertexAreas(const std::vector<Tri>& triangles, const detail::BigVector<SurfacePoint>& proj) {
  std::vector<double> area(proj.size(), 0.0);
  for (const Tri& f : triangles) {
    const Vec3& a = proj[f[0]].position;
    const double third = (proj[f[1]].position - a).cross(proj[f[2]].position - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[f[k]] += third;
  }
  return area;
}

// n particles at rest: velocity zero, density rho0, pressure zero; the rest to fill.
ParticleSet emptyParticles(size_t n) {
  ParticleSet ps;
  ps.position.resize(n);
  ps.triangle.resize(n);
  ps.normal.resize(n);
  ps.mass.resize(n);
  ps.velocity.assign(n, Vec3::Zero());
  ps.density.assign(n, kRho0);
  ps.pressure.assign(n, 0.0);
  return ps;
}

// Particles at the projected points, in the Morton (Z-) order of cells about one
// spacing (sqrt(A / n)) wide, so that neighbours in space are neighbours in memory for
// the solver's queries; mass(i) is point i's mass.
template <class Mass>
ParticleSet particlesInMortonOrder(const detail::BigVector<SurfacePoint>& proj, const TriangleIndex& surface,
                                   double totalArea, Mass&& mass) {
  detail::BigVector<Vec3> position(proj.size());
#pragma omp parallel for schedule(static) if(static_cast<long>(proj.size()) >= detail::kMinParallel)
  for (long i = 0; i < static_cast<long>(proj.size()); ++i) position[i] = proj[i].position;
  ParticleSet ps = emptyParticles(proj.size());
  ps.spacing = std::sqrt(totalArea / double(ps.size()));
  const detail::PointGrid grid(position, std::max(ps.spacing, 1e-300));
  const auto& order = grid.order();
#pragma omp parallel for schedule(static) if(static_cast<long>(order.size()) >= detail::kMinParallel)
  for (long k = 0; k < static_cast<long>(order.size()); ++k) {
    const int i = order[k];
    ps.position[k] = proj[i].position;
    ps.triangle[k] = proj[i].triangle;
    ps.normal[k] = surface.normal(proj[i].triangle);
    ps.mass[k] = mass(i);
  }
  return ps;  // velocity, density and pressure are uniform at rest
}

}  // namespace

double poissonSpacing(double totalArea, int particles) {
  if (!(totalArea > 0.0) || particles < 1) return 0.0;
  return 2.0 * std::sqrt(totalArea / (2.0 * std::sqrt(3.0) * particles));
}

int chooseLoopLevel(const RefinedMesh& control, const SeedParams& params) {
  if (params.levels >= 0) return params.levels;
  if (params.particles < 1) throw Error(Error::Kind::Usage, "", "seeding needs at least one particle");
  // The smallest level with at least `particles` vertices, within the vertex cap.
  int level = 0;
  while (loopVertexCount(control, level) < params.particles &&
         loopVertexCount(control, level + 1) <= kMaxRefinedVertices)
    ++level;
  return level;
}

namespace {

// SeedingMode::Loop, the paper: every Loop-refined vertex, projected onto the input.
ParticleSet seedLoop(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params,
                     double totalArea) {
  const RefinedMesh control = loopControlMesh(soup);
  if (control.triangles.empty())
    throw Error(Error::Kind::Runtime, "", "seeding: the mesh has no face with non-zero area");
  const RefinedMesh refined = detail::loopRefineControl(control, chooseLoopLevel(control, params));
  const detail::BigVector<SurfacePoint> proj = projectOntoSurface(refined.positions, surface);
  const std::vector<double> area = vertexAreas(refined.triangles, proj);
  return particlesInMortonOrder(proj, surface, totalArea, [&](int i) { return kRho0 * area[i]; });
}

// SeedingMode::Uniform: even candidates drawn by area on the input's own triangles,
// thinned to a Poisson-disk set of exactly `particles`; each particle's area is A / N
// (A the input's area). Not on a Loop-refined surface projected back: on a coarse
// input the refined surface lies well inside the faces (a box's refined corners are
// rounded off), and its closest points leave the faces' far corners empty (on a
// 180-face control mesh the lower third of a box-shaped leg had no particle).
ParticleSet seedUniform(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params,
                        double totalArea) {
  if (params.particles < 1) throw Error(Error::Kind::Usage, "", "seeding needs at least one particle");
  if (params.particles > kMaxUniformParticles)
    throw Error(Error::Kind::Usage, "",
                "seeding: at most " + std::to_string(kMaxUniformParticles) + " particles in uniform mode (asked for " +
                    std::to_string(params.particles) + ")");
  const long count = static_cast<long>(std::ceil(kUniformCandidates * params.particles));
  const detail::AreaSamples cand = detail::sampleByArea(soup, count, params.seed);
  const std::vector<int> ids = detail::poissonDiskSample(cand.position, params.particles, cand.area, params.seed);
  detail::BigVector<SurfacePoint> onInput(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    const int i = ids[k];
    onInput[k].position = cand.position[i];
    onInput[k].triangle = cand.triangle[i];
  }
  const double mass = kRho0 * totalArea / double(onInput.size());
  return particlesInMortonOrder(onInput, surface, totalArea, [&](int) { return mass; });
}

}  // namespace

ParticleSet seedParticles(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params) {
  if (soup.triangles.empty()) throw Error(Error::Kind::Runtime, "", "seeding: the mesh has no faces");
  if (surface.size() != soup.triangles.size())
    throw Error(Error::Kind::Usage, "", "seeding: the TriangleIndex was not built from this mesh");
  const double totalArea = soupArea(soup);
  if (!(totalArea > 0.0)) throw Error(Error::Kind::Runtime, "", "seeding: the mesh has no face with non-zero area");
  return params.mode == SeedingMode::Loop ? seedLoop(soup, surface, params, totalArea)
                                         : seedUniform(soup, surface, params, totalArea);
}

}  // namespace hatch
