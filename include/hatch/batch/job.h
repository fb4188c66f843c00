#pragma once
// One model's share of a run: the model is prepared once (mesh, surface index,
// seeding: hatch::prepareModel), then every view is rendered (hatch::renderView)
// and its drawing written in every requested format. The drawing of a view is
// computed once whatever the number of formats.
// Silent like the rest of the library: failures are returned, not printed.

#include <functional>
#include <string>
#include <vector>

#include "hatch/core/error.h"
#include "hatch/core/json.h"
#include "hatch/output/write.h"
#include "hatch/render.h"

namespace hatch {

struct ViewJob {
  double azimuthDeg = 30, elevationDeg = 20;  // replace params.camera's angles (unless it has an eye)
  std::vector<std::string> outputs;           // one path per format; the extension picks the writer
  std::string stampPath;                      // with --skip-existing: where the view's stamp is kept
  std::string stamp;                          // what the outputs are made from (renderStamp)
};

struct ModelJob {
  std::string input;           // model file
  std::vector<ViewJob> views;  // at least one
  std::string outputRoot;      // non-empty: every file is written below it (prepareOutputPath)
};

enum class JobStatus { Ok, Failed, Skipped };
const char* statusName(JobStatus status);  // "ok", "failed", "skipped"

struct ViewResult {
  size_t view = 0;                               // index in ModelJob::views
  JobStatus status = JobStatus::Failed;
  Error::Kind errorKind = Error::Kind::Runtime;  // when failed
  std::string error;                             // when failed: one line, file and cause
  Camera camera;                                 // when ok
  Json stats = Json::object();                   // when ok: the --stats object
  TargetTone targetTone;                          // when ok: RenderResult::targetTone
};

struct JobHooks {
  // A stage starts: "load", "view 2/8", "write".
  std::function<void(const std::string& stage)> onStage;
  // Asked before each view: true stops the job (the views left get no result, nor does a
  // view that fails once it is true: one whose write guardWrite refused).
  std::function<bool()> cancelled;
  // Every file write runs inside guardWrite(write); a caller that must stop writes
  // (a shutdown) holds them here. Default: the write runs at once.
  std::function<void(const std::function<void()>& write)> guardWrite;
  // Each view's result as soon as it is known (with several view workers, not
  // necessarily in view order; one call at a time).
  std::function<void(size_t view, const ViewResult& result)> onViewDone;
  // With params.frames > 0: also write the drawing every `frames` solver steps
  // beside each output (out.svg -> out-0010.svg).
  bool writeFrames = true;
};

// Renders and writes every view of `job` (the drawing's title: the input's file
// name). Returns one result per view, in order (fewer than job.views.size() only
// when cancelled). With skipExisting, a view
// whose outputs all exist and whose stamp file holds job's stamp is Skipped without
// any work (and a job whose views are all skipped loads nothing). A failure while
// preparing fails every view with the same error; a failing view does not stop the
// next one. With viewWorkers > 1 and several views to render, up to viewWorkers
// views render at once, each on one thread (params.threads = 1); the hooks and `log`
// are then called from those threads, and the drawings are the same. Never throws hatch::Error.
std::vector<ViewResult> runModelJob(const ModelJob& job, const RenderParams& params, const OutputParams& output,
                                    bool skipExisting, Logger* log = nullptr, const JobHooks& hooks = {},
                                    int viewWorkers = 1);

// The stamp of a view: a hash (hex) of `optionsText` (every option that affects
// the drawing, as text), the view, the output paths and the input's size and
// modification time. Throws Error(Input) if the input cannot be stat'ed.
std::string renderStamp(const std::string& input, const std::string& optionsText, const ViewJob& view);

// out.svg, step 10 -> out-0010.svg
std::string framePath(const std::string& output, int step);

}  // namespace hatch
