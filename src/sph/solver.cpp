// Weakly compressible SPH of an inviscid fluid on the surface (paper section 3.1,
// eqs. 3-6, XSPH) with particle-triangle collision (section 4).
//
// Units and defaults (scale-free): L = bounding-box diagonal of the particles,
// |g| = params.gravity x L per s^2. With dt = 0.25 h / c (Morris 1997 CFL) and
// c = 10 v_max (Monaghan 1994), where v_max = |g| x steps x dt is the speed a particle
// reaches accelerating freely for the whole run, the two conditions close to
// c = sqrt(2.5 |g| h steps): the Mach number at the end of the run is 0.1 whatever
// the model's size or the step count. The body-force limit 0.25 sqrt(h / |g|) is then
// always met; it is applied when c is given by the user.

#include "hatch/sph/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <omp.h>

#include "hatch/core/error.h"
#include "hatch/geometry/surface_tracker.h"
#include "hatch/geometry/triangle_index.h"
#include "sph_internal.h"

namespace hatch {

using namespace detail;  // the solver is the one client of the SPH internals (sph_internal.h)

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kCollisionReach = 0.25;  // x h: motion allowed before a particle's triangle list is rebuilt
constexpr double kBlockSpan = 4.0;        // x h: largest distance from a pair block's first particle
constexpr int kKernelDimension = 2;       // the flow lives on a surface: kernels normalised in 2D (SPH-NOTES)

void validate(const ParticleSet& p, const SphParams& params) {
  const size_t n = p.position.size();
  if (params.steps < 0) usageError("SPH: steps must be >= 0");
  if (!(params.rho0 > 0.0)) usageError("SPH: rho0 must be positive");
  if (!(params.smoothing > 0.0)) usageError("SPH: smoothing (h / spacing) must be positive");
  if (!(params.xsph >= 0.0 && params.xsph <= 1.0)) usageError("SPH: XSPH epsilon must be in [0, 1]");
  if (!(params.gravity >= 0.0) || !std::isfinite(params.gravity)) usageError("SPH: gravity must be finite and >= 0");
  if (params.gravity > 0.0 && !(params.gravityDirection.norm() > 0.0)) usageError("SPH: gravity direction is zero");
  if (!(params.neighbourSkin >= 0.0)) usageError("SPH: neighbour skin must be >= 0");
  if (!std::isfinite(params.dt) || !std::isfinite(params.soundSpeed))
    usageError("SPH: dt and sound speed must be finite");
  if (params.dt == 0.0 || params.soundSpeed == 0.0)
    usageError("SPH: dt and sound speed must be > 0 (or < 0 for automatic)");
  if (p.mass.size() != n) usageError("SPH: particles need one mass each");
  if (!p.velocity.empty() && p.velocity.size() != n) usageError("SPH: velocity count differs from position count");
  for (double m : p.mass)
    if (!(m > 0.0) || !std::isfinite(m)) usageError("SPH: particle masses must be positive and finite");
  for (const Vec3& x : p.position)
    if (!x.allFinite()) usageError("SPH: particle positions must be finite");
}

// What a step's checks need, per thread, then merged (maxima and counts: the same in any order).
struct StepChecks {
  double maxV2 = 0.0, maxOut2 = 0.0;  // before collision: speed^2, squared distance from the box centre
  long badMotion = 0;                 // NaN or infinite positions or velocities
  double lo = 1.0, hi = 1.0, far2 = 0.0;  // after: density ratio range, motion^2 since the neighbour build
  long badDensity = 0;
  void merge(const StepChecks& o) {
    maxV2 = std::max(maxV2, o.maxV2); maxOut2 = std::max(maxOut2, o.maxOut2); badMotion += o.badMotion;
    lo = std::min(lo, o.lo); hi = std::max(hi, o.hi); far2 = std::max(far2, o.far2); badDensity += o.badDensity;
  }
};

}  // namespace

