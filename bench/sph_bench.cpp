// Timings of the physics stages (scripts/bench.sh runs them and prints a table):
// seeding, a full solver run (time per step split into neighbour search, forces and
// collision), the neighbour search alone and one collision pass, at the sizes of the
// paper's Table 1 (2,600 to 20,000 particles) and at 100k, 300k and 1M particles.
// Counters: ms per step and per part, neighbour rebuilds, mean list length, peak RSS.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "bench_fixtures.h"
#include "hatch/geometry/surface_tracker.h"
#include "hatch/sph/solver.h"
#include "sph/sph_internal.h"
#ifdef HATCH_BENCH_HAVE_SEED
#include "hatch/seed/seed.h"
#endif

namespace hatch::bench {

namespace {

using namespace hatch::detail;  // benchmarks of the SPH internals

// The surface for n particles: more triangles for more particles (20k to 328k).
int surfaceLevel(long n) { return n <= 20000 ? 5 : (n <= 300000 ? 6 : 7); }

struct Fixture {
  TriangleSoup soup;
  TriangleIndex surface;
  ParticleSet particles;
  explicit Fixture(long n)
      : soup(icosphere(surfaceLevel(n))), surface(soup), particles(fibonacciParticles(n, surface)) {}
};

void solve(benchmark::State& state) {
  const long n = state.range(0);
  SphParams params;
  params.steps = static_cast<int>(state.range(1));
  params.neighbourSkin = state.range(2) / 100.0;
  params.gravityDirection = Vec3(0, 0, -1);
  const Fixture f(n);
  SphReport r;
  for (auto _ : state) {
    state.PauseTiming();  // a copy of the fixture's particles, moved in as render() moves its own
    ParticleSet particles = f.particles;
    state.ResumeTiming();
    SphSolver solver(std::move(particles), f.surface, params);
    solver.run();
    r = solver.report();
    benchmark::DoNotOptimize(solver.particles().velocity.data());
  }
  const double perStep = 1e3 / std::max(r.steps, 1);
  state.counters["ms_step"] =
      benchmark::Counter((r.secondsNeighbours + r.secondsForces + r.secondsCollision) * perStep);
  state.counters["neigh_ms"] = r.secondsNeighbours * perStep;
  state.counters["forces_ms"] = r.secondsForces * perStep;
  state.counters["collide_ms"] = r.secondsCollision * perStep;
  state.counters["rebuilds"] = r.neighbourRebuilds;
  state.counters["nbrs"] = r.meanNeighbours;
  state.counters["rss_MB"] = peakRssMb();
}

void neighbourSearch(benchmark::State& state) {
  const Fixture f(state.range(0));
  std::vector<Vec3> points = f.particles.position;
  const std::vector<int> order = hilbertOrder(points);
  for (long k = 0; k < static_cast<long>(order.size()); ++k) points[k] = f.particles.position[order[k]];
  const double h = SphParams().smoothing * f.particles.spacing;
  const double radius = (2.5 + SphParams().neighbourSkin) * h;  // M5 support plus the default skin
  size_t pairs = 0;
  for (auto _ : state) pairs = findNeighbours(points, radius).index.size();
  state.counters["nbrs"] = static_cast<double>(pairs) / points.size();
  state.counters["rss_MB"] = peakRssMb();
}

void collision(benchmark::State& state) {
  const Fixture f(state.range(0));
  FluidState s;
  s.position = f.particles.position;
  s.velocity.assign(s.position.size(), Vec3(0.01, 0, 0));
  s.triangle = f.particles.triangle;
  s.normal = f.particles.normal;
  SurfaceTracker tracker(f.surface, 0.25 * 1.3 * f.particles.spacing, s.size());  // the solver's reach
  for (auto _ : state) {
    for (Vec3& x : s.position) x *= 1.0 + 1e-4;  // off the surface, as after advection
    collide(s, tracker);
  }
  state.counters["rss_MB"] = peakRssMb();
}

// One force evaluation (eqs. 3-5 and XSPH) on the fixture at rest, with the default
// h and skin and a small random velocity.
void forces(benchmark::State& state) {
  const Fixture f(state.range(0));
  FluidState s;
  const std::vector<int> order = hilbertOrder(f.particles.position);
  for (int k : order) {
    s.position.push_back(f.particles.position[k]);
    s.normal.push_back(f.particles.normal[k]);
    s.mass.push_back(f.particles.mass[k]);
    const double t = 0.37 * k;
    s.velocity.push_back(0.01 * Vec3(std::sin(t), std::cos(1.3 * t), 0.0));
  }
  s.velocity.resize(s.position.size());
  for (size_t i = 0; i < s.size(); ++i) s.velocity[i] -= s.velocity[i].dot(s.normal[i]) * s.normal[i];
  s.density.assign(s.size(), 1.0);
  s.pressure.assign(s.size(), 0.0);
  for (size_t i = 0; i < s.size(); ++i) s.density[i] += 0.01 * std::sin(0.1 * i);
  equationOfState(s, 1.0, 1.0);
  const Kernel kernel(KernelType::M5, 1.3 * f.particles.spacing);
  const NeighbourList nb = findNeighbours(s.position, kernel.support() + SphParams().neighbourSkin * kernel.h());
  std::vector<double> drhoDt;
  std::vector<Vec3> accel;
  PairWorkspace ws;
  const std::vector<Vec3> v0 = s.velocity;
  for (auto _ : state) {
    s.velocity = v0;
    eulerRates(s, nb, kernel, Vec3(0, 0, -1), 1.0, 1.0, drhoDt, accel, ws);
    xsphCorrection(s, nb, kernel, 1.0, 1.0, 0.5, ws);
    benchmark::DoNotOptimize(s.velocity.data());
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(nb.index.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["blocks"] = static_cast<double>(nb.block.size()) / s.size();  // per particle (8 lanes each)
  state.counters["nbrs"] = static_cast<double>(nb.index.size()) / s.size();
}

#ifdef HATCH_BENCH_HAVE_SEED
void seed(benchmark::State& state) {
  const TriangleSoup soup = icosphere(3);  // 1,280 triangles, the scale of the paper's inputs
  const TriangleIndex surface(soup);
  SeedParams params;
  params.particles = static_cast<int>(state.range(0));
  size_t got = 0;
  for (auto _ : state) got = seedParticles(soup, surface, params).size();
  state.counters["particles"] = static_cast<double>(got);
  state.counters["rss_MB"] = peakRssMb();
}
#endif

const long kSizes[] = {2600, 10000, 20000, 100000, 300000, 1000000};

void registerAll() {
#ifdef HATCH_BENCH_HAVE_SEED
  for (long n : kSizes)
    benchmark::RegisterBenchmark("seed", seed)->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
  for (long n : kSizes)
    benchmark::RegisterBenchmark("neighbours", neighbourSearch)->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
  for (long n : kSizes)
    benchmark::RegisterBenchmark("forces", forces)->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
  for (long n : kSizes)
    benchmark::RegisterBenchmark("collision", collision)->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
  for (long n : kSizes) {
    const long steps = n <= 20000 ? 100 : 20;  // the targets: 20k x 100 steps, 1M x 20 steps
    const long defaultSkin = std::lround(100.0 * SphParams().neighbourSkin);
    for (long skin : {0L, defaultSkin}) {
      if (skin == 0 && n > 100000) continue;  // rebuild-every-step vs skin is measured up to 100k
      benchmark::RegisterBenchmark("solve", solve)
          ->Args({n, steps, skin})
          ->ArgNames({"n", "steps", "skin%h"})
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Iterations(1);
    }
  }
}

}  // namespace

}  // namespace hatch::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  hatch::bench::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
