// XSPH velocity correction, Monaghan 1989 (paper, after eq. 6):
//   v_i <- v_i + eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W(x_ij, h).
// The paper writes sum_j m_j / (rho_i + rho_j) (v_j - v_i) W, which is this with
// eps = 0.5 (the default, also PySPH's and Chrono's). Jacobi style: every particle
// reads the uncorrected velocities, so the result does not depend on order or threads.

#include "sph_internal.h"

namespace hatch {

void xsphCorrection(FluidState& s, const NeighbourList& nb, const Kernel& kernel, double eps,
                    std::vector<Vec3>& scratch) {
  const long n = static_cast<long>(s.size());
  scratch.resize(n);
  if (eps == 0.0) return;
  const double support2 = kernel.support() * kernel.support();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3 xi = s.position[i], vi = s.velocity[i];
    const double rhoi = s.density[i];
    Vec3 sum = Vec3::Zero();
    for (long k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      const int j = nb.index[k];
      const double r2 = (xi - s.position[j]).squaredNorm();
      if (r2 >= support2) continue;
      const double w = kernel.value(std::sqrt(r2));
      sum += (2.0 * s.mass[j] / (rhoi + s.density[j]) * w) * (s.velocity[j] - vi);
    }
    scratch[i] = vi + eps * sum;
  }
  s.velocity.swap(scratch);
}

}  // namespace hatch