struct SphSolver::Impl {
  Impl(ParticleSet particles, const TriangleIndex& surface, const SphParams& params);
  void chooseTimeStep();
  void updateNeighbours();
  void forcesAndMotion();
  void moveRange(long i0, long i1, StepChecks& checks, double& collideSeconds);
  void afterCollision(long i, StepChecks& checks);
  void checkStep(const StepChecks& checks);
  void measureAlignment();
  [[noreturn]] void diverged(const std::string& cause) const;

  const TriangleIndex& surface;
  SphParams params;
  std::unique_ptr<SurfaceTracker> tracker;  // collision queries, one slot per particle
  Kernel kernel;
  FluidState s;
  std::vector<int> order;  // internal index -> caller's index
  NeighbourList neighbours;
  NeighbourWorkspace neighbourWork;
  std::vector<Vec3> builtAt;  // positions at the last neighbour build
  double moved2 = 0.0;        // max squared distance from builtAt, after the last collision
  std::vector<double> drhoDt, cosines;  // cosines: workspace of measureAlignment
  std::vector<Vec3> accel, sphNormals;
  PairWorkspace pairs;  // workspace of the pair loops
  Vec3 gravity = Vec3::Zero(), center = Vec3::Zero();
  double diagonal = 0.0, spacing = 0.0, maxAlignment = -1.0;
  SphReport report;
  mutable ParticleSet out;
  mutable bool dirty = true;
};

SphSolver::Impl::Impl(ParticleSet p, const TriangleIndex& surf, const SphParams& prm)
    : surface(surf), params(prm), kernel(prm.kernel, 1.0, kKernelDimension) {
  validate(p, params);
  const long n = static_cast<long>(p.size());
  // Internal Hilbert-curve order for memory locality (SPH-NOTES: queries in spatial order;
  // 3% fewer particle blocks per neighbourhood than Morton order).
  order = hilbertOrder(p.position);
  s.position.resize(n);
  s.velocity.assign(n, Vec3::Zero());
  s.mass.resize(n);
  s.triangle.assign(n, -1);  // the seeder's triangles: hints for the first collision (answers do not depend on them)
  const bool seeded = p.triangle.size() == static_cast<size_t>(n);
  double area = 0.0;
  for (long k = 0; k < n; ++k) {
    if (seeded) s.triangle[k] = p.triangle[order[k]];
    s.position[k] = p.position[order[k]];
    if (!p.velocity.empty()) s.velocity[k] = p.velocity[order[k]];
    s.mass[k] = params.rho0 * p.mass[order[k]];  // seeding gives mass for rho0 = 1
    area += p.mass[order[k]];
  }
  // Spacing from the seeder, else the square root of the area per particle.
  spacing = p.spacing > 0.0 ? p.spacing : (n > 0 ? std::sqrt(area / n) : 1.0);
  kernel = Kernel(params.kernel, params.smoothing * spacing, kKernelDimension);
  // The caller's copy is not read again: freed before the run's buffers are taken (100 MB at
  // 1M particles); particles() fills `out` afresh.
  p = ParticleSet();
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (n > 0) { lo = hi = s.position[0]; }
  for (const Vec3& x : s.position) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  center = 0.5 * (lo + hi);
  diagonal = std::max((hi - lo).norm(), spacing);
  report.gravity = params.gravity * diagonal;
  if (params.gravity > 0.0) gravity = report.gravity * params.gravityDirection.normalized();
  chooseTimeStep();
  // Start at rest density on the surface (collision sets T, n_T and v_tan).
  s.density.assign(n, params.rho0);
  // Candidate lists valid within h / 4: about ten steps at the run's final speed (h / 40 a step).
  tracker = std::make_unique<SurfaceTracker>(surface, kCollisionReach * kernel.h(), n);
  collide(s, *tracker);
  pairs.slotOf = pairSlots(s.position, kBlockSpan * kernel.h());  // compact blocks for the pair loops
  equationOfState(s, report.soundSpeed, params.rho0);
}

