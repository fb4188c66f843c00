#pragma once
// The interface of the single-precision SPH pair loops (pair_terms.h): plain pointers
// and numbers only, so that the copies built for different instruction sets share no
// inline code. The solver picks a copy once (pairLoops()).

namespace hatch::detail::pairs {

inline constexpr int kM5 = 0, kLiu = 1;  // kernel polynomials (KernelType::M5, KernelType::Liu)
inline constexpr int kBlockWidth = 8;     // particles per block (NeighbourList's kPairBlock)

// Per-particle inputs, scaled so that every float is of order 1 (pair_terms.h):
// x, y, z model coordinates (double), invH = 1 / h; px, py, pz block-relative positions in h
// units; vx, vy, vz = v / c; vol = m / (rho h^2);
// mass = m / (rho0 h^2); pr = rho0 p / (c^2 rho^2); rho = rho / rho0; n = n_T; every array
// padded to whole blocks of kBlockWidth with massless particles (vol = mass = pr = v = 0,
// rho = 1, any finite position); every array is indexed by slot. The blocks holding i's
// neighbours:
// block[blockOffset[i] .. blockOffset[i + 1]), ascending.
struct PairSources {
  const double *x, *y, *z;     // particle i's position
  const double *ox, *oy, *oz;  // per block b: its origin o_b (its first particle's position)
  const float *px, *py, *pz;   // (x_j - o_b) / h for j in block b
  double invH;
  const float *vx, *vy, *vz, *vol, *mass, *pr, *rho, *nx, *ny, *nz;
  const long* blockOffset;
  const int* block;
  const int* slot;  // particle i's slot in the arrays above (nullptr: slot = i)
  // mass_j W_ij by block entry and lane (weights[kBlockWidth k + l] for block[k]'s lane l):
  // written by rates, read by xsph instead of recomputing W (nullptr: not kept).
  float* weights;
};

struct PairLoops {
  // For i in [begin, end): out[4i] = sum_j vol_j G_ij (dv_ij . P_i x_ij) (the divergence of
  // eq. 3) and out[4i + 1..3] = sum_j mass_j (pr_i + pr_j) G_ij x_ij (eq. 5 before the
  // tangent-plane projection), with x_ij in h units, dv_ij in c units, G = poly'(q) / q;
  // and s.weights, when given.
  void (*rates)(const PairSources& s, int kernel, long begin, long end, double* out);
  // For i in [begin, end): out[3i..3i+2] = sum_j mass_j W_ij (v_j - v_i) / (rho_i + rho_j)
  // (XSPH, velocities in c units, W = poly(q)), mass_j W_ij read from s.weights when given
  // (the same bits as recomputed from the same positions).
  void (*xsph)(const PairSources& s, int kernel, long begin, long end, double* out);
};

// The copy for this processor (AVX-512VL, else AVX2 where the processor has it), chosen once.
const PairLoops& pairLoops();
// Each copy, for the tests: the generic one always, the AVX2 and AVX-512VL ones or nullptr.
const PairLoops& genericPairLoops();
const PairLoops* avx2PairLoops();
const PairLoops* avx512PairLoops();

namespace generic { extern const PairLoops loops; }
namespace avx2 { extern const PairLoops loops; }
namespace avx512 { extern const PairLoops loops; }

}  // namespace hatch::detail::pairs
