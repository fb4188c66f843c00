#pragma once
// Private to hatch_seed: the steps seedParticles chains.

#include <vector>

#include "core/big_buffer.h"
#include "hatch/core/types.h"
#include "hatch/seed/seed.h"

namespace hatch::detail {

// Loops over fewer items run on one thread: on a busy 2-core machine every parallel
// region's barrier can cost a scheduler slice (ms), more than small loops take.
inline constexpr long kMinParallel = 32768;

// loopRefine on an already prepared control mesh (loopControlMesh). `openSubdivOnly`:
// every level through OpenSubdiv's PrimvarRefiner, never the hand-built smooth last
// level (the tests check that both give the same mesh, bit for bit).
RefinedMesh loopRefineControl(const RefinedMesh& control, int levels, bool openSubdivOnly = false);

// Weighted sample elimination, Yuksel 2015 ("Sample Elimination for Generating
// Poisson Disk Sample Sets"): removes points of `points` (model units) until
// `target` remain, always the one whose neighbours within `radius` (= 2 r_max) weigh
// most, w(d) = (1 - d/radius)^8 (no weight limiting: see the .cpp). Ties go by a
// hash of (seed, index). Returns the kept indices, ascending. All points are kept if
// target >= points.size().
std::vector<int> eliminateSamples(const BigVector<Vec3>& points, int target, double radius, unsigned seed);

// Points sampled on the triangles of a soup, evenly by area.
struct AreaSamples {
  BigVector<Vec3> position;  // model coordinates, on triangle[i] (up to rounding)
  BigVector<int> triangle;   // index into soup.triangles
  double area = 0.0;           // the soup's total triangle area (summed in triangle order)
};

// `count` independent points uniformly distributed over the total triangle area
// (a triangle by its share of the area, then a uniform point in it); zero-area
// triangles get none. Deterministic for (soup, count, seed), any
// thread count. Empty if count <= 0 or the soup has no area.
AreaSamples sampleByArea(const TriangleSoup& soup, long count, unsigned seed);

// Exactly min(target, points.size()) of `points` (indices, ascending) forming a
// Poisson-disk set: dart throwing in a seeded order at a radius calibrated (a few
// passes) to keep about 4% more than `target`, then eliminateSamples down to target.
// `area` is the sampled surface's area (model units^2).
std::vector<int> poissonDiskSample(const BigVector<Vec3>& points, int target, double area, unsigned seed);

}  // namespace hatch::detail