void SphSolver::Impl::chooseTimeStep() {
  const double h = kernel.h();
  const double a = report.gravity > 0.0 ? report.gravity : diagonal;  // reference acceleration, L/s^2
  const double steps = std::max(params.steps, 1);
  double c = params.soundSpeed, dt = params.dt;
  if (c < 0.0 && dt < 0.0) {
    c = std::sqrt(2.5 * a * h * steps);  // c = 10 |g| steps dt with dt = 0.25 h / c
    dt = 0.25 * h / c;
  } else if (c < 0.0) {
    c = 10.0 * a * steps * dt;  // 10 x the speed reached in the run
  } else if (dt < 0.0) {
    dt = std::min(0.25 * h / c, 0.25 * std::sqrt(h / a));  // CFL and body-force limits
  }
  report.dt = dt;
  report.soundSpeed = c;
  report.smoothingLength = h;
}

void SphSolver::Impl::diverged(const std::string& cause) const {
  std::ostringstream m;
  m << "SPH solver diverged at step " << report.steps << " (dt too large for c and h: dt = " << report.dt
    << " s, c = " << report.soundSpeed << ", h = " << kernel.h() << ", CFL limit 0.25 h / c = "
    << 0.25 * kernel.h() / report.soundSpeed << " s): " << cause;
  throw Error(Error::Kind::Runtime, "", m.str());
}

void SphSolver::Impl::updateNeighbours() {
  const long n = static_cast<long>(s.size());
  const double skin = params.neighbourSkin * kernel.h();
  if (!neighbours.offset.empty() && skin > 0.0 && moved2 < 0.25 * skin * skin) return;  // all moved < skin / 2
  const auto t0 = Clock::now();
  findNeighbours(s.position, kernel.support() + skin, pairs.slotOf, neighbours, neighbourWork,
                 params.sphNormals);  // eq. (7) reads the neighbours themselves; the pair loops, their blocks
  builtAt = s.position;
  moved2 = 0.0;
  report.neighbourRebuilds += 1;
  report.meanNeighbours = n > 0 ? static_cast<double>(neighbours.offset[n]) / n : 0.0;
  report.secondsNeighbours += secondsSince(t0);
}

// One step's passes after the neighbour list, in one parallel region: the particles scaled
// for the pair loops | eqs. (3), (5) and the explicit Euler update (3, 6) | XSPH, advection,
// collision, eq. (4) and the checks. A barrier only where a pass reads what other threads
// wrote in the one before (sph_internal.h, PairPass): three a step instead of one per loop,
// so fewer waits (threads spin in them, and on a loaded machine one of them often waits for
// a core). Every loop writes only its own particles' slots: nothing depends on the thread count.
// Times: collision as thread 0 spent it, the forces the rest of the region.
void SphSolver::Impl::forcesAndMotion() {
  const long n = static_cast<long>(s.size()), chunks = (n + kPassChunk - 1) / kPassChunk;
  const double dt = report.dt, c = report.soundSpeed, rho0 = params.rho0, eps = params.xsph;
  drhoDt.resize(n);
  accel.resize(n);
  cosines.resize(n);
  const PairPass p = preparePairs(s, neighbours, kernel, c, rho0, pairs);
  PairWorkspace* forXsph = eps != 0.0 ? &pairs : nullptr;
  StepChecks checks;
  double collideSeconds = 0.0;
  const auto t0 = Clock::now();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (long b = 0; b < p.blocks; ++b) scaleBlock(s, p, pairs, b);
#pragma omp for schedule(static)
    for (long k = 0; k < chunks; ++k) {
      const long i0 = k * kPassChunk, i1 = std::min(n, i0 + kPassChunk);
      ratesRange(s, p, gravity, i0, i1, drhoDt, accel, pairs);
      updateRange(s, dt, drhoDt, accel, c, rho0, forXsph, i0, i1);
    }
    StepChecks mine;
    double mineSeconds = 0.0;
#pragma omp for schedule(static) nowait
    for (long k = 0; k < chunks; ++k) {
      const long i0 = k * kPassChunk, i1 = std::min(n, i0 + kPassChunk);
      xsphRange(s, p, eps, i0, i1, pairs);
      moveRange(i0, i1, mine, mineSeconds);
    }
#pragma omp critical(hatch_sph_step_checks)
    checks.merge(mine);
    if (omp_get_thread_num() == 0) collideSeconds = mineSeconds;
  }
  pairs.weightsReady = false;
  report.secondsCollision += collideSeconds;
  report.secondsForces += secondsSince(t0) - collideSeconds;
  checkStep(checks);
}

