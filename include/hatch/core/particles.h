#pragma once
// Per-particle fields: what the physics hands to the illustration.
// All vectors have one entry per particle; positions are model coordinates.

#include <vector>

#include "hatch/core/types.h"

namespace hatch {

struct ParticleSet {
  std::vector<Vec3> position;   // on the surface (closest point on `triangle`)
  std::vector<Vec3> velocity;   // tangential velocity v_tan, model units per second
  std::vector<int> triangle;    // index into soup.triangles: the triangle T the particle touches
  std::vector<Vec3> normal;     // n_T: unit right-hand-rule normal of T
  std::vector<double> mass;     // rho0 x the particle's area (SPH-NOTES: surface normalisation)
  std::vector<double> density;  // rho, eq. (3)
  std::vector<double> pressure; // p, eq. (4)
  std::vector<Vec3> sphNormal;  // eq. (7), only when requested; else empty

  double spacing = 0.0;         // mean particle spacing, model units
  double smoothingLength = 0.0; // h, model units

  size_t size() const { return position.size(); }
};

}  // namespace hatch
