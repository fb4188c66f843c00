#pragma once
// Runs a batch's model jobs on worker threads (std::thread): each worker takes the
// next model of the list, so up to `workers` models render at once. With fewer
// models than workers, the spare workers go to the views: a model's views render
// side by side (workers / models at once, runModelJob's viewWorkers). With more than
// one model or view at once, every inner parallel stage uses one thread
// (params.threads = 1), so the cores are not oversubscribed and no time goes to
// the stages' serial parts and barriers; the drawings never depend on it.
// Silent: results are returned, events go to the caller's callback.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "hatch/batch/job.h"

namespace hatch {

struct BatchEvent {
  size_t job = 0;      // index in the job list
  std::string stage;   // "load", "view 2/8", "write", or "done" when the model is finished
  const std::vector<ViewResult>* results = nullptr;  // with "done": the job's results
};

class BatchRunner {
 public:
  BatchRunner(std::vector<ModelJob> jobs, RenderParams params, OutputParams output, int workers, bool skipExisting);

  // Runs every job, blocking until all are done or stop() was called. `onEvent` is
  // called from the workers, one call at a time. `log` must be thread-safe.
  void run(Logger* log, const std::function<void(const BatchEvent&)>& onEvent = {});

  // From any thread: no further view starts, the writes under way finish (so no
  // partial file is left), and later writes fail. Returns once no write is under way.
  void stop();

  // The results so far, per job: one per finished view, in view order.
  std::vector<std::vector<ViewResult>> results() const;
  const std::vector<ModelJob>& jobs() const { return jobs_; }

 private:
  void work(Logger* log, const std::function<void(const BatchEvent&)>& onEvent);
  void guardWrite(const std::function<void()>& write);

  std::vector<ModelJob> jobs_;
  RenderParams params_;
  OutputParams output_;
  int workers_;      // models at once
  int viewWorkers_;  // views of one model at once
  bool skipExisting_;
  std::atomic<size_t> next_{0};
  std::atomic<bool> stopped_{false};
  mutable std::mutex resultsMutex_;
  std::mutex eventMutex_, writeMutex_;
  std::vector<std::vector<ViewResult>> results_;
};

// The --report document: a JSON array with one record per finished view of every
// job: {"input", "view": {"azimuth", "elevation"}, "outputs": [paths written or
// kept], "status": "ok"|"failed"|"skipped", "error": one line or null, "stats": the
// --stats object or null}. Jobs and views in list order.
Json batchReport(const std::vector<ModelJob>& jobs, const std::vector<std::vector<ViewResult>>& results);

}  // namespace hatch
