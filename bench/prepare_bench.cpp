// Timings of the stages before the camera (render's prepareModel): loading a model,
// building the surface index (BVH) and the outline topology (weld, edges, normals).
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
#include "hatch/view/outline.h"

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

BENCHMARK(load)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(surfaceIndex)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(outlineTopology)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

}  // namespace hatch::bench
