#pragma once
// hatch::render: the whole pipeline, top to bottom (README, "How it works").
//   load mesh -> seed particles -> run SPH -> build fields -> classify tone ->
//   visibility -> strokes -> order paths -> drawing
// The library never prints or exits; it throws hatch::Error and logs through Logger.

#include <functional>
#include <string>
#include <vector>

#include "hatch/core/json.h"
#include "hatch/core/log.h"
#include "hatch/draw/drawing.h"
#include "hatch/draw/paths.h"
#include "hatch/illustrate/illustrate.h"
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
  std::string title;                 // written into the drawing (model name)
  std::string description;           // written into the drawing (command line)
};

struct RenderResult {
  Drawing drawing;
  Camera camera;
  Json stats = Json::object();       // the --stats object
};

// Throws Error on bad input or parameters. `onFrame(step, drawing)` receives the
// drawing after every `params.frames` solver steps when frames > 0.
RenderResult render(const std::string& modelPath, const RenderParams& params, Logger* log = nullptr,
                    const std::function<void(int, const Drawing&)>& onFrame = {});

}  // namespace hatch
