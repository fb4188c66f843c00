#pragma once
// Benchmark inputs: an icosphere surface and N particles on it from a spherical
// Fibonacci lattice (even spacing, mass = area / N, for rho0 = 1), so every size of
// the paper's Table 1 and beyond can be generated without the seeding stage.

#include "hatch/core/types.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/core/particles.h"

namespace hatch::bench {

// Unit icosphere, `level` midpoint subdivisions (20 x 4^level triangles).
TriangleSoup icosphere(int level);
// n particles on the unit sphere, projected onto `surface` (triangle, normal set).
ParticleSet fibonacciParticles(long n, const TriangleIndex& surface);
// Peak resident set size of the process so far, MB (getrusage ru_maxrss).
double peakRssMb();

}  // namespace hatch::bench
