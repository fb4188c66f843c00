#pragma once
// The direction and cross fields (paper section 4, "Velocity field on surfaces" and
// "Constructing cross field"), evaluated anywhere on the surface.
//   direction: v_tan, taken without orientation or magnitude (a direction field);
//   cross:     b = v_tan x n_T, or with NormalSource::Sph b = v_tan x n_i (eq. 7)
//              projected to the tangent plane of n_T (so it stays drawable on the
//              surface; it is then not perpendicular to v_tan where eq. 7 is
//              spurious, the paper's Figure 4a).
// The tone always uses n_T (the paper's d_i is taken with n_i^T).
// At a particle the fields are the particle's own (fieldAtParticle). Elsewhere
// (fieldAt) they come from the `neighbours` nearest particles (nanoflann kd-tree):
// the kernel-weighted structure tensor sum w_j u_j u_j^T of the particles' unit
// velocities u_j projected to the local tangent plane, whose principal eigenvector
// is the direction. The tensor is blind to the sign of u_j, so opposite-pointing
// neighbours of an unoriented field reinforce instead of cancelling. The weight is
// w_j = (1 - r_j^2 / R^2)^2 with R the distance of the (neighbours+1)-th particle
// (so the field is continuous in p), times |n . n_j| so particles across a crease
// or a thin gap count less. Coherence (lambda1 - lambda2) / (lambda1 + lambda2) in
// [0, 1] is 0 where the field is undefined (no velocity, a singularity).
// All positions and vectors are model coordinates; thread-safe (const queries).

#include <memory>
#include <utility>
#include <vector>

#include "hatch/core/types.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/core/particles.h"

namespace hatch {

class TriangleIndex;

struct FieldFrame {
  Vec3 normal = Vec3::Zero();     // unit surface normal n_T (or smoothed n_T), unoriented: tone and tangent plane
  Vec3 direction = Vec3::Zero();  // unit tangent: the hatching direction (sign arbitrary)
  Vec3 cross = Vec3::Zero();      // unit tangent: direction x normal (projected eq. 7 with Sph)
  Vec3 crossRaw = Vec3::Zero();   // unit b = v_tan x n_i as the paper draws it (= cross with n_T;
                                  // with eq. 7 it leaves the tangent plane where n_i is spurious)
  double coherence = 0.0;         // [0, 1]; 0: undefined (direction and cross are then zero)
};

// The particles nearest a point, nearest first (CrossField::neighbours): one query
// serves normalAt and fieldAt at the same point.
struct FieldNeighbours {
  static constexpr size_t kMax = 64;
  size_t count = 0;
  size_t index[kMax];
  double d2[kMax];  // squared distances
};

class CrossField {
 public:
  // Keeps copies of what it needs. With NormalSource::Sph and an empty
  // particles.sphNormal, falls back to triangle normals (usesSphNormals() is false).
  // An empty particle set is valid: every query is undefined (coherence 0).
  // smoothNormals: normalAt averages the particles' normals even with
  // NormalSource::Triangle (illustrate() smooths them in the lines style).
  CrossField(const ParticleSet& particles, const TriangleIndex& surface, NormalSource normals,
             int neighbours = 12, bool smoothNormals = false);
  ~CrossField();
  CrossField(CrossField&&) noexcept;
  CrossField& operator=(CrossField&&) noexcept;

  size_t size() const;
  bool usesSphNormals() const;

  // Unit normal n_T of particle i.
  Vec3 particleNormal(size_t i) const;
  // The particle's own fields (the paper's per-particle vectors).
  FieldFrame fieldAtParticle(size_t i) const;
  // Unit normal at surface point p lying on `triangle`: n_T, or (smoothNormals) the
  // kernel average of the particles' n_T within 60 degrees of it, sign-aligned with it.
  Vec3 normalAt(const Vec3& p, int triangle) const;
  // Interpolated fields at surface point p on `triangle`.
  FieldFrame fieldAt(const Vec3& p, int triangle) const;
  // Interpolated fields at p in the tangent plane of the given unit normal.
  FieldFrame fieldAt(const Vec3& p, const Vec3& normal) const;
  // The same two from the neighbours(p) of the same point p.
  FieldNeighbours neighbours(const Vec3& p) const;
  Vec3 normalAt(const Vec3& p, int triangle, const FieldNeighbours& near) const;
  FieldFrame fieldAt(const Vec3& p, const Vec3& normal, const FieldNeighbours& near) const;

  // What normalAt reads, for bounds on it without the k-nearest query (normal_bound.h):
  // whether it averages the particles' normals, how many particles neighbours(p) returns
  // (neighbours + 1, at most size()), the particles' positions, and the particles within
  // `radius` of p (indices and squared distances, any order).
  bool smoothsNormals() const;
  size_t neighbourCount() const;
  Vec3 particlePosition(size_t i) const;
  void particlesWithin(const Vec3& p, double radius, std::vector<std::pair<size_t, double>>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The cross direction: direction x crossNormal projected to the plane of the unit
// surfaceNormal, normalised (direction x surfaceNormal where that vanishes).
Vec3 crossDirection(const Vec3& direction, const Vec3& surfaceNormal, const Vec3& crossNormal);

// Unit tangent frame (e1, e2) of a unit normal, deterministic in n.
void tangentBasis(const Vec3& n, Vec3& e1, Vec3& e2);

}  // namespace hatch
