// hatch::render: the whole pipeline, one stage per call, top to bottom.
//   load mesh -> seed particles -> run SPH -> build fields -> classify tone ->
//   visibility -> strokes -> order paths -> drawing
// prepareModel holds the stages before the camera, renderView the rest.

#include "hatch/render.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>

#include "hatch/core/error.h"
#include "hatch/illustrate/cast_shadow.h"
#include "hatch/illustrate/parts.h"
#include "hatch/mesh/load.h"
#include "hatch/mesh/weld.h"
#include "hatch/plot/plot_time.h"
#include "hatch/plot/split_ink.h"
#include "hatch/render/limits.h"
#include "hatch/render/provenance.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of the process (all threads) or of the calling thread, seconds.
double cpuClockSeconds(clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  timespec t{};
  clock_gettime(clock, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Wall and CPU time per stage, in seconds, gathered into the --stats "seconds" and
// "cpu_seconds" objects (CPU: all threads; on a shared machine it says what a
// stage costs when wall times mostly say how busy the machine was).
class StageTimer {
 public:
  explicit StageTimer(Json seconds = Json::object(), Json cpuSeconds = Json::object())
      : seconds_(std::move(seconds)), cpuSeconds_(std::move(cpuSeconds)) {}
  void lap(const char* stage) {
    auto now = Clock::now();
    const double cpu = cpuClockSeconds();
    seconds_[stage] = std::chrono::duration<double>(now - start_).count();
    cpuSeconds_[stage] = cpu - cpuStart_;
    start_ = now;
    cpuStart_ = cpu;
  }
  // A stage timed apart (on another thread): its wall and CPU seconds, laps unchanged.
  void record(const char* stage, double seconds, double cpu) {
    seconds_[stage] = seconds;
    cpuSeconds_[stage] = cpu;
  }
  const Json& seconds() const { return seconds_; }
  const Json& cpuSeconds() const { return cpuSeconds_; }

 private:
  Json seconds_, cpuSeconds_;
  Clock::time_point start_ = Clock::now();
  double cpuStart_ = cpuClockSeconds();
};

// Drawing units per millimetre of paper.
double unitsPerMm(const PageParams& page) { return 1.0 / (25.4 * inchesPerUnit(page.unit)); }

// The illustration stage's parameters: the user's, on this page.
IllustrationParams illustrationParams(const RenderParams& p) {
  IllustrationParams ip = p.illustration;
  ip.unitsPerMm = unitsPerMm(p.page);
  return ip;
}

// Depth buffer resolution: the longer page side gets at least 2048 pixels, and never
// fewer pixels than the page has at 96 dpi.
double depthPixelsPerUnit(const PageParams& page) {
  double atScreen = 96.0 * inchesPerUnit(page.unit);
  return std::max(2048.0 / std::max(page.width, page.height), atScreen);
}

void validate(const RenderParams& p) {
  if (!(p.page.width > 0 && p.page.height > 0)) usageError("--size: width and height must be positive");
  inchesPerUnit(p.page.unit);  // throws on an unknown unit
  if (p.threads < 0) usageError("--threads must be >= 0");
  if (p.frames < 0) usageError("--frames must be >= 0");
  if (p.seed.particles < 1) usageError("--particles must be >= 1");
  if (p.sph.steps < 0) usageError("--steps must be >= 0");
  if (p.minStroke < 0) usageError("--min-stroke must be >= 0");
  if (!(p.splitInkMm >= 0 && std::isfinite(p.splitInkMm))) usageError("--split-ink must be positive");
  validateIllustrationParams(illustrationParams(p));
  checkLimits(p, depthPixelsPerUnit(p.page));
}

bool wanted(const RenderParams& p, LayerRole role) {
  return std::find(p.layers.begin(), p.layers.end(), role) != p.layers.end();
}

// Everything the drawing needs that does not change while the solver runs.
struct Scene {
  const TriangleSoup& soup;
  Camera camera;
  DepthBuffer depth;
  const TriangleIndex& surface;
  Layer outline;
  std::string provenance;  // the drawing's description: model name and hash, params
  std::unique_ptr<CastShadow> shadows;  // --shadows: what the light reaches
};

Json pathJson(const PathStats& s) {
  Json j = Json::object();
  j["strokes"] = s.strokes;
  j["ink"] = s.ink;
  j["travel"] = s.travel;
  return j;
}

// The pens in order: outline, then hatch, cross and silhouette, or those three for
// each part of the model (--pens-by, illustrate/parts.h).
std::vector<Layer> penLayers(const RenderParams& p, const Scene& scene, Illustration ill) {
  std::vector<Layer> layers = {scene.outline};
  if (p.partsBy == PartsBy::None || scene.soup.parts.empty()) {  // a model prepared without parts
    for (Layer* l : {&ill.hatch, &ill.cross, &ill.silhouette}) layers.push_back(std::move(*l));
    return layers;
  }
  for (Layer& l : layersByPart(std::move(ill), scene.soup, scene.depth, p.minStroke * unitsPerMm(p.page)))
    layers.push_back(std::move(l));
  return layers;
}

// Strokes -> the drawing: layers picked, merged, short fragments dropped, ordered.
Drawing assemble(const RenderParams& p, const Scene& scene, Illustration ill, Json* stats) {
  const Json illustrationStats = ill.stats;
  Drawing drawing;
  drawing.width = p.page.width;
  drawing.height = p.page.height;
  drawing.unit = p.page.unit;
  drawing.title = p.title;
  drawing.description = scene.provenance;
  PathParams paths;
  paths.minLength = p.minStroke * unitsPerMm(p.page);
  paths.mergeTolerance = 0.05 * unitsPerMm(p.page);
  Json perLayer = Json::object();
  PathStats total;
  for (Layer& layer : penLayers(p, scene, std::move(ill))) {
    if (!wanted(p, layer.role)) continue;
    Json j = Json::object();
    j["before"] = pathJson(measurePaths(layer));
    optimizePaths(layer, paths);
    PathStats after = measurePaths(layer);
    j["after"] = pathJson(after);
    total.strokes += after.strokes;
    total.ink += after.ink;
    total.travel += after.travel;
    perLayer[layer.name] = j;
    drawing.layers.push_back(std::move(layer));
  }
  if (stats) {
    (*stats)["layers"] = perLayer;
    (*stats)["total"] = pathJson(total);
    (*stats)["illustration"] = illustrationStats;
  }
  return drawing;
}

Json plotJson(const PlotTime& t) {
  Json j = Json::object();
  j["seconds"] = t.seconds;
  j["drawn_mm"] = t.drawnMm;
  j["travel_mm"] = t.travelMm;
  j["lifts"] = t.lifts;
  return j;
}

// The ordered drawing as the plotter takes it: cut by the ink budget, then the
// plot time of each layer (plotted from home and back) and of all of them.
void planPlot(const RenderParams& p, Drawing& drawing, Json& stats) {
  if (p.splitInkMm > 0) splitInk(drawing, p.splitInkMm * unitsPerMm(p.page));
  if (!p.plotter) return;
  Json& layers = stats["layers"];
  PlotTime total;
  for (const Layer& layer : drawing.layers) {
    const PlotTime t = estimatePlot(layer, 1.0 / unitsPerMm(p.page), *p.plotter);
    layers[layer.name]["plot"] = plotJson(t);
    total += t;
  }
  stats["total"]["plot"] = plotJson(total);
  stats["plotter"] = p.plotter->name;
}

// --threads N (0: OpenMP's default, OMP_NUM_THREADS or every processor), but at most the
// processors this process may run on (its affinity mask): a thread beyond them only waits
// for a core, and every barrier of the passes waits for it. The output never depends on it.
void useThreads(int threads) {
  const int procs = std::max(1, omp_get_num_procs());
  if (threads > procs || (threads == 0 && omp_get_max_threads() > procs)) omp_set_num_threads(procs);
  else if (threads > 0) omp_set_num_threads(threads);
}

Illustration illustrateScene(const RenderParams& p, const Scene& scene, const ParticleSet& particles) {
  return illustrate(scene.soup, scene.surface, particles, scene.camera, scene.depth, illustrationParams(p),
                    scene.shadows.get());
}

// The outline layer of `scene`, and, when this call built the model's topology, that
// build's wall and CPU seconds (CPU on `clock`).
struct OutlineResult {
  Layer layer;
  double topologySeconds = -1.0, topologyCpu = 0.0;  // < 0: built by an earlier view
};

OutlineResult drawSceneOutline(const PreparedModel& model, const Scene& scene, const RenderParams& p,
                               clockid_t clock) {
  OutlineResult r;
  OutlineParams op = p.outline;
  op.width = p.illustration.penWidth * unitsPerMm(p.page);
  if (!model.topology) {
    r.layer = drawOutline(model.soup, scene.camera, scene.depth, op);
    return r;
  }
  const auto start = Clock::now();
  const double cpu = cpuClockSeconds(clock);
  bool built = false;
  const OutlineTopology& topology = model.topology->get(model.soup, &built);
  if (built) {
    r.topologySeconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.topologyCpu = cpuClockSeconds(clock) - cpu;
  }
  r.layer = drawOutline(topology, scene.camera, scene.depth, op);
  return r;
}

// The illustrate stage (serial), with the outline drawn beside it on a second thread of
// one OpenMP thread: the illustration does not read the outline, and the outline does not
// depend on the thread count. Its topology's seconds, when it built it, are its own.
Illustration illustrateBesideOutline(const RenderParams& p, const PreparedModel& model, Scene& scene,
                                     const ParticleSet& particles, StageTimer& timer) {
  auto outline = std::async(std::launch::async, [&] {
    omp_set_num_threads(1);
    return drawSceneOutline(model, scene, p, CLOCK_THREAD_CPUTIME_ID);
  });
  Illustration ill = illustrateScene(p, scene, particles);  // on an exception, ~future waits for the outline
  OutlineResult o = outline.get();
  scene.outline = std::move(o.layer);
  if (o.topologySeconds >= 0.0) timer.record("topology", o.topologySeconds, o.topologyCpu);
  return ill;
}

// The direction field: the SPH flow (paper section 3.1) or one of the baselines.
ParticleSet computeField(const RenderParams& p, const Scene& scene, ParticleSet particles, Json& stats, Logger* log,
                         const FrameCallback& onFrame) {
  SphParams sph = p.sph;
  sph.gravityDirection = scene.camera.forward;  // gravity along the view (paper, section 5)
  sph.sphNormals = sph.sphNormals || p.illustration.normals == NormalSource::Sph;
  if (p.field == FieldSource::Projected) {
    computeProjectedGravityField(particles, sph.gravityDirection);
    return particles;
  }
  if (p.field == FieldSource::Curvature) {
    computeCurvatureField(particles, scene.soup);
    return particles;
  }
  SphSolver solver(std::move(particles), scene.surface, sph);
  solver.run([&](int step) {
    if (p.frames > 0 && onFrame && step % p.frames == 0)
      onFrame(step, assemble(p, scene, illustrateScene(p, scene, solver.particles()), nullptr));
  });
  SphReport r = solver.report();
  Json& j = stats["sph"];
  j["steps"] = r.steps;
  j["dt"] = r.dt;
  j["sound_speed"] = r.soundSpeed;
  j["smoothing_length"] = r.smoothingLength;
  j["max_density_error"] = r.maxDensityError;
  j["sloshing"] = r.sloshing;
  j["neighbour_rebuilds"] = r.neighbourRebuilds;
  j["alignment_with_projected_gravity"] = r.alignment;
  if (r.sloshing)
    logWarn(log, "the flow sloshed from step " + std::to_string(r.sloshingStep) +
                     " on: fewer --steps give hatching that follows the view");
  return std::move(solver).takeParticles();
}

Json inputJson(const TriangleSoup& soup, const LoadReport& r) {
  Json j = Json::object();
  j["vertices"] = r.verticesRead;
  j["faces"] = r.facesRead;
  j["triangles"] = soup.triangles.size();
  j["polygons_triangulated"] = r.polygonsTriangulated;
  Json dropped = Json::object();
  dropped["degenerate"] = r.degenerateDropped;
  dropped["duplicate"] = r.duplicateDropped;
  j["faces_dropped"] = dropped;
  if (!soup.parts.empty()) {
    Json parts = Json::array();
    for (const MeshPart& part : soup.parts) parts.push(part.name);
    j["parts"] = parts;
  }
  return j;
}

}  // namespace

void validateParams(const RenderParams& params) { validate(params); }

const OutlineTopology& SharedTopology::get(const TriangleSoup& soup, bool* built) const {
  bool here = false;
  std::call_once(once_, [&] {
    topology_ = std::make_unique<const OutlineTopology>(soup);
    here = true;
  });
  if (built) *built = here;
  return *topology_;
}

PreparedModel prepareModel(const std::string& modelPath, const RenderParams& params, Logger* log) {
  validate(params);
  useThreads(params.threads);
  Json stats = Json::object();
  stats["model"] = std::filesystem::path(modelPath).filename().string();
  StageTimer timer;

  // Load mesh: a soup, every face kept
  LoadReport loaded;
  LoadParams loadParams;
  loadParams.partsBy = params.partsBy;
  TriangleSoup soup = loadMesh(modelPath, &loaded, loadParams);
  stats["input"] = inputJson(soup, loaded);
  if (loaded.degenerateDropped + loaded.duplicateDropped > 0)
    logWarn(log, modelPath + ": " + describeDrops(loaded));
  timer.lap("load");

  // Surface index (closest point on the triangles)
  TriangleIndex surface(soup);
  timer.lap("index");

  // Seed particles (Loop subdivision, even spacing)
  ParticleSet particles = seedParticles(soup, surface, params.seed);
  stats["particles"] = particles.size();
  timer.lap("seed");

  return PreparedModel{modelPath,        std::move(soup),  std::move(surface),  std::move(particles),
                       std::move(stats), timer.seconds(),  timer.cpuSeconds(), loaded.contentHash};
}

RenderResult renderView(const PreparedModel& model, const RenderParams& params, Logger* log,
                        const FrameCallback& onFrame) {
  validate(params);
  useThreads(params.threads);
  RenderResult result;
  Json& stats = result.stats;
  stats = model.stats;
  StageTimer timer(model.seconds, model.cpuSeconds);

  // What the outline needs of the mesh (weld, edges, vertex normals), once per model. With
  // two threads or more it is built and drawn beside the illustrate stage, which is serial
  // (not when the solver's frames need the outline).
  const bool outlineBeside = params.frames == 0 && omp_get_max_threads() > 1;
  if (!outlineBeside && model.topology) {
    bool built = false;
    model.topology->get(model.soup, &built);
    if (built) timer.lap("topology");
  }

  // Camera, depth buffer, outline layer
  Camera camera = makeCamera(model.soup, params.camera, params.page.width, params.page.height);
  DepthBuffer depth(model.soup, camera, depthPixelsPerUnit(params.page));
  const std::string modelName = std::filesystem::path(model.path).filename().string();
  Scene scene{model.soup, camera, std::move(depth), model.surface, Layer(),
              provenance(modelName, model.contentHash, params), nullptr};
  if (!outlineBeside) scene.outline = drawSceneOutline(model, scene, params, CLOCK_PROCESS_CPUTIME_ID).layer;
  timer.lap("view");

  // Cast shadows: the light's shadow map
  if (params.illustration.shadows) {
    scene.shadows = std::make_unique<CastShadow>(model.soup, *params.illustration.light);
    timer.lap("shadows");
  }

  // Run SPH (or a baseline field) on a copy of the seeded particles
  ParticleSet particles = computeField(params, scene, model.particles, stats, log, onFrame);
  timer.lap("field");

  // Fields, tone, visibility, strokes
  Illustration ill = outlineBeside ? illustrateBesideOutline(params, model, scene, particles, timer)
                                   : illustrateScene(params, scene, particles);
  timer.lap("illustrate");

  // Order paths, assemble the drawing
  result.targetTone = std::move(ill.target);
  result.drawing = assemble(params, scene, std::move(ill), &stats);
  planPlot(params, result.drawing, stats);
  result.camera = camera;
  timer.lap("paths");
  stats["seconds"] = timer.seconds();
  stats["cpu_seconds"] = timer.cpuSeconds();
  return result;
}

RenderResult render(const std::string& modelPath, const RenderParams& params, Logger* log,
                    const FrameCallback& onFrame) {
  return renderView(prepareModel(modelPath, params, log), params, log, onFrame);
}

}  // namespace hatch
