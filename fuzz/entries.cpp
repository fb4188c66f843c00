// The fuzz targets' bodies (entries.h).

#include "entries.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <vector>

#include "hatch/batch/work_list.h"
#include "hatch/compare/compare.h"
#include "hatch/compare/plot_svg.h"
#include "hatch/core/error.h"
#include "hatch/geometry/triangle_index.h"
#include "hatch/mesh/load.h"
#include "hatch/mesh/weld.h"
#include "hatch/plot/plotter.h"
#include "hatch/render.h"
#include "config.h"
#include "options.h"

namespace hatch::fuzz {
namespace {

// A scratch file named for this process, removed when it goes out of scope.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& extension)
      : path_(std::filesystem::temp_directory_path() /
              ("hatch-fuzz-" + std::to_string(getpid()) + extension)) {}
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& write(std::string_view bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path_.native();
  }

 private:
  std::filesystem::path path_;
};

// The arguments: the bytes split at NUL and newline bytes.
std::vector<std::string> splitArguments(std::string_view bytes) {
  std::vector<std::string> args;
  std::string word;
  for (const char c : bytes) {
    if (c == '\0' || c == '\n') {
      args.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) args.push_back(word);
  return args;
}

// Parses `args` as main() does, up to the work: options and config, RenderParams,
// validation (the limits included), the batch views and the output names.
void parseAsMain(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const std::string data = HATCH_SOURCE_DATA_DIR;
  CliOptions opt;
  CLI::App app;
  defineOptions(app, opt);
  ConfigCli config;
  config.presetDirs = {data + "/presets"};
  defineConfigOptions(app, config);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    opt.plotterDirs = {data + "/plotters"};
    const RenderParams params = toRenderParams(opt);
    validateParams(params);
    bool several = false;
    (void)viewList(opt.batch, {params.camera.azimuthDeg, params.camera.elevationDeg}, &several);
    (void)outputPaths(outputStem(opt.output), "", opt.batch.formats, ".svg");
    (void)effectiveConfig(app);
  } catch (const CLI::Error&) {
  } catch (const Error&) {
  }
}

}  // namespace

void meshInput(const std::string& extension, std::string_view bytes) {
  ScratchFile file(extension);
  try {
    const TriangleSoup soup = loadMesh(file.write(bytes));
    (void)weldForTopology(soup);
    const TriangleIndex index(soup);
    (void)index;
  } catch (const Error&) {
  }
}

void svgInput(std::string_view bytes) {
  try {
    const PlotDrawing d = parsePlotSvg(bytes, "fuzz.svg");
    CompareParams coarse;  // the same code on 1/16 of the pixels: runs stay short under the sanitizers
    coarse.pixelsPerMm = 1;
    (void)compareDrawings(d, d, coarse);
  } catch (const Error&) {
  }
}

void optionsInput(std::string_view bytes) {
  std::vector<std::string> args = {"hatch", "model.obj", "-o", "out.svg"};
  for (std::string& a : splitArguments(bytes)) args.push_back(std::move(a));
  parseAsMain(args);
}

void configInput(std::string_view bytes) {
  ScratchFile file(".toml");
  parseAsMain({"hatch", "model.obj", "-o", "out.svg", "--config", file.write(bytes)});
}

void plotterInput(std::string_view bytes) {
  try {
    (void)parsePlotterProfile(std::string(bytes), "fuzz.toml");
  } catch (const Error&) {
  }
}

}  // namespace hatch::fuzz
