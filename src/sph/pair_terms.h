#pragma once
// The SPH pair loops (paper eqs. 3 and 5, and XSPH) in single precision, written once
// and compiled once per instruction set (pair_terms_generic.cpp, pair_terms_avx2.cpp):
// everything here lives in namespace hatch::detail::pairs::HATCH_PAIR_ISA, so the copies never
// meet at link time, and uses only plain arithmetic and compiler builtins (no shared
// inline code whose out-of-line copy could be taken from the wrong instruction set).
//
// Same results on every instruction set and thread count, bit for bit: per-lane IEEE
// operations only (no FMA contraction: the AVX2 copy is built without -mfma), pairs
// taken by whole blocks of kLanes consecutive particles (the lane of a pair is j's place
// in its block, so the sums do not depend on the list's skin either, but for terms below
// 1e-19 at the support's edge), sums accumulated in those lanes and reduced in a fixed order.
//
// Scale-free single precision: positions are stored relative to their block's origin (its
// first particle) in units of h, so an offset x_ij / h = (x_i - o_b) / h - (x_j - o_b) / h has
// a rounding error of ~6e-8 x (the block's span in h + |x_ij| / h) h whatever the model's
// size. The solver's blocks span at most 4 h when built (pairSlots: a new block, padded,
// where the curve order jumps) and grow only by the particles' motion, so ~1e-6 h; the
// identity layout (tests) can span far where the order jumps. Velocities in units of c,
// masses and volumes in units of rho0 h^2 and h^2, pressures as rho0 p / (c^2 rho^2);
// the dimensional factors are applied per particle, in double, by the caller
// (euler_equations.cpp). Every single-precision quantity is then of order 1
// whatever the model's size or units.

#ifndef HATCH_PAIR_ISA
#error "define HATCH_PAIR_ISA (the namespace of this instruction-set copy) before including pair_terms.h"
#endif

#include "pair_terms_api.h"

