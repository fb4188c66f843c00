// Baseline direction field without simulation: gravity projected on the tangent
// plane of the triangle each particle touches, g - (g.n_T) n_T (SPH-NOTES: "the
// honest baseline to measure the SPH field against").

#include "hatch/core/error.h"
#include "hatch/sph/solver.h"

namespace hatch {

void computeProjectedGravityField(ParticleSet& particles, const Vec3& gravityDirection) {
  const long n = static_cast<long>(particles.size());
  if (particles.normal.size() != particles.position.size())
    throw Error(Error::Kind::Usage, "", "computeProjectedGravityField: particles need one normal each");
  particles.velocity.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3& nT = particles.normal[i];
    particles.velocity[i] = gravityDirection - gravityDirection.dot(nT) * nT;
  }
}

}  // namespace hatch
