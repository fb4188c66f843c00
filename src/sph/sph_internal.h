#pragma once
// Internal pieces of the SPH solver (not part of the public contract).
// All arrays are indexed by the solver's internal particle order (Hilbert-curve order of
// the initial positions), one slot per particle; every parallel loop writes only
// its own slot, so results do not depend on the thread count.

#include <memory>
#include <vector>

#include "core/big_buffer.h"
#include "hatch/core/types.h"
#include "hatch/sph/kernel.h"
#include "pair_terms_api.h"

namespace hatch {
class SurfaceTracker;
}  // namespace hatch::detail

namespace hatch::detail {

// Compressed neighbour lists: the neighbours of particle i (itself excluded, in
// increasing index order) are index[offset[i] .. offset[i+1]).
// The same pairs by aligned blocks of kPairBlock slots: particle j sits in slot slotOf[j]
// (pairSlots), block b holds slots kPairBlock b .. kPairBlock b + kPairBlock - 1, and
// particle i's neighbours lie in blocks block[blockOffset[i] .. blockOffset[i + 1]), each
// listed once, ascending. The pair loops evaluate whole blocks with contiguous loads
// (pair_terms.h).
inline constexpr int kPairBlock = 8;
struct NeighbourList {  // (huge-page arrays: big_buffer.h)
  detail::BigVector<long> offset;  // size N + 1
  detail::BigVector<int> index;
  detail::BigVector<long> blockOffset;  // size N + 1
  detail::BigVector<int> block;
  double radius = 0.0;       // search radius used, model units
  size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
};

// Permutation sorting the points along a Hilbert curve (geometry/morton.h) of their bounding
// box; ties keep index order. order[k] = original index of the k-th point.
std::vector<int> hilbertOrder(const std::vector<Vec3>& points);

// All pairs closer than `radius` (model units) through a nanoflann kd-tree, queried
// in index order (curve order once the points are sorted), and their blocks for the slot
// map `slotOf` (empty: slot = index).
NeighbourList findNeighbours(const std::vector<Vec3>& points, double radius, const std::vector<int>& slotOf = {});
// The same into `list`, reusing its storage and the workspace's (no allocation once both
// have grown to the size of the lists); without `withIndex`, list.index is left empty (the
// offsets still count each point's neighbours: the pair loops need only the blocks).
class NeighbourWorkspace {
 public:
  NeighbourWorkspace();
  ~NeighbourWorkspace();
 private:
  struct Blocks;
  std::unique_ptr<Blocks> blocks_;
  friend void findNeighbours(const std::vector<Vec3>&, double, const std::vector<int>&, NeighbourList&,
                             NeighbourWorkspace&, bool);
};
void findNeighbours(const std::vector<Vec3>& points, double radius, const std::vector<int>& slotOf,
                    NeighbourList& list, NeighbourWorkspace& workspace, bool withIndex);

// Slots for the pair loops' blocks: consecutive points share a block of kPairBlock slots
// while they stay within `span` (model units, max norm) of the block's first point; a
// point farther away starts a new block, the rest of the old one is padding. Returns
// slotOf (ascending); the slot count is slotOf.back() + 1 rounded up to whole blocks.
std::vector<int> pairSlots(const std::vector<Vec3>& points, double span);

// The fluid state the step functions read and write.
struct FluidState {
  std::vector<Vec3> position, velocity, normal;
  std::vector<int> triangle;
  std::vector<double> mass, density, pressure;
  size_t size() const { return position.size(); }
};

// Eq. (4): p_i = c^2 (rho_i - rho0), for one particle (c2 = c^2) and for all.
inline double pressureOf(double rho, double c2, double rho0) { return c2 * (rho - rho0); }
void equationOfState(FluidState& s, double soundSpeed, double rho0);

// Workspace of the pair loops (pair_terms.h): the particles scaled to single precision
// (positions relative to their block's origin) and the per-particle sums.
struct PairWorkspace {  // (huge-page arrays: big_buffer.h)
  std::vector<int> slotOf;  // particle -> slot (empty: slot = particle); fixed once used
  detail::BigVector<double> x, y, z;  // padded to whole blocks with massless particles
  detail::BigVector<double> ox, oy, oz;  // block origins
  detail::BigVector<float> px, py, pz, vx, vy, vz, vol, mass, pr, rho, nx, ny, nz;
  detail::BigVector<float> ux, uy, uz, urho;  // v / c and rho / rho0 after the Euler update, for XSPH
  std::vector<long> firstOf;  // per block, its first particle; then the particle count
  detail::BigVector<double> sums;
  detail::BigVector<float> weights;  // m_j W_ij per block entry and lane, from eulerRates for xsphCorrection
  bool weightsReady = false;   // weights hold this list's and these positions' values
  bool velocitiesScaled = false;  // ux, uy, uz, urho hold the state's (eulerUpdate), for xsphCorrection
};

// The force passes by parts, for a step in one parallel region (SphSolver::step): set up once
// (preparePairs, serially), then scaleBlock for every pair block, ratesRange and updateRange,
// xsphRange for ranges of particles, on any thread. Each pass reads what the one before wrote
// for other particles, so the passes are separated by barriers; within one, any split of the
// ranges gives the same bits. eulerRates, eulerUpdate and xsphCorrection below are the same
// passes, one call each.
inline constexpr long kPassChunk = 128;  // particles per range of the force passes
struct PairPass {
  pairs::PairSources rates, xsph;  // the sources of each pass (XSPH: the updated velocities)
  const pairs::PairLoops* loops = nullptr;
  int kernel = pairs::kM5;
  double h = 1, c = 1, rho0 = 1, divScale = 0, pressureScale = 0, xsphScale = 0;
  long blocks = 0;  // pair blocks
};
PairPass preparePairs(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, double c, double rho0,
                      PairWorkspace& ws, const pairs::PairLoops* loops = nullptr);
void scaleBlock(const FluidState& s, const PairPass& p, PairWorkspace& ws, long block);
// Eqs. (3) and (5) plus gravity for particles [i0, i1) (eulerRates).
void ratesRange(const FluidState& s, const PairPass& p, const Vec3& gravity, long i0, long i1,
                std::vector<double>& drhoDt, std::vector<Vec3>& accel, PairWorkspace& ws);
// The explicit Euler update of [i0, i1) (eulerUpdate), scaling into `forXsph` unless nullptr.
void updateRange(FluidState& s, double dt, const std::vector<double>& drhoDt, const std::vector<Vec3>& accel,
                 double c, double rho0, PairWorkspace* forXsph, long i0, long i1);
// XSPH with epsilon `eps` for [i0, i1) (xsphCorrection after updateRange with forXsph).
void xsphRange(FluidState& s, const PairPass& p, double eps, long i0, long i1, PairWorkspace& ws);

// Eq. (3) into drhoDt and eq. (5) plus gravity into accel, from the state at time t
// (c: the sound speed, velocities are scaled by it); leaves the scaled positions in `ws`
// for XSPH (same positions). `loops`: a copy of the pair loops (tests); nullptr for the one fit for this processor.
void eulerRates(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, const Vec3& gravity, double c,
                double rho0, std::vector<double>& drhoDt, std::vector<Vec3>& accel, PairWorkspace& ws,
                const detail::pairs::PairLoops* loops = nullptr);

// Explicit Euler for eqs. (3) and (6): rho += dt drho/dt, v += dt a; with forXsph, the XSPH
// pass's scaled velocities and densities are written on the way (after eulerRates on the
// same `ws`, for an xsphCorrection right after).
void eulerUpdate(FluidState& s, double dt, const std::vector<double>& drhoDt, const std::vector<Vec3>& accel,
                 double c, double rho0, bool forXsph, PairWorkspace& ws);

// XSPH velocity correction (paper, after eq. 6) with epsilon `eps`, on the positions
// eulerRates left in `ws` (unchanged since) and the updated velocities and densities;
// with the kernel values eulerRates kept (ws.weightsReady), else recomputed: the same bits.
void xsphCorrection(FluidState& s, const NeighbourList& nb, const Kernel& kernel, double c, double rho0, double eps,
                    PairWorkspace& ws, const detail::pairs::PairLoops* loops = nullptr);

// Collision (paper section 4): each particle is put back at its closest point on
// the triangles, gets that triangle and its normal n_T, and keeps only
// v - (v.n_T) n_T. A degenerate triangle (zero normal) keeps the previous normal.
// `surface` has one slot per particle.
void collide(FluidState& s, SurfaceTracker& surface);
// The same for particles [i0, i1) (s.normal and s.triangle already sized).
void collideRange(FluidState& s, SurfaceTracker& surface, long i0, long i1);

// Eq. (7): n_i = sum_j grad_i W(x_ij) m_j / rho_j (full 3D gradient, 1/length).
void sphNormal(const FluidState& s, const NeighbourList& nb, const Kernel& kernel, std::vector<Vec3>& out);

}  // namespace hatch::detail
