// Direction and cross fields: paper section 4, "Constructing cross field"
// (b_i = v_i^tan x n_i^T; eq. 7 for the SPH normal), interpolated between particles
// by a structure-tensor average (see cross_field.h).
#include "hatch/illustrate/cross_field.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include <nanoflann.hpp>

#include "geometry/point_cloud.h"
#include "hatch/geometry/triangle_index.h"

namespace hatch {
namespace {

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, detail::PointCloud>, detail::PointCloud, 3, size_t>;

constexpr int kMaxNeighbours = static_cast<int>(FieldNeighbours::kMax);

// Unit velocity direction, or zero for a (numerically) resting particle.
Vec3 unitOrZero(const Vec3& v) {
  const double len = v.norm();
  return len > 1e-300 && std::isfinite(len) ? Vec3(v / len) : Vec3::Zero();
}

}  // namespace

Vec3 crossDirection(const Vec3& direction, const Vec3& surfaceNormal, const Vec3& crossNormal) {
  Vec3 b = direction.cross(crossNormal);  // b_i = v_i^tan x n_i
  b -= b.dot(surfaceNormal) * surfaceNormal;
  if (b.norm() < 1e-6) b = direction.cross(surfaceNormal);  // n_i (nearly) along v_tan
  return b.normalized();
}

void tangentBasis(const Vec3& n, Vec3& e1, Vec3& e2) {
  // Duff et al. 2017, "Building an orthonormal basis, revisited".
  const double s = n.z() >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (s + n.z());
  const double b = n.x() * n.y() * a;
  e1 = Vec3(1.0 + s * n.x() * n.x() * a, s * b, -s * n.x());
  e2 = Vec3(b, s + n.y() * n.y() * a, -n.y());
}

struct CrossField::Impl {
  std::vector<Vec3> points;        // particle positions (Impl never moves: the cloud refers to them)
  detail::PointCloud cloud{points};
  std::vector<Vec3> unitVelocity;  // v_tan / |v_tan|
  std::vector<Vec3> normal;        // unit n_T
  std::vector<Vec3> sphNormal;     // unit eq. (7), sign-aligned with n_T (only with NormalSource::Sph)
  const TriangleIndex* surface = nullptr;
  bool sph = false;
  bool smooth = false;
  int neighbours = 12;
  std::unique_ptr<KdTree> tree;

