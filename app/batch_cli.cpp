#include "batch_cli.h"

#include <pthread.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "hatch/batch/runner.h"
#include "hatch/core/error.h"
#include "hatch/render/provenance.h"

namespace {

namespace fs = std::filesystem;
constexpr int kExitOk = 0, kExitRuntime = 1;

// The models and where each goes (below the folder, or -o's stem for one file).
std::vector<hatch::InputFile> inputsOf(const CliOptions& opt, bool folder) {
  if (folder) {
    auto inputs = hatch::collectInputs(opt.inputs);
    if (inputs.empty()) hatch::usageError("no OBJ, PLY, STL or OFF model found in the inputs given");
    return inputs;
  }
  if (opt.inputs.size() != 1 || fs::is_directory(opt.inputs[0]))
    hatch::usageError("several models or a folder need -o to name a folder (ending in /)");
  return {{opt.inputs[0], outputStem(opt.output)}};
}

// Every model job of the run (this shard's), outputs named and stamped.
std::vector<hatch::ModelJob> planJobs(const CliOptions& opt, const hatch::RenderParams& params,
                                      const std::string& optionsText, bool folder) {
  bool several = false;
  auto views = viewList(opt.batch, {params.camera.azimuthDeg, params.camera.elevationDeg}, &several);
  if (several && params.camera.eye) hatch::usageError("--views and --turntable need --view, not --eye");
  if (!opt.cameraOut.empty()) hatch::usageError("--camera-out needs one model, one view and -o naming a file");
  if (!opt.toneOut.empty()) hatch::usageError("--tone-out needs one model, one view and -o naming a file");
  auto inputs = inputsOf(opt, folder);
  if (!opt.batch.shard.empty()) {
    auto [begin, end] = hatch::shardRange(inputs.size(), hatch::parseShard(opt.batch.shard));
    inputs = std::vector<hatch::InputFile>(inputs.begin() + begin, inputs.begin() + end);
  }
  std::string defaultExt = folder ? ".svg" : fs::path(opt.output).extension().string();
  std::set<std::string> names;
  std::vector<hatch::ModelJob> jobs;
  for (const hatch::InputFile& in : inputs) {
    hatch::ModelJob job;
    job.input = in.path;
    if (folder) job.outputRoot = opt.output;
    fs::path stem = folder ? fs::path(opt.output) / in.relative : in.relative;
    for (const hatch::ViewAngles& angles : views) {
      hatch::ViewJob view;
      view.azimuthDeg = angles.azimuthDeg;
      view.elevationDeg = angles.elevationDeg;
      std::string suffix = several ? hatch::viewSuffix(angles) : "";
      view.outputs = outputPaths(stem.string(), suffix, opt.batch.formats, defaultExt);
      for (const std::string& out : view.outputs) {
        hatch::outputFormatFor(out);  // an unknown extension fails before any work
        if (!names.insert(out).second) hatch::usageError("two views or models would both be written to " + out);
      }
      if (folder || opt.batch.skipExisting) {
        view.stampPath = (stem.parent_path() / ("." + stem.filename().string() + suffix + ".hatch-stamp")).string();
        try {
          view.stamp = hatch::renderStamp(in.path, optionsText, view);
        } catch (const hatch::Error&) {
          view.stampPath.clear();  // unreadable input: the job fails when it loads it
        }
      }
      job.views.push_back(std::move(view));
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// What a stamp records of the options: every drawing-deciding parameter (however it
// was given: command line, --config, default) and the writers' own options.
std::string effectiveOptions(const CliOptions& opt, const hatch::RenderParams& params) {
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text.precision(17);
  text << hatch::canonicalParams(params) << " dpi=" << opt.dpi << " previewTravel=" << opt.previewTravel;
  return text.str();
}

struct Tally {
  int ok = 0, failed = 0, skipped = 0;
  std::vector<std::string> failedInputs;
};

Tally tally(const std::vector<hatch::ModelJob>& jobs, const std::vector<std::vector<hatch::ViewResult>>& results) {
  Tally t;
  for (size_t j = 0; j < results.size(); ++j) {
    bool failed = false;
    for (const hatch::ViewResult& r : results[j]) {
      t.ok += r.status == hatch::JobStatus::Ok;
      t.skipped += r.status == hatch::JobStatus::Skipped;
      t.failed += r.status == hatch::JobStatus::Failed;
      failed = failed || r.status == hatch::JobStatus::Failed;
    }
    if (failed) t.failedInputs.push_back(jobs[j].input);
  }
  return t;
}

// The end of a run (normal or interrupted): report, --stats lines, summary.
int finish(const CliOptions& opt, const hatch::BatchRunner& runner, Console& console, const char* interrupted) {
  console.clearProgress();
  auto results = runner.results();
  int code = kExitOk;
  if (!opt.batch.report.empty()) {
    try {
      hatch::writeFileAtomic(opt.batch.report, hatch::batchReport(runner.jobs(), results).dump(2) + "\n");
    } catch (const hatch::Error& e) {
      console.error(e.what());
      code = kExitRuntime;
    }
  }
  if (opt.stats)
    for (const auto& views : results)
      for (const hatch::ViewResult& r : views)
        if (r.status == hatch::JobStatus::Ok) std::cout << r.stats.dump() << "\n";
  std::cout.flush();
  Tally t = tally(runner.jobs(), results);
  std::string summary = std::to_string(t.ok) + " rendered, " + std::to_string(t.failed) + " failed, " +
                        std::to_string(t.skipped) + " skipped";
  if (interrupted) summary += std::string(" (") + interrupted + " before the end)";
  console.error(summary);
  for (const std::string& input : t.failedInputs) console.error("failed: " + input);
  return t.failed > 0 ? kExitRuntime : code;
}

}  // namespace

hatch::OutputParams outputParams(const CliOptions& opt) {
  hatch::OutputParams out;
  out.dpi = opt.dpi;
  out.previewTravel = opt.previewTravel;
  return out;
}

bool isFolderOutput(const std::string& output) {
  return !output.empty() && (output.back() == '/' || fs::is_directory(output));
}

int runBatch(const CliOptions& opt, const hatch::RenderParams& params, Console& console) {
  bool folder = isFolderOutput(opt.output);
  hatch::validateParams(params);
  auto jobs = planJobs(opt, params, effectiveOptions(opt, params), folder);
  if (folder) fs::create_directories(opt.output);
  hatch::OutputParams out = outputParams(opt);
  int workers = opt.batch.jobs > 0 ? opt.batch.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  hatch::BatchRunner runner(std::move(jobs), params, out, workers, opt.batch.skipExisting);

  // SIGINT/SIGTERM are taken by one thread: it stops the writes, records what finished, exits.
  // Whichever of it and this thread takes `ending` first ends the run, and never lets go: the
  // other then waits for the exit, so a run stopped while a write was under way is never ended
  // as finished (exit 0), and the watcher never touches `runner` once this function returned.
  // (Never destroyed: the watcher may still be waiting on it while the process exits; one
  // runBatch a process.)
  static std::mutex& ending = *new std::mutex;
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);
  std::thread watcher([&, stopSignals] {
    int sig = 0;
    if (sigwait(&stopSignals, &sig) != 0) return;
    ending.lock();
    runner.stop();
    finish(opt, runner, console, sig == SIGINT ? "interrupted" : "terminated");
    std::_Exit(128 + sig);
  });
  watcher.detach();

  int done = 0, total = static_cast<int>(runner.jobs().size());
  try {
    runner.run(&console, [&](const hatch::BatchEvent& e) {
      const hatch::ModelJob& job = runner.jobs()[e.job];
      if (e.results) {
        ++done;
        for (const hatch::ViewResult& r : *e.results)
          if (r.status == hatch::JobStatus::Failed) console.error(r.error);
      }
      console.progress(done, total, fs::path(job.input).filename().string(), e.results ? "done" : e.stage);
    });
  } catch (...) {
    ending.lock();  // an interrupt from now on finds nothing to end
    throw;
  }
  ending.lock();  // stopped by the watcher: waits here for its exit
  return finish(opt, runner, console, nullptr);
}
