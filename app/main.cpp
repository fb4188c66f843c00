// hatch: the command line. Parse into RenderParams, validate, call hatch::render,
// write, map errors to exit codes (0 success, 1 runtime failure, 2 bad usage).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "hatch/batch/job.h"
#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "hatch/render.h"
#include "batch_cli.h"
#include "compare_cli.h"
#include "config.h"
#include "options.h"
#include "progress.h"

namespace {

constexpr int kExitOk = 0, kExitRuntime = 1, kExitUsage = 2;

// Large blocks from the heap, kept there when freed (up to 1 GB free at its top), instead
// of glibc's own mmap and munmap of every block over 32 MB: a render allocates and frees
// its stages' big arrays one after another, and every fresh page costs a fault and the
// kernel's zeroing (a third of 1M-particle seeding's time, docs/performance.md). Peak
// memory measured 1% higher; the drawing does not change.
void keepFreedMemoryForReuse() {
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

// Where --plotter NAME and --config NAME are looked up (kind: "plotters" or "presets"):
// the installed share directory next to the binary (P/bin/hatch -> P/share/hatch/KIND),
// then the source tree's data/KIND (for a binary run from its build folder).
std::vector<std::string> dataDirs(const char* kind) {
  std::vector<std::string> dirs;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share" / "hatch" / kind).string());
  dirs.push_back(std::string(HATCH_SOURCE_DATA_DIR) + "/" + kind);
  return dirs;
}

// One model, one view, -o naming a file: the drawing in each format, --camera-out, --stats.
int runSingle(const CliOptions& opt, const std::string& model, const hatch::RenderParams& params, Console& log) {
  hatch::OutputParams out = outputParams(opt);
  hatch::ViewJob view;
  view.azimuthDeg = params.camera.azimuthDeg;
  view.elevationDeg = params.camera.elevationDeg;
  view.outputs = {opt.output};
  if (!opt.batch.formats.empty()) view.outputs = outputPaths(outputStem(opt.output), "", opt.batch.formats, "");
  for (const std::string& path : view.outputs) {
    if (opt.cameraOut == path) throw hatch::Error(hatch::Error::Kind::Usage, "", "--camera-out must differ from -o");
    if (opt.toneOut == path) throw hatch::Error(hatch::Error::Kind::Usage, "", "--tone-out must differ from -o");
    hatch::outputFormatFor(path);  // an unknown extension fails before any work
  }
  hatch::ViewResult result = hatch::runModelJob({model, {view}, ""}, params, out, false, &log).front();
  if (result.status == hatch::JobStatus::Failed) {
    std::cerr << "hatch: " << result.error << "\n";
    return result.errorKind == hatch::Error::Kind::Usage ? kExitUsage : kExitRuntime;
  }
  if (!opt.cameraOut.empty()) hatch::writeFileAtomic(opt.cameraOut, hatch::cameraJson(result.camera) + "\n");
  if (!opt.toneOut.empty()) {
    const hatch::TargetTone& t = result.targetTone;
    hatch::writeFileAtomic(opt.toneOut, hatch::greyPngBytes(t.cols, t.rows, t.tone));
  }
  if (opt.stats) std::cout << result.stats.dump() << "\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  keepFreedMemoryForReuse();
  if (argc > 1 && std::string(argv[1]) == "compare") return runCompare(argc - 1, argv + 1);
  CliOptions opt;
  CLI::App app{"hatch: pen-and-ink hatching of 3D triangle models (SVG for plotters, PDF, PNG)"};
  defineOptions(app, opt);
  ConfigCli config;
  config.presetDirs = dataDirs("presets");
  defineConfigOptions(app, config);
  try {
    app.parse(argc, argv);
    if (!config.print && (opt.inputs.empty() || opt.output.empty()))
      throw CLI::RequiredError("a model (or folder) and -o");
  } catch (const CLI::ConfigError& e) {
    std::cerr << "hatch: " << configErrorMessage(e.what(), config.file) << " (see hatch --help)\n";
    return kExitUsage;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << "hatch: " << parseErrorMessage(e.what(), config.file, argc, argv) << " (see hatch --help)\n";
    return kExitUsage;
  }
  const BatchCli& b = opt.batch;
  bool batch = isFolderOutput(opt.output) || opt.inputs.size() > 1 ||
               (!opt.inputs.empty() && std::filesystem::is_directory(opt.inputs[0])) || !b.views.empty() ||
               b.turntable > 0 || !b.report.empty() || !b.shard.empty() || b.skipExisting;
  Console log(opt.verbose, !b.quiet);
  std::string model = opt.inputs.empty() ? "" : opt.inputs.front();
  try {
    opt.plotterDirs = dataDirs("plotters");
    hatch::RenderParams params = toRenderParams(opt);
    if (config.print) {
      hatch::validateParams(params);
      std::cout << effectiveConfig(app);
      return kExitOk;
    }
    if (batch) return runBatch(opt, params, log);
    return runSingle(opt, model, params, log);
  } catch (const hatch::Error& e) {
    std::cerr << "hatch: " << e.what() << "\n";
    return e.kind() == hatch::Error::Kind::Usage ? kExitUsage : kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "hatch: " << model << ": " << e.what() << "\n";
    return kExitRuntime;
  }
}
