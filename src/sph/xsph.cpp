// XSPH velocity correction, Monaghan 1989 (paper, after eq. 6):
//   v_i <- v_i + eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W(x_ij, h).
// The paper writes sum_j m_j / (rho_i + rho_j) (v_j - v_i) W, which is this with
// eps = 0.5 (the default, also PySPH's and Chrono's). Jacobi style: every particle
// reads the uncorrected velocities, so the result does not depend on order or threads.
// Pair terms are computed chunk by chunk in a vectorisable loop, then summed in list order.

#include <algorithm>

#include "sph_internal.h"

namespace hatch {

namespace {

constexpr int kChunk = 64;

Vec3 correctionSum(long i, const SourceArrays& src, const NeighbourList& nb, const double* pairW) {
  alignas(64) double ux[kChunk], uy[kChunk], uz[kChunk], mj[kChunk], rj[kChunk];
  const double vx = src.vx[i], vy = src.vy[i], vz = src.vz[i], rho = src.density[i];
  double sx = 0.0, sy = 0.0, sz = 0.0;
  for (long k0 = nb.offset[i]; k0 < nb.offset[i + 1]; k0 += kChunk) {
    const int m = static_cast<int>(std::min<long>(kChunk, nb.offset[i + 1] - k0));
    const int* idx = nb.index.data() + k0;
    for (int t = 0; t < m; ++t) {  // gather
      const int j = idx[t];
      ux[t] = src.vx[j] - vx; uy[t] = src.vy[j] - vy; uz[t] = src.vz[j] - vz;
      mj[t] = src.mass[j]; rj[t] = src.density[j];
    }
    const double* w = pairW + k0;
    for (int t = 0; t < m; ++t) {  // vectorised
      const double c = 2.0 * mj[t] / (rho + rj[t]) * w[t];
      ux[t] *= c; uy[t] *= c; uz[t] *= c;
    }
    for (int t = 0; t < m; ++t) { sx += ux[t]; sy += uy[t]; sz += uz[t]; }  // list order
  }
  return Vec3(sx, sy, sz);
}

}  // namespace

void xsphCorrection(FluidState& s, const NeighbourList& nb, const std::vector<double>& pairW, double eps,
                    std::vector<Vec3>& scratch, SourceArrays& src) {
  const long n = static_cast<long>(s.size());
  if (eps == 0.0) return;
  scratch.resize(n);
  src.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    src.vx[i] = s.velocity[i].x(); src.vy[i] = s.velocity[i].y(); src.vz[i] = s.velocity[i].z();
    src.mass[i] = s.mass[i]; src.density[i] = s.density[i];
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) scratch[i] = s.velocity[i] + eps * correctionSum(i, src, nb, pairW.data());
  s.velocity.swap(scratch);
}

}  // namespace hatch
