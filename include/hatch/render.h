#pragma once
// hatch::render: the whole pipeline, top to bottom (README, "How it works").
//   load mesh -> seed particles -> run SPH -> build fields -> classify tone ->
//   visibility -> strokes -> order paths -> drawing
// split in two so several views of one model share the first part:
//   prepareModel: load mesh, surface index, seed particles (nothing depends on the camera)
//   renderView:   camera, depth buffer, outline, SPH (gravity follows the view), strokes, paths
// The library never prints or exits; it throws hatch::Error and logs through Logger.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hatch/core/json.h"
#include "hatch/core/log.h"
#include "hatch/draw/drawing.h"
#include "hatch/draw/paths.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/mesh/load.h"
#include "hatch/plot/plotter.h"
#include "hatch/seed/seed.h"
#include "hatch/sph/solver.h"
#include "hatch/view/camera.h"
#include "hatch/view/outline.h"

namespace hatch {

struct PageParams {
  double width = 800, height = 800;  // in `unit`
  std::string unit = "px";           // "px", "mm" or "in"
};

struct RenderParams {
  PageParams page;
  CameraParams camera;
  SeedParams seed;
  SphParams sph;
  FieldSource field = FieldSource::Sph;
  IllustrationParams illustration;
  OutlineParams outline;
  double minStroke = 0.5;            // mm on the paper: shorter fragments are dropped
  std::vector<LayerRole> layers = {LayerRole::Outline, LayerRole::Hatch, LayerRole::Cross, LayerRole::Silhouette};
  int threads = 0;                   // 0: all cores; the output never depends on it
  int frames = 0;                    // > 0: call onFrame after every `frames` solver steps
  std::optional<PlotterProfile> plotter;  // set: --stats gets the "plot" estimate (plot/plot_time.h)
  double splitInkMm = 0;             // > 0: each layer cut into parts of at most this much ink, mm
  PartsBy partsBy = PartsBy::None;   // --pens-by: hatch, cross, silhouette pens per model part (illustrate/parts.h)
  std::string title;                 // written into the drawing (model name)
};

struct RenderResult {
  Drawing drawing;
  Camera camera;
  Json stats = Json::object();       // the --stats object
  TargetTone targetTone;              // with illustration.targetToneCols > 0: the target tone
};

// Throws Error(Usage) naming the option when `params` cannot be rendered (checked
// again by prepareModel and renderView; callers may check before any work).
void validateParams(const RenderParams& params);

using FrameCallback = std::function<void(int, const Drawing&)>;

// An OutlineTopology built once, on first use, by whichever thread asks first.
class SharedTopology {
 public:
  // Builds it from `soup` the first time (thread-safe); true in `built` for that call.
  const OutlineTopology& get(const TriangleSoup& soup, bool* built = nullptr) const;

 private:
  mutable std::once_flag once_;
  mutable std::unique_ptr<const OutlineTopology> topology_;
};

// The view-independent part of a render: what every view of one model shares.
struct PreparedModel {
  std::string path;
  TriangleSoup soup;         // model coordinates, every face kept
  TriangleIndex surface;     // closest-point queries on `soup`
  ParticleSet particles;     // seeded on the surface, at rest (before any flow)
  Json stats = Json::object();    // the --stats members "model", "input", "particles"
  Json seconds = Json::object();  // wall seconds of "load", "index", "seed"
  Json cpuSeconds = Json::object();  // the same stages' process CPU seconds (all threads)
  std::uint64_t contentHash = 0;  // fnv1a64 of the model file's bytes (provenance)
  // The outline's view-independent part (weld, edges, vertex normals): built by the first
  // view that draws the outline (its "topology" stage), then shared by the others.
  std::shared_ptr<SharedTopology> topology = std::make_shared<SharedTopology>();
};

// Loads `modelPath`, indexes it and seeds particles with params.seed (params.camera,
// page and illustration are not read). Throws Error on bad input or parameters.
PreparedModel prepareModel(const std::string& modelPath, const RenderParams& params, Logger* log = nullptr);

// One view of a prepared model: the camera from params.camera, a fresh copy of the
// seeded particles run through the field. `model` is only read: any number of views
// may be rendered from it, one after another or on several threads.
// `onFrame(step, drawing)` receives the drawing after every `params.frames` solver
// steps when frames > 0. The stats are the model's followed by the view's. The drawing's
// description is provenance() of the model and params (render/provenance.h).
RenderResult renderView(const PreparedModel& model, const RenderParams& params, Logger* log = nullptr,
                        const FrameCallback& onFrame = {});

// prepareModel + renderView. Throws Error on bad input or parameters.
RenderResult render(const std::string& modelPath, const RenderParams& params, Logger* log = nullptr,
                    const FrameCallback& onFrame = {});

}  // namespace hatch