namespace hatch::detail::pairs::HATCH_PAIR_ISA {

namespace {

constexpr int kLanes = kBlockWidth;  // accumulator lanes = particles per block (the same on every instruction set)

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

// Eqs. (3) and (5) for particle i, dimensionless (see pair_terms_api.h): every particle of
// every block holding one of i's neighbours, in kLanes lanes (lane = position in the
// block). The loads are contiguous; particles of those blocks beyond the support, i itself
// and the padding add exact zeros (W = G = 0 beyond the support; x_ij = v_ij = 0 for i;
// zero mass and volume for the padding); a pair within float rounding of the support's
// edge may add a term below 1e-19 instead.
template <int T, bool kKeep>
void particleRates(const PairSources& s, long i, double out[4]) {
  alignas(64) float accD[kLanes] = {}, accX[kLanes] = {}, accY[kLanes] = {}, accZ[kLanes] = {};
  const long si = s.slot ? s.slot[i] : i;
  const double xi = s.x[si], yi = s.y[si], zi = s.z[si], invH = s.invH;
  const float ui = s.vx[si], vi = s.vy[si], wi = s.vz[si], pri = s.pr[si];
  const float nx = s.nx[si], ny = s.ny[si], nz = s.nz[si];
  for (long k = s.blockOffset[i]; k < s.blockOffset[i + 1]; ++k) {
    const long b = s.block[k], j0 = b * kLanes;
    // x_i relative to the block's origin, in h units (double, then single precision).
    const float ax = static_cast<float>((xi - s.ox[b]) * invH), ay = static_cast<float>((yi - s.oy[b]) * invH),
                az = static_cast<float>((zi - s.oz[b]) * invH);
    const float *xj = s.px + j0, *yj = s.py + j0, *zj = s.pz + j0;
    const float *vxj = s.vx + j0, *vyj = s.vy + j0, *vzj = s.vz + j0, *vol = s.vol + j0, *mj = s.mass + j0,
                *prj = s.pr + j0;
    alignas(32) float mw[kLanes];  // m_j W_ij, kept for the XSPH pass
    for (int l = 0; l < kLanes; ++l) {  // one block, vectorised
      const float dx = ax - xj[l], dy = ay - yj[l], dz = az - zj[l];  // x_ij / h
      const float dvx = ui - vxj[l], dvy = vi - vyj[l], dvz = wi - vzj[l];
      const float q = __builtin_sqrtf(dx * dx + dy * dy + dz * dz);
      float w, g;
      kernelTerms<T>(q, w, g);
      // (v_i - v_j) . P_i grad W: the tangent-plane projection P_i = I - n_i n_i^T (SPH-NOTES).
      const float dvDotX = dvx * dx + dvy * dy + dvz * dz;
      const float dvDotN = dvx * nx + dvy * ny + dvz * nz;
      const float xDotN = dx * nx + dy * ny + dz * nz;
      accD[l] += vol[l] * g * (dvDotX - dvDotN * xDotN);
      const float c = mj[l] * (pri + prj[l]) * g;  // the pressure sum is projected once, after the sum
      accX[l] += c * dx; accY[l] += c * dy; accZ[l] += c * dz;
      mw[l] = mj[l] * w;
    }
    if constexpr (kKeep)  // float stores (no memcpy, which may alias the pointers in s)
      for (int l = 0; l < kLanes; ++l) s.weights[k * kLanes + l] = mw[l];
  }
  out[0] = laneSum(accD); out[1] = laneSum(accX); out[2] = laneSum(accY); out[3] = laneSum(accZ);
}

// XSPH sum for particle i, dimensionless (see pair_terms_api.h), over the same blocks;
// m_j W_ij from s.weights (kKept), or recomputed from the unchanged positions (the very
// same bits as in particleRates).
template <int T, bool kKept>
void particleXsph(const PairSources& s, long i, double out[3]) {
  alignas(64) float accX[kLanes] = {}, accY[kLanes] = {}, accZ[kLanes] = {};
  const long si = s.slot ? s.slot[i] : i;
  const double xi = s.x[si], yi = s.y[si], zi = s.z[si], invH = s.invH;
  const float vx = s.vx[si], vy = s.vy[si], vz = s.vz[si], rho = s.rho[si];
  for (long k = s.blockOffset[i]; k < s.blockOffset[i + 1]; ++k) {
    const long b = s.block[k], j0 = b * kLanes;
    const float *vxj = s.vx + j0, *vyj = s.vy + j0, *vzj = s.vz + j0, *mj = s.mass + j0, *rj = s.rho + j0;
    [[maybe_unused]] const float* kept = s.weights + k * kLanes;
    [[maybe_unused]] const float ax = static_cast<float>((xi - s.ox[b]) * invH),
                                 ay = static_cast<float>((yi - s.oy[b]) * invH),
                                 az = static_cast<float>((zi - s.oz[b]) * invH);
    [[maybe_unused]] const float *xj = s.px + j0, *yj = s.py + j0, *zj = s.pz + j0;
#pragma GCC unroll 1  // a loop the vectoriser takes whole (unrolled first, it is left scalar)
    for (int l = 0; l < kLanes; ++l) {  // one block, vectorised
      float mw;
      if constexpr (kKept) {
        mw = kept[l];
      } else {
        const float dx = ax - xj[l], dy = ay - yj[l], dz = az - zj[l];
        const float q = __builtin_sqrtf(dx * dx + dy * dy + dz * dz);
        float w, g;
        kernelTerms<T>(q, w, g);
        mw = mj[l] * w;
      }
      const float c = mw / (rho + rj[l]);
      accX[l] += (vxj[l] - vx) * c; accY[l] += (vyj[l] - vy) * c; accZ[l] += (vzj[l] - vz) * c;
    }
  }
  out[0] = laneSum(accX); out[1] = laneSum(accY); out[2] = laneSum(accZ);
}

void rates(const PairSources& s, int kernel, long begin, long end, double* out) {
  for (long i = begin; i < end; ++i) {
    if (kernel == kM5)
      s.weights ? particleRates<kM5, true>(s, i, out + 4 * i) : particleRates<kM5, false>(s, i, out + 4 * i);
    else
      s.weights ? particleRates<kLiu, true>(s, i, out + 4 * i) : particleRates<kLiu, false>(s, i, out + 4 * i);
  }
}

void xsph(const PairSources& s, int kernel, long begin, long end, double* out) {
  for (long i = begin; i < end; ++i) {
    if (kernel == kM5)
      s.weights ? particleXsph<kM5, true>(s, i, out + 3 * i) : particleXsph<kM5, false>(s, i, out + 3 * i);
    else
      s.weights ? particleXsph<kLiu, true>(s, i, out + 3 * i) : particleXsph<kLiu, false>(s, i, out + 3 * i);
  }
}

}  // namespace

const PairLoops loops{rates, xsph};

}  // namespace hatch::detail::pairs::HATCH_PAIR_ISA
