#pragma once
// The SPH pair loops (paper eqs. 3 and 5, and XSPH) in single precision, written once
// and compiled once per instruction set (pair_terms_generic.cpp, pair_terms_avx2.cpp):
// everything here lives in namespace hatch::pairs::HATCH_PAIR_ISA, so the copies never
// meet at link time, and uses only plain arithmetic and compiler builtins (no shared
// inline code whose out-of-line copy could be taken from the wrong instruction set).
//
// Same results on every instruction set and thread count, bit for bit: per-lane IEEE
// operations only (no FMA contraction: the AVX2 copy is built without -mfma), each
// particle's list cut in chunks padded to whole vectors with pairs that contribute
// exact zeros, and sums accumulated in kLanes fixed lanes, reduced in a fixed order.
//
// Scale-free single precision: offsets are in units of h, velocities in units of c,
// masses and volumes in units of rho0 h^2 and h^2, pressures as rho0 p / (c^2 rho^2);
// the dimensional factors are applied per particle, in double, by the caller
// (euler_equations.cpp, xsph.cpp). Every single-precision quantity is then of order 1
// whatever the model's size or units.

#ifndef HATCH_PAIR_ISA
#error "define HATCH_PAIR_ISA (the namespace of this instruction-set copy) before including pair_terms.h"
#endif

#include "pair_terms_api.h"

