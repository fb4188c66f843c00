// One model's views: prepare once, render each view, write each format.

#include "hatch/batch/job.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "hatch/batch/work_list.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

ViewResult failure(const Error& e) {
  ViewResult r;
  r.errorKind = e.kind();
  r.error = e.what();
  return r;
}

// Any exception as a one-line failure naming the input.
ViewResult failureOf(const std::exception_ptr& caught, const std::string& input) {
  try {
    std::rethrow_exception(caught);
  } catch (const Error& e) {
    if (e.file().empty()) return failure(Error(e.kind(), input, e.cause(), e.line(), e.offset()));
    return failure(e);
  } catch (const std::exception& e) {
    return failure(Error(Error::Kind::Runtime, input, e.what()));
  }
}

std::string readSmallFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool upToDate(const ViewJob& view) {
  if (view.stampPath.empty()) return false;
  for (const std::string& out : view.outputs) {
    std::error_code ec;
    if (!fs::is_regular_file(out, ec)) return false;
  }
  return readSmallFile(view.stampPath) == view.stamp + "\n";
}

void guarded(const JobHooks& hooks, const std::function<void()>& write) {
  if (hooks.guardWrite) hooks.guardWrite(write);
  else write();
}

// One view: render, then write every format (and the stamp last, so a stamp
// never vouches for an output that was not written).
// Writes `drawing` to `path` once the path is known to stay inside job.outputRoot.
void writeInside(const ModelJob& job, const Drawing& drawing, const std::string& path, const OutputParams& output) {
  if (!job.outputRoot.empty()) prepareOutputPath(job.outputRoot, path);
  writeDrawing(drawing, path, output);
}

// `record` gets the view's result inside the same guarded write as its files, so a
// shutdown that holds the writes never finds a file written but not recorded.
void runView(const PreparedModel& model, const ModelJob& job, const ViewJob& view, RenderParams params,
             const OutputParams& output, Logger* log, const JobHooks& hooks,
             const std::function<void(ViewResult)>& record) {
  params.camera.azimuthDeg = view.azimuthDeg;
  params.camera.elevationDeg = view.elevationDeg;
  FrameCallback onFrame;
  if (hooks.writeFrames && params.frames > 0)
    onFrame = [&](int step, const Drawing& d) {
      guarded(hooks, [&] {
        for (const std::string& out : view.outputs) writeInside(job, d, framePath(out, step), output);
      });
    };
  RenderResult rendered = renderView(model, params, log, onFrame);
  if (hooks.onStage) hooks.onStage("write");
  ViewResult r;
  r.status = JobStatus::Ok;
  r.camera = rendered.camera;
  r.targetTone = std::move(rendered.targetTone);
  r.stats = std::move(rendered.stats);
  guarded(hooks, [&] {
    for (const std::string& out : view.outputs) writeInside(job, rendered.drawing, out, output);
    if (!view.stampPath.empty()) {
      if (!job.outputRoot.empty()) prepareOutputPath(job.outputRoot, view.stampPath);
      writeFileAtomic(view.stampPath, view.stamp + "\n");
    }
    record(std::move(r));
  });
}

}  // namespace

const char* statusName(JobStatus status) {
  switch (status) {
    case JobStatus::Ok: return "ok";
    case JobStatus::Skipped: return "skipped";
    case JobStatus::Failed: break;
  }
  return "failed";
}

namespace {

// Results as they come in from any thread: each handed to onViewDone at once, and
// returned in view order up to the first view without one (a cancelled job's).
class InOrder {
 public:
  InOrder(size_t views, const JobHooks& hooks) : done_(views), hooks_(hooks) {}
  void put(size_t view, ViewResult r) {
    std::lock_guard lock(mutex_);
    r.view = view;
    if (hooks_.onViewDone) hooks_.onViewDone(view, r);
    done_[view] = std::move(r);
  }
  std::vector<ViewResult> take() {
    std::vector<ViewResult> results;
    for (size_t v = 0; v < done_.size() && done_[v]; ++v) results.push_back(std::move(*done_[v]));
    return results;
  }

 private:
  std::mutex mutex_;
  std::vector<std::optional<ViewResult>> done_;
  const JobHooks& hooks_;
};

}  // namespace

std::vector<ViewResult> runModelJob(const ModelJob& job, const RenderParams& params, const OutputParams& output,
                                    bool skipExisting, Logger* log, const JobHooks& hooks, int viewWorkers) {
  RenderParams viewParams = params;
  viewParams.title = fs::path(job.input).filename().string();
  InOrder results(job.views.size(), hooks);
  std::vector<size_t> todo;  // the views to render
  for (size_t v = 0; v < job.views.size(); ++v) {
    if (!(skipExisting && upToDate(job.views[v]))) {
      todo.push_back(v);
      continue;
    }
    ViewResult skipped;
    skipped.status = JobStatus::Skipped;
    results.put(v, std::move(skipped));
  }
  auto cancelled = [&] { return hooks.cancelled && hooks.cancelled(); };
  if (todo.empty() || cancelled()) return results.take();

  std::optional<PreparedModel> model;  // the shared part: mesh, index, seeding (once)
  std::optional<ViewResult> prepareFailed;
  if (hooks.onStage) hooks.onStage("load");
  try {
    model.emplace(prepareModel(job.input, viewParams, log));
  } catch (...) {
    prepareFailed = failureOf(std::current_exception(), job.input);
  }
  // Views side by side, each on one thread: they share nothing but the prepared model
  const size_t workers = std::clamp<size_t>(static_cast<size_t>(std::max(1, viewWorkers)), 1, todo.size());
  if (workers > 1) viewParams.threads = 1;
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; !cancelled() && (i = next++) < todo.size();) {
      const size_t v = todo[i];
      if (prepareFailed) {
        results.put(v, *prepareFailed);
        continue;
      }
      if (hooks.onStage) hooks.onStage("view " + std::to_string(v + 1) + "/" + std::to_string(job.views.size()));
      try {
        runView(*model, job, job.views[v], viewParams, output, log, hooks,
                [&](ViewResult r) { results.put(v, std::move(r)); });
      } catch (...) {
        // Cut short by a shutdown (guardWrite refuses the write): not finished, not recorded
        if (cancelled()) continue;
        results.put(v, failureOf(std::current_exception(), job.input));
      }
    }
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  return results.take();
}

std::string framePath(const std::string& output, int step) {
  fs::path p(output);
  char num[16];
  std::snprintf(num, sizeof num, "-%04d", step);
  return (p.parent_path() / (p.stem().string() + num + p.extension().string())).string();
}

std::string renderStamp(const std::string& input, const std::string& optionsText, const ViewJob& view) {
  struct stat st {};
  if (::stat(input.c_str(), &st) != 0) throw Error(Error::Kind::Input, input, "cannot read the file's size and time");
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text.precision(17);
  text << "hatch " << HATCH_VERSION << "\n" << optionsText << "\nview " << view.azimuthDeg << ","
       << view.elevationDeg << "\ninput " << st.st_size << " " << st.st_mtim.tv_sec << "." << st.st_mtim.tv_nsec;
  for (const std::string& out : view.outputs) text << "\noutput " << out;
  // FNV-1a, 64 bits: stable across runs, compilers and machines.
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text.str()) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace hatch
