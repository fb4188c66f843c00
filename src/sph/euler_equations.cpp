// SPH Euler equations of a weakly compressible inviscid fluid (paper section 3.1):
// continuity (3), Morris et al. 1997 equation of state (4) and the symmetric
// pressure acceleration (5) plus gravity (2). Gathered per particle: each particle
// sums over its own neighbour list and writes only its own slot.

#include "sph_internal.h"

namespace hatch {

namespace {

// What a particle's neighbours read, packed into one cache-friendly record.
struct Source {
  Vec3 x, v;
  double mass, volume, pOverRho2;  // m_j, m_j / rho_j, p_j / rho_j^2
};

}  // namespace

void equationOfState(FluidState& s, double soundSpeed, double rho0) {
  const long n = static_cast<long>(s.size());
  const double c2 = soundSpeed * soundSpeed;
  s.pressure.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) s.pressure[i] = c2 * (s.density[i] - rho0);  // eq. (4)
}

void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity,
                std::vector<double>& drhoDt, std::vector<Vec3>& accel, std::vector<double>& pairW) {
  const long n = static_cast<long>(s.size());
  drhoDt.resize(n);
  accel.resize(n);
  pairW.resize(nb.index.size());
  std::vector<Source> src(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    src[i] = {s.position[i], s.velocity[i], s.mass[i], s.mass[i] / s.density[i],
              s.pressure[i] / (s.density[i] * s.density[i])};
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Source& a = src[i];
    const Vec3 ni = s.normal[i];
    double divergence = 0.0;  // sum_j (v_i - v_j) . grad_i W_ij m_j / rho_j
    Vec3 pressureTerm = Vec3::Zero();
    for (long k = nb.offset[i]; k < nb.offset[i + 1]; ++k) {
      // Branch-free: pairs in the skin beyond the support add exact zeros.
      const Source& b = src[nb.index[k]];
      const Vec3 xij = a.x - b.x;
      const double r = std::sqrt(xij.squaredNorm());
      pairW[k] = kernel.value(r);
      // Tangent-plane gradient P_i (dW/dr x_ij / r) (SPH-NOTES); dW/dr(0) = 0.
      Vec3 grad = (kernel.derivative(r) / std::max(r, 1e-300)) * xij;
      grad -= grad.dot(ni) * ni;
      divergence += (a.v - b.v).dot(grad) * b.volume;
      pressureTerm += (b.mass * (a.pOverRho2 + b.pOverRho2)) * grad;
    }
    drhoDt[i] = s.density[i] * divergence;  // eq. (3)
    accel[i] = gravity - pressureTerm;      // eq. (2) with eq. (5) for (1/rho) grad p
  }
}

}  // namespace hatch