// Advection x += v dt of [i0, i1) and the checks before collision (NaN, speed, distance from
// the box), then collision with the triangles (back on the surface, v_tan only) and the terms
// after it. A range with a NaN is left there: the step throws (checkStep).
void SphSolver::Impl::moveRange(long i0, long i1, StepChecks& checks, double& collideSeconds) {
  const double dt = report.dt, kInf = std::numeric_limits<double>::infinity();
  long bad = 0;
  for (long i = i0; i < i1; ++i) {
    s.position[i] += dt * s.velocity[i];
    const double v2 = s.velocity[i].squaredNorm(), out2 = (s.position[i] - center).squaredNorm();
    if (!(v2 < kInf && out2 < kInf)) { ++bad; continue; }  // NaN or infinite (or overflowing: diverged too)
    checks.maxV2 = std::max(checks.maxV2, v2);
    checks.maxOut2 = std::max(checks.maxOut2, out2);
  }
  checks.badMotion += bad;
  if (bad > 0) return;
  const bool timed = omp_get_thread_num() == 0;
  const auto t0 = timed ? Clock::now() : Clock::time_point();
  collideRange(s, *tracker, i0, i1);
  if (timed) collideSeconds += secondsSince(t0);
  for (long i = i0; i < i1; ++i) afterCollision(i, checks);
}

// After collision: eq. (4) for the new density, the density check, the motion since the
// last neighbour build and the alignment with the projected gravity (measureAlignment's terms).
void SphSolver::Impl::afterCollision(long i, StepChecks& checks) {
  const double c2 = report.soundSpeed * report.soundSpeed, rho0 = params.rho0;
  s.pressure[i] = pressureOf(s.density[i], c2, rho0);  // eq. (4)
  const double ratio = s.density[i] * (1.0 / rho0);
  if (std::isfinite(ratio)) {
    checks.lo = std::min(checks.lo, ratio);
    checks.hi = std::max(checks.hi, ratio);
  } else {
    ++checks.badDensity;
  }
  if (builtAt.size() == s.size()) checks.far2 = std::max(checks.far2, (s.position[i] - builtAt[i]).squaredNorm());
  cosines[i] = 2.0;  // not counted
  const double gMag = gravity.norm(), vTiny = 1e-9 * gMag * report.dt;
  if (!(gMag > 0.0)) return;
  const Vec3 gt = gravity - gravity.dot(s.normal[i]) * s.normal[i];
  const double gn2 = gt.squaredNorm(), vn2 = s.velocity[i].squaredNorm();
  if (gn2 > 0.01 * gMag * gMag && vn2 > vTiny * vTiny) cosines[i] = s.velocity[i].dot(gt) / std::sqrt(gn2 * vn2);
}

// The step's checks, in the order the passes ran: motion before collision, density after.
void SphSolver::Impl::checkStep(const StepChecks& c) {
  if (c.badMotion > 0)
    diverged(std::to_string(c.badMotion) + " particles have a NaN or infinite position or velocity");
  if (std::sqrt(c.maxOut2) > diagonal) diverged("a particle left the bounding box by more than its half diagonal");
  if (std::sqrt(c.maxV2) * report.dt > kernel.h()) diverged("a particle moved more than h in one step");
  moved2 = c.far2;
  if (c.badDensity > 0) diverged(std::to_string(c.badDensity) + " particles have a NaN or infinite density");
  if (c.lo < 1.0 / 3.0 || c.hi > 3.0)
    diverged("density ratio rho / rho0 reached [" + std::to_string(c.lo) + ", " + std::to_string(c.hi) +
             "], outside [1/3, 3]");
  report.maxDensityError = std::max(c.hi - 1.0, 1.0 - c.lo);
  if (gravity.norm() > 0.0 && !s.position.empty()) measureAlignment();
}

