// XSPH velocity correction, Monaghan 1989 (paper, after eq. 6):
//   v_i <- v_i + eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W(x_ij, h).
// The paper writes sum_j m_j / (rho_i + rho_j) (v_j - v_i) W, which is this with
// eps = 0.5 (the default, also PySPH's and Chrono's). Jacobi style: every particle
// reads the uncorrected velocities, so the result does not depend on order or threads.

#include "sph_internal.h"

namespace hatch {

namespace {

struct Source {
  Vec3 v;
  double mass, density;
};

}  // namespace

void xsphCorrection(FluidState& s, const NeighbourList& nb, const std::vector<double>& pairW, double eps,
                    std::vector<Vec3>& scratch) {
  const long n = static_cast<long>(s.size());
  if (eps == 0.0) return;
  scratch.resize(n);
  std::vector<Source> src(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) src[i] = {s.velocity[i], s.mass[i], s.density[i]};
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Source& a = src[i];
    Vec3 sum = Vec3::Zero();
    for (long k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      const Source& b = src[nb.index[k]];
      sum += (2.0 * b.mass / (a.density + b.density) * pairW[k]) * (b.v - a.v);
    }
    scratch[i] = a.v + eps * sum;
  }
  s.velocity.swap(scratch);
}

}  // namespace hatch
