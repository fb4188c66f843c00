// Timings of the stages before the camera (render's prepareModel): loading a model,
// building the surface index (BVH), seeding and the outline topology (weld, edges, normals);
// and of the view stage at the CLI's default camera and page (depth buffer, outline).
// The model is $HATCH_BENCH_MODEL if set (e.g. a ladder model of scripts/bench.sh
// pipeline), else a unit icosphere of 1.3M triangles written as OBJ to the temp folder.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench_fixtures.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/load.h"
#include "hatch/view/camera.h"
#include "hatch/view/depth_buffer.h"
#include "hatch/view/outline.h"
#ifdef HATCH_BENCH_HAVE_SEED
#include "hatch/seed/seed.h"
#endif

namespace hatch::bench {

namespace {

// The benchmarked model's path: written once per process when no model is given.
const std::string& modelPath() {
  static const std::string path = [] {
    if (const char* given = std::getenv("HATCH_BENCH_MODEL")) return std::string(given);
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "hatch-bench-icosphere8.obj";
    const TriangleSoup s = icosphere(8);
    std::ofstream f(out);
    char line[96];
    for (const Vec3& p : s.positions) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      f << line;
    }
    for (const Tri& t : s.triangles) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    return out.string();
  }();
  return path;
}

const TriangleSoup& model() {
  static const TriangleSoup soup = loadMesh(modelPath());
  return soup;
}

void load(benchmark::State& state) {
  size_t faces = 0;
  for (auto _ : state) faces = loadMesh(modelPath()).triangles.size();
  state.counters["faces"] = static_cast<double>(faces);
}

void surfaceIndex(benchmark::State& state) {
  const TriangleSoup& soup = model();
  for (auto _ : state) {
    TriangleIndex index(soup);
    benchmark::DoNotOptimize(&index);
  }
  state.counters["faces"] = static_cast<double>(soup.triangles.size());
}

void outlineTopology(benchmark::State& state) {
  const TriangleSoup& soup = model();
  for (auto _ : state) {
    OutlineTopology topology(soup);
    benchmark::DoNotOptimize(&topology);
  }
  state.counters["faces"] = static_cast<double>(soup.triangles.size());
}

#ifdef HATCH_BENCH_HAVE_SEED
// Seeding the model with range(0) particles (uniform mode, the CLI's default).
void seedModel(benchmark::State& state) {
  const TriangleSoup& soup = model();
  const TriangleIndex surface(soup);
  SeedParams params;
  params.particles = static_cast<int>(state.range(0));
  size_t got = 0;
  for (auto _ : state) got = seedParticles(soup, surface, params).size();
  state.counters["particles"] = static_cast<double>(got);
}
BENCHMARK(seedModel)->Arg(15000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

// The CLI's defaults: an 800 x 800 px page, --view 30,20, depth buffer at 2048 / 800
// pixels per unit, outline pen 0.35 mm.
constexpr double kPage = 800.0, kDepthPpu = 2048.0 / 800.0, kPenWidth = 0.35 * 96.0 / 25.4;

Camera defaultCamera(const TriangleSoup& soup) { return makeCamera(soup, CameraParams{}, kPage, kPage); }

void depthBuffer(benchmark::State& state) {
  const TriangleSoup& soup = model();
  const Camera camera = defaultCamera(soup);
  for (auto _ : state) {
    DepthBuffer depth(soup, camera, kDepthPpu);
    benchmark::DoNotOptimize(&depth);
  }
  state.counters["faces"] = static_cast<double>(soup.triangles.size());
}

void outline(benchmark::State& state) {
  const TriangleSoup& soup = model();
  const Camera camera = defaultCamera(soup);
  const OutlineTopology topology(soup);
  const DepthBuffer depth(soup, camera, kDepthPpu);
  OutlineParams params;
  params.width = kPenWidth;
  size_t strokes = 0;
  for (auto _ : state) strokes = drawOutline(topology, camera, depth, params).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}

BENCHMARK(depthBuffer)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(outline)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(load)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(surfaceIndex)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(outlineTopology)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

}  // namespace hatch::bench
