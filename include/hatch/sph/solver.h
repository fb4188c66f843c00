#pragma once
// Weakly compressible SPH of an inviscid fluid on the surface (paper section 3.1,
// equations 3 to 6, with XSPH) and collision with the triangles (section 4).

#include <functional>
#include <memory>

#include "hatch/core/types.h"
#include "hatch/core/particles.h"

namespace hatch {

class TriangleIndex;

enum class KernelType { M5, Liu };
enum class FieldSource { Sph, Projected, Curvature };

struct SphParams {
  int steps = 20;               // solver steps (paper: "a few time steps")
  double dt = -1.0;             // seconds; < 0: CFL, 0.25 h / c (and 0.25 sqrt(h / |g|) if c is given)
  double soundSpeed = -1.0;     // c, model units / s; < 0: 10 x the expected max speed
                                // v_max = |g| steps dt; with the CFL dt: c = sqrt(2.5 |g| h steps),
                                // so the run ends at Mach 0.1 whatever the model's scale
                                // (|g| = 0: the bounding-box diagonal per s^2 stands in)
  double rho0 = 1.0;            // reference density
  double smoothing = 1.3;       // h / particle spacing
  double xsph = 0.5;            // XSPH epsilon
  double gravity = 1.0;         // |g| relative to the bounding-box diagonal per s^2
  Vec3 gravityDirection = Vec3(0, 0, -1);  // unit, model coords: set to the view direction
  KernelType kernel = KernelType::M5;
  bool sphNormals = false;      // also compute eq. (7)
  double neighbourSkin = 0.4;   // extra search radius / h; the list is rebuilt when a particle
                                // has moved more than half of it since the last build (0: every step;
                                // 0.4 measured fastest of 0.15-0.6 at 20k to 1M particles)
};

struct SphReport {
  int steps = 0;
  double dt = 0, soundSpeed = 0, smoothingLength = 0;
  double maxDensityError = 0;   // max |rho - rho0| / rho0 at the end
  bool sloshing = false;        // the flow turned away from the projected gravity
  double secondsNeighbours = 0, secondsForces = 0, secondsCollision = 0;
  int neighbourRebuilds = 0;
  double alignment = 0;         // mean cos(v_tan, projected gravity) after the last step, over
                                // particles where both are non-negligible (1: identical directions)
  int sloshingStep = -1;        // first step at which sloshing was detected, -1 if never
  double gravity = 0;           // |g|, model units / s^2 (params.gravity x bounding-box diagonal)
  double meanNeighbours = 0;    // mean neighbour-list length at the last build (skin included)
};

class SphSolver {
 public:
  // Takes the seeded particles (positions, masses for rho0 = 1, spacing; velocities
  // optional, zero if empty); the surface must outlive the solver. Particles are put
  // on the surface (collision) and start at rest density rho0. h = params.smoothing x
  // spacing (spacing <= 0: sqrt of the mean particle area). An empty set is allowed
  // (steps do nothing). Throws Error(Usage) on invalid parameters or particle arrays.
  SphSolver(ParticleSet particles, const TriangleIndex& surface, const SphParams& params);
  ~SphSolver();

  // One explicit Euler step: continuity (3), EOS (4), pressure + gravity (5),
  // velocity (6), XSPH, advection, collision. Throws Error(Runtime) on blow-up: NaN/Inf,
  // rho / rho0 outside [1/3, 3], a particle moving more than h in a step or leaving the
  // bounding box by more than half its diagonal. Sets report().sloshing when the mean
  // cos(v_tan, projected gravity) falls below 0.5 after having exceeded 0.9.
  void step();
  // `params.steps` steps; calls `onStep(k)` after step k (1-based) if given.
  void run(const std::function<void(int)>& onStep = {});

  // The current particles in the caller's order (the solver works in Hilbert-curve order and
  // scatters back lazily: do not call concurrently with step()). velocity is v_tan.
  const ParticleSet& particles() const;
  // The same particles moved out, for the last read without a copy (at 1M particles a
  // copy is 200 MB on top of the solver's buffers); only destruction may follow.
  ParticleSet takeParticles() &&;
  SphReport report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The baselines (no simulation): velocity replaced by the field.
// Projected gravity g - (g.n_T) n_T at each particle (magnitude <= |gravityDirection|).
void computeProjectedGravityField(ParticleSet& particles, const Vec3& gravityDirection);
// Unit direction of the larger principal curvature (Rusinkiewicz 2004 per-vertex estimator on
// the mesh welded at 1e-6 x diagonal), interpolated in the particle's triangle (particles
// need triangle and normal). For manifold, consistently oriented input; zero where undefined.
void computeCurvatureField(ParticleSet& particles, const TriangleSoup& soup);

}  // namespace hatch
