#pragma once
// Particle seeding (paper section 4, "Initialization"): either every vertex of the
// input's Loop subdivision through OpenSubdiv Far (Loop mode, the paper) or (by
// default) an even, Poisson-disk thinning of points drawn on the input's own
// triangles, so the particle density does not follow the input's triangle density.

#include <vector>

#include "hatch/core/types.h"
#include "hatch/core/particles.h"

namespace hatch {

class TriangleIndex;

enum class SeedingMode {
  Loop,     // the paper: every vertex of the Loop-refined mesh is a particle
  Uniform,  // sample the input evenly by area, thin to a Poisson-disk set (default)
};

// No Loop level is chosen (or accepted when forced) whose refined vertex count would
// exceed kMaxRefinedVertices (about 1 GB of working memory at the cap).
inline constexpr long kMaxRefinedVertices = 8'000'000;
// Uniform mode draws kUniformCandidates x particles candidates before thinning, and
// accepts at most kMaxUniformParticles (about 1.5 GB of working memory at the cap).
inline constexpr double kUniformCandidates = 3.0;
inline constexpr int kMaxUniformParticles = 5'000'000;

struct SeedParams {
  SeedingMode mode = SeedingMode::Uniform;
  int particles = 15000;  // target particle count (the paper's typical count)
  int levels = -1;        // Loop mode: >= 0 forces this Loop level; < 0 picks it from `particles`
  unsigned seed = 1;      // for any randomised step; output is a pure function of it
};

// A Loop-refined mesh: positions in model coordinates (NOT projected onto the
// input; Loop smoothing moves them inwards on convex parts), triangles indexing them.
struct RefinedMesh {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
};

// The coarse topology fed to OpenSubdiv: the soup welded with weldForTopology (mesh/weld.h),
// triangles with a repeated (welded) corner or zero area removed, unreferenced vertices
// dropped. Empty if no face survives.
RefinedMesh loopControlMesh(const TriangleSoup& soup);

// `levels` uniform Loop subdivision steps (OpenSubdiv Far, SCHEME_LOOP, boundary
// VTX_BOUNDARY_EDGE_AND_CORNER, non-manifold edges kept sharp) of
// loopControlMesh(soup). Level 0 returns the control mesh. Each level
// gives V' = V + E and F' = 4F. Throws Error(Usage) if levels < 0 or the refined
// vertex count would exceed kMaxRefinedVertices, Error(Runtime) if no face survives or
// OpenSubdiv rejects the topology.
RefinedMesh loopRefine(const TriangleSoup& soup, int levels);

// Vertex count after `levels` Loop steps of a control mesh (exact: V, E, F recurrence).
long loopVertexCount(const RefinedMesh& control, int levels);

// The Loop level of Loop mode: params.levels if >= 0, else the smallest level with at
// least params.particles vertices (the largest under kMaxRefinedVertices if none is).
// Throws Error(Usage) if particles < 1 with levels < 0.
int chooseLoopLevel(const RefinedMesh& control, const SeedParams& params);

// The Poisson-disk spacing scale of N points on area A (Yuksel 2015, 2D r_max):
// d = 2 r_max = 2 sqrt(A / (2 sqrt(3) N)), the neighbour distance of N points in a
// hexagonal packing. Uniform mode's particles end up with mean nearest-neighbour
// distance about 0.71 d and none closer than about 0.58 d (measured, seed_test).
// Model units; 0 if A <= 0 or N < 1.
double poissonSpacing(double totalArea, int particles);

// Returns particles with position (on the input surface, model coordinates), triangle
// (index into soup.triangles), normal (surface.normal(triangle)), mass (rho0 = 1 x
// area, model units^2; the solver rescales), spacing = sqrt(A / N) with A the soup's
// total triangle area, velocity zero, density rho0, pressure zero; sphNormal empty.
// Uniform (the default): kUniformCandidates x particles candidates are drawn uniformly
// by area over the input's own triangles (seeded), thinned by dart throwing in a seeded
// order at a calibrated radius, the small surplus removed by weighted sample
// elimination (Yuksel 2015): exactly `particles` points, each on its input triangle.
// Not drawn on a Loop-refined surface and projected back: Loop smoothing moves the
// refined surface inside a coarse input (a box's corners are rounded off), and the
// closest points of the refined surface leave the input faces' far corners without
// particles. Mass rho0 x A / N, A the input area (the set is even, so every particle
// covers about the same area). Loop: every vertex of the Loop level chosen by
// chooseLoopLevel, projected with surface.closest; mass rho0 x a third of the incident
// refined-triangle areas (on the projected positions). Particles come in the Morton
// (Z-curve) order of their positions (cells about one spacing wide), so spatial
// neighbours are close in memory. `surface` must be built from `soup`. Deterministic
// for a given params.seed, for any OpenMP thread count. Throws Error(Runtime) if the
// soup has no faces (or none with area), or (Loop mode) if OpenSubdiv rejects the
// welded topology, Error(Usage) if particles < 1 (Uniform, or Loop with levels < 0),
// if particles > kMaxUniformParticles in Uniform mode, or if a forced Loop level
// exceeds kMaxRefinedVertices.
ParticleSet seedParticles(const TriangleSoup& soup, const TriangleIndex& surface, const SeedParams& params);

}  // namespace hatch
