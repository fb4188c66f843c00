// SPH Euler equations of a weakly compressible inviscid fluid (paper section 3.1):
// continuity (3), Morris et al. 1997 equation of state (4) and the symmetric
// pressure acceleration (5) plus gravity (2). Gathered per particle: each particle
// sums over its own neighbour list and writes only its own slot.
//
// Speed: the neighbours' data are structure-of-arrays; each particle's list is cut in
// chunks whose pair terms are computed in a vectorisable loop (kernel type fixed at
// compile time), then summed in list order, so the sums are the same bit for bit as a
// plain pair-by-pair loop.

#include <algorithm>
#include <cmath>

#include "sph_internal.h"

namespace hatch {

void equationOfState(FluidState& s, double soundSpeed, double rho0) {
  const long n = static_cast<long>(s.size());
  const double c2 = soundSpeed * soundSpeed;
  s.pressure.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) s.pressure[i] = c2 * (s.density[i] - rho0);  // eq. (4)
}

namespace {

constexpr int kChunk = 64;  // pairs per vectorised chunk

// Eqs. (3) and (5) for particle i over its list, kernel type T.
template <KernelType T>
void particleRates(long i, const SourceArrays& src, const Vec3& ni, const NeighbourList& nb, const Kernel& sharedKernel,
                   double& divergence, Vec3& pressureTerm, double* pairW) {
  const Kernel kernel = sharedKernel;  // a local copy: its constants cannot alias the pairW stores
  alignas(64) double dx[kChunk], dy[kChunk], dz[kChunk], dvx[kChunk], dvy[kChunk], dvz[kChunk];
  alignas(64) double vol[kChunk], pj[kChunk], mj[kChunk];
  const double xi = src.x[i], yi = src.y[i], zi = src.z[i], ui = src.vx[i], vi = src.vy[i], wi = src.vz[i];
  const double pi = src.pOverRho2[i], nx = ni.x(), ny = ni.y(), nz = ni.z();
  double div = 0.0, px = 0.0, py = 0.0, pz = 0.0;
  for (long k0 = nb.offset[i]; k0 < nb.offset[i + 1]; k0 += kChunk) {
    const int m = static_cast<int>(std::min<long>(kChunk, nb.offset[i + 1] - k0));
    const int* idx = nb.index.data() + k0;
    for (int t = 0; t < m; ++t) {  // gather
      const int j = idx[t];
      dx[t] = xi - src.x[j]; dy[t] = yi - src.y[j]; dz[t] = zi - src.z[j];
      dvx[t] = ui - src.vx[j]; dvy[t] = vi - src.vy[j]; dvz[t] = wi - src.vz[j];
      vol[t] = src.volume[j]; pj[t] = src.pOverRho2[j]; mj[t] = src.mass[j];
    }
    double* w = pairW + k0;
    for (int t = 0; t < m; ++t) {  // pair terms, vectorised; overwrites the chunk arrays
      // Branch-free: pairs in the skin beyond the support add exact zeros.
      const double r = std::sqrt(dx[t] * dx[t] + dy[t] * dy[t] + dz[t] * dz[t]);
      w[t] = kernel.valueOf<T>(r);
      // Tangent-plane gradient P_i (dW/dr x_ij / r) (SPH-NOTES); dW/dr(0) = 0.
      const double f = kernel.derivativeOf<T>(r) / (r < 1e-300 ? 1e-300 : r);  // std::max(r, 1e-300)
      double gx = f * dx[t], gy = f * dy[t], gz = f * dz[t];
      const double gn = gx * nx + gy * ny + gz * nz;
      gx -= gn * nx; gy -= gn * ny; gz -= gn * nz;
      vol[t] = (dvx[t] * gx + dvy[t] * gy + dvz[t] * gz) * vol[t];  // (v_i - v_j) . grad W m_j / rho_j
      const double c = mj[t] * (pi + pj[t]);
      dx[t] = c * gx; dy[t] = c * gy; dz[t] = c * gz;
    }
    for (int t = 0; t < m; ++t) {  // sums in list order
      div += vol[t];
      px += dx[t]; py += dy[t]; pz += dz[t];
    }
  }
  divergence = div;
  pressureTerm = Vec3(px, py, pz);
}

template <KernelType T>
void allRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity,
              const SourceArrays& src, std::vector<double>& drhoDt, std::vector<Vec3>& accel, std::vector<double>& pairW) {
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    double divergence;  // sum_j (v_i - v_j) . grad_i W_ij m_j / rho_j
    Vec3 pressureTerm;
    particleRates<T>(i, src, s.normal[i], nb, kernel, divergence, pressureTerm, pairW.data());
    drhoDt[i] = s.density[i] * divergence;  // eq. (3)
    accel[i] = gravity - pressureTerm;      // eq. (2) with eq. (5) for (1/rho) grad p
  }
}

}  // namespace

void SourceArrays::resize(size_t n) {
  for (std::vector<double>* a : {&x, &y, &z, &vx, &vy, &vz, &mass, &volume, &pOverRho2, &density}) a->resize(n);
}

void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity,
                std::vector<double>& drhoDt, std::vector<Vec3>& accel, std::vector<double>& pairW,
                SourceArrays& src) {
  const long n = static_cast<long>(s.size());
  drhoDt.resize(n);
  accel.resize(n);
  pairW.resize(nb.index.size());
  src.resize(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    src.x[i] = s.position[i].x(); src.y[i] = s.position[i].y(); src.z[i] = s.position[i].z();
    src.vx[i] = s.velocity[i].x(); src.vy[i] = s.velocity[i].y(); src.vz[i] = s.velocity[i].z();
    src.mass[i] = s.mass[i];
    src.volume[i] = s.mass[i] / s.density[i];
    src.pOverRho2[i] = s.pressure[i] / (s.density[i] * s.density[i]);
  }
  if (kernel.type() == KernelType::M5)
    allRates<KernelType::M5>(s, nb, kernel, gravity, src, drhoDt, accel, pairW);
  else
    allRates<KernelType::Liu>(s, nb, kernel, gravity, src, drhoDt, accel, pairW);
}

}  // namespace hatch
