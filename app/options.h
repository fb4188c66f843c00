#pragma once
// The command line's options: numeric options bind straight into
// hatch::RenderParams (so --help shows the library's defaults); compound and
// enumerated ones are kept as text and translated by toRenderParams().

#include <string>
#include <vector>

#include "batch_options.h"
#include "hatch/render.h"

namespace CLI {
class App;
}

struct CliOptions {
  hatch::RenderParams params;
  std::vector<std::string> inputs;  // models or folders of models
  std::string output, cameraOut;
  bool stats = false, verbose = false, previewTravel = false;
  double dpi = 96;
  std::string view = "30,20", up = "y", eye, target, size = "800,800px", light;
  std::string seeding = "uniform", kernel = "m5", field = "sph", style = "lines", normals = "triangle";
  std::string toneMap, toneOut;  // empty: the style's default map / no target image
  std::string layers = "outline,hatch,cross,silhouette";
  BatchCli batch;
  std::string plotter, paper, splitInk, pensBy;  // empty: not given
  std::vector<std::string> plotterDirs;      // where a --plotter NAME is looked up, in order
};

// Declares every option with its default and unit on `app`, bound to `opt`.
void defineOptions(CLI::App& app, CliOptions& opt);
// The parsed options as render parameters. Throws hatch::Error(Usage) naming the
// option on a malformed value ("--view: expected AZ,EL, got 'x'").
hatch::RenderParams toRenderParams(const CliOptions& opt);