  // Indices and squared distances of the k+1 nearest particles (k+1 sets the radius).
  size_t nearest(const Vec3& p, size_t* idx, double* d2) const {
    const size_t k = std::min<size_t>(static_cast<size_t>(neighbours) + 1, cloud.points.size());
    if (k == 0) return 0;
    const double q[3] = {p.x(), p.y(), p.z()};
    return tree->knnSearch(q, k, idx, d2);
  }
};

CrossField::CrossField(const ParticleSet& particles, const TriangleIndex& surface, NormalSource normals,
                       int neighbours, bool smoothNormals)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.surface = &surface;
  m.neighbours = std::clamp(neighbours, 1, kMaxNeighbours - 1);
  const size_t n = particles.size();
  m.sph = normals == NormalSource::Sph && particles.sphNormal.size() == n && n > 0;
  m.smooth = smoothNormals;
  m.points = particles.position;
  m.unitVelocity.resize(n);
  m.normal.resize(n);
  for (size_t i = 0; i < n; ++i) {
    m.unitVelocity[i] = i < particles.velocity.size() ? unitOrZero(particles.velocity[i]) : Vec3::Zero();
    Vec3 nt = i < particles.normal.size() ? particles.normal[i] : Vec3::Zero();
    if (nt.squaredNorm() == 0.0 && i < particles.triangle.size() && particles.triangle[i] >= 0)
      nt = surface.normal(particles.triangle[i]);
    nt = unitOrZero(nt);
    m.normal[i] = nt;
    if (m.sph) {  // eq. (7), its sign made to agree with n_T (the sign carries no meaning here)
      const Vec3 ns = unitOrZero(particles.sphNormal[i]);
      m.sphNormal.push_back(ns.dot(nt) < 0.0 ? Vec3(-ns) : ns);
    }
  }
  m.tree = std::make_unique<KdTree>(3, m.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  m.tree->buildIndex();
}

CrossField::~CrossField() = default;
CrossField::CrossField(CrossField&&) noexcept = default;
CrossField& CrossField::operator=(CrossField&&) noexcept = default;

size_t CrossField::size() const { return impl_->cloud.points.size(); }
bool CrossField::usesSphNormals() const { return impl_->sph; }
Vec3 CrossField::particleNormal(size_t i) const { return impl_->normal[i]; }

FieldFrame CrossField::fieldAtParticle(size_t i) const {
  FieldFrame f;
  f.normal = impl_->normal[i];
  Vec3 u = impl_->unitVelocity[i];
  u -= u.dot(f.normal) * f.normal;  // v_tan: tangential to the normal actually used
  const double len = u.norm();
  if (!(len > 1e-9)) return f;
  f.direction = u / len;
  const Vec3 ni = impl_->sph ? impl_->sphNormal[i] : f.normal;
  f.cross = crossDirection(f.direction, f.normal, ni);
  const Vec3 raw = f.direction.cross(ni);  // b_i = v_i^tan x n_i
  f.crossRaw = raw.norm() > 1e-6 ? Vec3(raw.normalized()) : f.cross;
  f.coherence = 1.0;
  return f;
}

bool CrossField::smoothsNormals() const { return impl_->smooth; }
size_t CrossField::neighbourCount() const {
  return std::min<size_t>(static_cast<size_t>(impl_->neighbours) + 1, impl_->cloud.points.size());
}
Vec3 CrossField::particlePosition(size_t i) const { return impl_->points[i]; }

void CrossField::particlesWithin(const Vec3& p, double radius, std::vector<std::pair<size_t, double>>& out) const {
  out.clear();
  if (impl_->cloud.points.empty()) return;
  const double q[3] = {p.x(), p.y(), p.z()};
  nanoflann::SearchParams params;
  params.sorted = false;
  impl_->tree->radiusSearch(q, radius * radius, out, params);
}

FieldNeighbours CrossField::neighbours(const Vec3& p) const {
  FieldNeighbours near;
  near.count = impl_->nearest(p, near.index, near.d2);
  return near;
}

Vec3 CrossField::normalAt(const Vec3& p, int triangle) const {
  const Impl& m = *impl_;
  if (!m.smooth && triangle >= 0 && m.surface->normal(triangle).squaredNorm() > 0.0)
    return m.surface->normal(triangle);
  return normalAt(p, triangle, neighbours(p));
}

Vec3 CrossField::normalAt(const Vec3&, int triangle, const FieldNeighbours& near) const {
  const Impl& m = *impl_;
  const Vec3 nt = triangle >= 0 ? m.surface->normal(triangle) : Vec3::Zero();
  if (!m.smooth && nt.squaredNorm() > 0.0) return nt;
  // Sign-aligned kernel average of the particle normals (also the fallback on a degenerate triangle).
  const size_t* idx = near.index;
  const double* d2 = near.d2;
  const size_t k = near.count;
  if (k == 0) return nt;
  const double r2 = std::max(d2[k - 1], 1e-300);
  const Vec3 ref = nt.squaredNorm() > 0.0 ? nt : m.normal[idx[0]];
  Vec3 sum = Vec3::Zero();
  for (size_t j = 0; j + 1 < k || j == 0; ++j) {
    const Vec3& nj = m.normal[idx[j]];
    const double agree = std::max(0.0, 2.0 * std::abs(nj.dot(ref)) - 1.0);  // 0 beyond 60 degrees
    const double w = std::pow(1.0 - std::min(d2[j] / r2, 1.0), 2) * agree + (j == 0 ? 1e-12 : 0.0);
    sum += (nj.dot(ref) < 0.0 ? -w : w) * nj;
  }
  return sum.squaredNorm() > 0.0 ? Vec3(sum.normalized()) : ref;
}

FieldFrame CrossField::fieldAt(const Vec3& p, int triangle) const {
  const FieldNeighbours near = neighbours(p);
  return fieldAt(p, normalAt(p, triangle, near), near);
}

FieldFrame CrossField::fieldAt(const Vec3& p, const Vec3& normal) const {
  return fieldAt(p, normal, neighbours(p));
}

FieldFrame CrossField::fieldAt(const Vec3& p, const Vec3& normal, const FieldNeighbours& near) const {
  const Impl& m = *impl_;
  FieldFrame f;
  f.normal = normal;
  const size_t* idx = near.index;
  const double* d2 = near.d2;
  const size_t k = near.count;
  if (k == 0 || normal.squaredNorm() == 0.0) return f;
  Vec3 e1, e2;
  tangentBasis(normal, e1, e2);
  const double r2 = std::max(d2[k - 1], 1e-300), r = std::sqrt(r2);
  // Structure tensor of the projected unit velocities in the (e1, e2) basis.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (size_t j = 0; j + 1 < k || (k == 1 && j == 0); ++j) {
    const size_t i = idx[j];
    const Vec3& u = m.unitVelocity[i];
    const double offPlane = std::abs((m.cloud.points[i] - p).dot(normal)) / r;
    double w = std::pow(1.0 - std::min(d2[j] / r2, 1.0), 2) * std::abs(m.normal[i].dot(normal));
    w *= std::max(0.0, 1.0 - 2.0 * offPlane);  // a neighbour far off the tangent plane is another sheet
    if (k == 1) w = 1.0;
    const double a = u.dot(e1), b = u.dot(e2);
    sxx += w * a * a;
    sxy += w * a * b;
    syy += w * b * b;
  }
  const double trace = sxx + syy;
  if (!(trace > 1e-300)) return f;
  const double diff = sxx - syy;
  f.coherence = std::min(1.0, std::sqrt(diff * diff + 4.0 * sxy * sxy) / trace);
  const double angle = 0.5 * std::atan2(2.0 * sxy, diff);  // principal eigenvector
  f.direction = (std::cos(angle) * e1 + std::sin(angle) * e2).normalized();
  if (!m.sph) {
    f.cross = f.direction.cross(normal).normalized();  // b = v_tan x n_T
    f.crossRaw = f.cross;
    return f;
  }
  // Eq. (7) normals: their sign-aligned kernel average at p.
  Vec3 ns = Vec3::Zero();
  for (size_t j = 0; j + 1 < k || (k == 1 && j == 0); ++j) {
    const Vec3& nj = m.sphNormal[idx[j]];
    const double w = std::pow(1.0 - std::min(d2[j] / r2, 1.0), 2) + (j == 0 ? 1e-12 : 0.0);
    ns += (nj.dot(normal) < 0.0 ? -w : w) * nj;
  }
  f.cross = crossDirection(f.direction, normal, ns);
  const Vec3 raw = f.direction.cross(ns);
  f.crossRaw = raw.norm() > 1e-6 ? Vec3(raw.normalized()) : f.cross;
  return f;
}

}  // namespace hatch