namespace hatch::pairs::HATCH_PAIR_ISA {

namespace {

constexpr int kLanes = 8;   // accumulator lanes (the same on every instruction set)
constexpr int kChunk = 64;  // pairs gathered at a time, a multiple of kLanes
static_assert(kPairSlack >= kLanes, "xsph reads up to one vector of padding past the last pair");
constexpr float kFar = 1.0e4f;  // offset (in h) of a padding pair: far outside any support

// Kernel polynomials in q = r / h (kernel.h has the double forms): W = norm poly(q),
// dW/dr = norm / h poly'(q). G = poly'(q) / q, so that grad W = norm / h G (x_ij / h).
template <int T>
inline void kernelTerms(float q, float& w, float& g) {
  if constexpr (T == kM5) {  // Morris 1996, support 2.5
    const float a = 2.5f - q < 0.0f ? 0.0f : 2.5f - q, b = 1.5f - q < 0.0f ? 0.0f : 1.5f - q,
                c = 0.5f - q < 0.0f ? 0.0f : 0.5f - q;
    const float a2 = a * a, b2 = b * b, c2 = c * c;
    w = a2 * a2 - 5.0f * (b2 * b2) + 10.0f * (c2 * c2);
    g = (-4.0f * (a2 * a) + 20.0f * (b2 * b) - 40.0f * (c2 * c)) / (q < 1e-20f ? 1e-20f : q);
  } else {  // Liu, Liu & Lam 2003, support 2: poly'(R) / R needs no division
    const float R = 2.0f < q ? 2.0f : q, t = 2.0f - R;
    w = t * t * (16.0f + R * (16.0f - 15.0f * R)) * (1.0f / 96.0f);
    g = 2.0f < q ? 0.0f : -9.0f / 4.0f + R * (19.0f / 8.0f - 5.0f / 8.0f * R);
  }
}

// Fixed-order reduction of the lanes.
inline float laneSum(const float* a) {
  return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

// Eqs. (3) and (5) for particle i, dimensionless (see pair_terms_api.h). The gather is a
// plain copy (no dependency between pairs); all arithmetic is in the vectorised loop.
template <int T>
void particleRates(const PairSources& s, long i, float* pairW, double out[4]) {
  alignas(64) double xj[kChunk], yj[kChunk], zj[kChunk];
  alignas(64) float vxj[kChunk], vyj[kChunk], vzj[kChunk], vol[kChunk], mj[kChunk], prj[kChunk], w[kChunk];
  alignas(64) float accD[kLanes] = {}, accX[kLanes] = {}, accY[kLanes] = {}, accZ[kLanes] = {};
  const double xi = s.x[i], yi = s.y[i], zi = s.z[i], invH = s.invH;
  const float ui = s.vx[i], vi = s.vy[i], wi = s.vz[i], pri = s.pr[i];
  const float nx = s.nx[i], ny = s.ny[i], nz = s.nz[i];
  const long end = s.offset[i + 1];
  for (long k0 = s.offset[i]; k0 < end; k0 += kChunk) {
    const int m = static_cast<int>(end - k0 < kChunk ? end - k0 : kChunk);
    const int padded = (m + kLanes - 1) / kLanes * kLanes;
    const int* idx = s.index + k0;
    for (int t = 0; t < m; ++t) {  // gather (AVX2's gather instructions measured no faster)
      const int j = idx[t];
      xj[t] = s.x[j]; yj[t] = s.y[j]; zj[t] = s.z[j];
      vxj[t] = s.vx[j]; vyj[t] = s.vy[j]; vzj[t] = s.vz[j];
      vol[t] = s.vol[j]; mj[t] = s.mass[j]; prj[t] = s.pr[j];
    }
    for (int t = m; t < padded; ++t) {  // padding: far away, zero mass: every term is an exact zero
      xj[t] = xi + kFar / invH; yj[t] = yi; zj[t] = zi;
      vxj[t] = vyj[t] = vzj[t] = vol[t] = mj[t] = prj[t] = 0.0f;
    }
    for (int t = 0; t < padded; ++t) {  // pair terms, vectorised
      // x_ij / h: the difference in double, then single precision.
      const float dx = static_cast<float>((xi - xj[t]) * invH), dy = static_cast<float>((yi - yj[t]) * invH),
                  dz = static_cast<float>((zi - zj[t]) * invH);
      const float dvx = ui - vxj[t], dvy = vi - vyj[t], dvz = wi - vzj[t];
      const float q = __builtin_sqrtf(dx * dx + dy * dy + dz * dz);
      float g;
      kernelTerms<T>(q, w[t], g);
      // (v_i - v_j) . P_i grad W: the tangent-plane projection P_i = I - n_i n_i^T (SPH-NOTES).
      const float dvDotX = dvx * dx + dvy * dy + dvz * dz;
      const float dvDotN = dvx * nx + dvy * ny + dvz * nz;
      const float xDotN = dx * nx + dy * ny + dz * nz;
      vol[t] = vol[t] * g * (dvDotX - dvDotN * xDotN);
      const float c = mj[t] * (pri + prj[t]) * g;  // the pressure sum is projected once, after the sum
      vxj[t] = c * dx; vyj[t] = c * dy; vzj[t] = c * dz;
    }
    for (int b = 0; b < padded; b += kLanes)
      for (int l = 0; l < kLanes; ++l) {
        accD[l] += vol[b + l]; accX[l] += vxj[b + l]; accY[l] += vyj[b + l]; accZ[l] += vzj[b + l];
      }
    __builtin_memcpy(pairW + k0, w, sizeof(float) * m);
  }
  out[0] = laneSum(accD); out[1] = laneSum(accX); out[2] = laneSum(accY); out[3] = laneSum(accZ);
}

// XSPH sum for particle i, dimensionless (see pair_terms_api.h). The padding lanes read
// the next pairs' W (pairW has kLanes floats of slack at its end) with zero mass.
void particleXsph(const PairSources& s, long i, const float* pairW, double out[3]) {
  alignas(64) float ux[kChunk], uy[kChunk], uz[kChunk], mj[kChunk], rj[kChunk];
  alignas(64) float accX[kLanes] = {}, accY[kLanes] = {}, accZ[kLanes] = {};
  const float vx = s.vx[i], vy = s.vy[i], vz = s.vz[i], rho = s.rho[i];
  const long end = s.offset[i + 1];
  for (long k0 = s.offset[i]; k0 < end; k0 += kChunk) {
    const int m = static_cast<int>(end - k0 < kChunk ? end - k0 : kChunk);
    const int padded = (m + kLanes - 1) / kLanes * kLanes;
    const int* idx = s.index + k0;
    const float* w = pairW + k0;
    for (int t = 0; t < m; ++t) {  // gather
      const int j = idx[t];
      ux[t] = s.vx[j]; uy[t] = s.vy[j]; uz[t] = s.vz[j];
      mj[t] = s.mass[j]; rj[t] = s.rho[j];
    }
    for (int t = m; t < padded; ++t) {  // padding: zero mass
      ux[t] = uy[t] = uz[t] = mj[t] = 0.0f;
      rj[t] = 1.0f;
    }
    for (int t = 0; t < padded; ++t) {  // vectorised
      const float c = mj[t] * w[t] / (rho + rj[t]);
      ux[t] = (ux[t] - vx) * c; uy[t] = (uy[t] - vy) * c; uz[t] = (uz[t] - vz) * c;
    }
    for (int b = 0; b < padded; b += kLanes)
      for (int l = 0; l < kLanes; ++l) { accX[l] += ux[b + l]; accY[l] += uy[b + l]; accZ[l] += uz[b + l]; }
  }
  out[0] = laneSum(accX); out[1] = laneSum(accY); out[2] = laneSum(accZ);
}

void rates(const PairSources& s, int kernel, long begin, long end, float* pairW, double* out) {
  for (long i = begin; i < end; ++i) {
    if (kernel == kM5)
      particleRates<kM5>(s, i, pairW, out + 4 * i);
    else
      particleRates<kLiu>(s, i, pairW, out + 4 * i);
  }
}

void xsph(const PairSources& s, long begin, long end, const float* pairW, double* out) {
  for (long i = begin; i < end; ++i) particleXsph(s, i, pairW, out + 3 * i);
}

}  // namespace

const PairLoops loops{rates, xsph};

}  // namespace hatch::pairs::HATCH_PAIR_ISA
