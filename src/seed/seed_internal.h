#pragma once
// Private to hatch_seed: the steps seedParticles chains.

#include <vector>

#include "hatch/core/types.h"
#include "hatch/seed/seed.h"

namespace hatch::detail {

// loopRefine on an already prepared control mesh (loopControlMesh).
RefinedMesh loopRefineControl(const RefinedMesh& control, int levels);

// Weighted sample elimination, Yuksel 2015 ("Sample Elimination for Generating
// Poisson Disk Sample Sets"): removes points of `points` (model units) until
// `target` remain, always the one whose neighbours within `radius` (= 2 r_max) weigh
// most, w(d) = (1 - d/radius)^8 (no weight limiting: see the .cpp). Ties go by a
// hash of (seed, index). Returns the kept indices, ascending. All points are kept if
// target >= points.size().
std::vector<int> eliminateSamples(const std::vector<Vec3>& points, int target, double radius, unsigned seed);

// For every point, the position in `kept` (indices into points) of the nearest kept
// point (Euclidean; ties: lowest position). `radius` is the grid cell (about the
// kept points' spacing). Empty `kept` gives all -1.
std::vector<int> nearestKept(const std::vector<Vec3>& points, const std::vector<int>& kept, double radius);

}  // namespace hatch::detail
