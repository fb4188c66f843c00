// SPH Euler equations of a weakly compressible inviscid fluid (paper section 3.1):
// continuity (3), Morris et al. 1997 equation of state (4) and the symmetric
// pressure acceleration (5) plus gravity (2). Gathered per particle: each particle
// sums over its own neighbour list and writes only its own slot.

#include "sph_internal.h"

namespace hatch {

void equationOfState(FluidState& s, double soundSpeed, double rho0) {
  const long n = static_cast<long>(s.size());
  const double c2 = soundSpeed * soundSpeed;
  s.pressure.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) s.pressure[i] = c2 * (s.density[i] - rho0);  // eq. (4)
}

void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity,
                std::vector<double>& drhoDt, std::vector<Vec3>& accel) {
  const long n = static_cast<long>(s.size());
  drhoDt.resize(n);
  accel.resize(n);
  // Per-particle factors read by every neighbour: m_j / rho_j and p_j / rho_j^2.
  std::vector<double> volume(n), pOverRho2(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    volume[i] = s.mass[i] / s.density[i];
    pOverRho2[i] = s.pressure[i] / (s.density[i] * s.density[i]);
  }
  const double support2 = kernel.support() * kernel.support();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec3 xi = s.position[i], vi = s.velocity[i], ni = s.normal[i];
    double divergence = 0.0;  // sum_j (v_i - v_j) . grad_i W_ij m_j / rho_j
    Vec3 pressureTerm = Vec3::Zero();
    for (long k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      const int j = nb.index[k];
      const Vec3 xij = xi - s.position[j];
      const double r2 = xij.squaredNorm();
      if (r2 >= support2) continue;  // the list carries a skin
      const Vec3 grad = tangentGradient(kernel, xij, std::sqrt(r2), ni);
      divergence += (vi - s.velocity[j]).dot(grad) * volume[j];
      pressureTerm += (s.mass[j] * (pOverRho2[i] + pOverRho2[j])) * grad;
    }
    drhoDt[i] = s.density[i] * divergence;  // eq. (3)
    accel[i] = gravity - pressureTerm;      // eq. (2) with eq. (5) for (1/rho) grad p
  }
}

}  // namespace hatch