// Mean cos(v_tan, g - (g.n) n) where both are non-negligible (cosines, from
// afterCollision); sloshing when it falls below 0.5 after having been above 0.9
// (SPH-NOTES: "What the flow converges to").
void SphSolver::Impl::measureAlignment() {
  double sum = 0.0;
  long count = 0;
  for (double c : cosines)  // serial: a fixed summation order
    if (c <= 1.5) { sum += c; ++count; }
  if (count == 0) return;
  report.alignment = sum / count;
  maxAlignment = std::max(maxAlignment, report.alignment);
  if (!report.sloshing && maxAlignment > 0.9 && report.alignment < 0.5) {
    report.sloshing = true;
    report.sloshingStep = report.steps;
  }
}

SphSolver::SphSolver(ParticleSet particles, const TriangleIndex& surface, const SphParams& params)
    : impl_(std::make_unique<Impl>(std::move(particles), surface, params)) {}

SphSolver::~SphSolver() = default;

void SphSolver::step() {
  Impl& m = *impl_;
  FluidState& s = m.s;
  m.report.steps += 1;
  m.dirty = true;
  m.updateNeighbours();
  // Forces from the state at t (pressure from eq. 4 at the end of the last step):
  // continuity (3), pressure (5) + gravity, explicit Euler updates (3, 6), XSPH, then
  // x += v dt and collision with the triangles (paper section 4), eq. (4) and the checks.
  m.forcesAndMotion();
  // Eq. (7) on the collided positions (the list is exact to within this step's motion).
  if (m.params.sphNormals) sphNormal(s, m.neighbours, m.kernel, m.sphNormals);
}

void SphSolver::run(const std::function<void(int)>& onStep) {
  for (int k = 1; k <= impl_->params.steps; ++k) {
    step();
    if (onStep) onStep(k);
  }
}

const ParticleSet& SphSolver::particles() const {
  const Impl& m = *impl_;
  if (!m.dirty) return m.out;
  // Back to the caller's particle order.
  const FluidState& s = m.s;
  const size_t n = s.size();
  ParticleSet& o = m.out;
  o.position.resize(n); o.velocity.resize(n); o.triangle.resize(n); o.normal.resize(n);
  o.mass.resize(n); o.density.resize(n); o.pressure.resize(n);
  o.sphNormal.assign(m.params.sphNormals && m.sphNormals.size() == n ? n : 0, Vec3::Zero());
  for (size_t k = 0; k < n; ++k) {
    const int i = m.order[k];
    o.position[i] = s.position[k]; o.velocity[i] = s.velocity[k]; o.triangle[i] = s.triangle[k];
    o.normal[i] = s.normal[k]; o.mass[i] = s.mass[k]; o.density[i] = s.density[k];
    o.pressure[i] = s.pressure[k];
    if (!o.sphNormal.empty()) o.sphNormal[i] = m.sphNormals[k];
  }
  o.spacing = m.spacing;
  o.smoothingLength = m.kernel.h();
  m.dirty = false;
  return o;
}

ParticleSet SphSolver::takeParticles() && {
  Impl& m = *impl_;
  // The run's buffers go first, so the output's arrays take their place (the peak at 1M particles).
  m.tracker.reset();
  m.neighbours = NeighbourList();
  m.pairs = PairWorkspace();
  m.builtAt = std::vector<Vec3>();
  m.drhoDt = std::vector<double>();
  m.cosines = std::vector<double>();
  m.accel = std::vector<Vec3>();
  particles();
  return std::move(m.out);
}

SphReport SphSolver::report() const { return impl_->report; }

}  // namespace hatch
