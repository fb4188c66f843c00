// SPH surface normal of Mueller et al. 2003 (paper eq. 7): n_i = sum_j grad_i W(x_ij) m_j / rho_j,
// the gradient of the colour field. On a sheet of particles it is a curvature-like
// quantity (it points to the concave side and vanishes on flat parts), which is why the
// paper replaces it with the triangle normal n_T; it is offered for comparison only.

#include "sph_internal.h"

namespace hatch::detail {

void sphNormal(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, std::vector<Vec3>& out) {
  const long n = static_cast<long>(s.size());
  out.assign(n, Vec3::Zero());
  const double support2 = kernel.support() * kernel.support();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 sum = Vec3::Zero();
    for (long k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      const int j = nb.index[k];
      const Vec3 xij = s.position[i] - s.position[j];
      if (xij.squaredNorm() >= support2) continue;
      sum += (s.mass[j] / s.density[j]) * kernel.gradient(xij);
    }
    out[i] = sum;
  }
}

}  // namespace hatch::detail
