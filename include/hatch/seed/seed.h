#pragma once
// Particle seeding (paper section 4, "Initialization"): Loop subdivision of the
// input through OpenSubdiv Far, then (by default) thinning to an even,
// Poisson-disk spacing so the particle density does not follow the input's
// triangle density.

#include "hatch/core/types.h"
#include "hatch/sph/particles.h"

namespace hatch {

class TriangleIndex;

enum class SeedingMode {
  Loop,     // the paper: every vertex of the Loop-refined mesh is a particle
  Uniform,  // Loop-refine, then thin to an even Poisson-disk spacing (default)
};

struct SeedParams {
  SeedingMode mode = SeedingMode::Uniform;
  int particles = 15000;  // target particle count (the paper's typical count)
  int levels = -1;        // >= 0 forces this Loop level; < 0 picks it from `particles`
  double weldTolerance = 1e-6;  // relative to the bounding-box diagonal, for topology only
  unsigned seed = 1;      // for any randomised step; output is a pure function of it
};

// Returns particles with position (projected onto the input surface), triangle,
// normal, mass (rho0 = 1 x area; the solver rescales), spacing and velocity zero.
// Throws Error(Runtime) if the soup has no faces.
ParticleSet seedParticles(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params);

}  // namespace hatch
