// Worker threads over the model list; the report of what finished.

#include "hatch/batch/runner.h"

#include <algorithm>
#include <thread>

namespace hatch {

BatchRunner::BatchRunner(std::vector<ModelJob> jobs, RenderParams params, OutputParams output, int workers,
                         bool skipExisting)
    : jobs_(std::move(jobs)), params_(std::move(params)), output_(output),
      workers_(std::clamp<int>(workers, 1, std::max<int>(1, static_cast<int>(jobs_.size())))),
      viewWorkers_(std::max(1, workers / workers_)), skipExisting_(skipExisting), results_(jobs_.size()) {
  if (workers_ > 1) params_.threads = 1;
}

void BatchRunner::run(Logger* log, const std::function<void(const BatchEvent&)>& onEvent) {
  if (workers_ == 1) return work(log, onEvent);
  std::vector<std::thread> threads;
  for (int w = 0; w < workers_; ++w) threads.emplace_back([&] { work(log, onEvent); });
  for (std::thread& t : threads) t.join();
}

void BatchRunner::work(Logger* log, const std::function<void(const BatchEvent&)>& onEvent) {
  auto tell = [&](size_t job, const std::string& stage, const std::vector<ViewResult>* results = nullptr) {
    if (!onEvent) return;
    std::lock_guard lock(eventMutex_);
    onEvent({job, stage, results});
  };
  for (size_t j; !stopped_ && (j = next_++) < jobs_.size();) {
    JobHooks hooks;
    hooks.onStage = [&](const std::string& stage) { tell(j, stage); };
    hooks.cancelled = [&] { return stopped_.load(); };
    hooks.guardWrite = [&](const std::function<void()>& write) { guardWrite(write); };
    hooks.onViewDone = [&](size_t, const ViewResult& r) {
      std::lock_guard lock(resultsMutex_);
      auto& done = results_[j];  // kept in view order
      done.insert(std::upper_bound(done.begin(), done.end(), r.view,
                                   [](size_t v, const ViewResult& x) { return v < x.view; }),
                  r);
    };
    std::vector<ViewResult> done = runModelJob(jobs_[j], params_, output_, skipExisting_, log, hooks, viewWorkers_);
    if (!stopped_) tell(j, "done", &done);
  }
}

void BatchRunner::guardWrite(const std::function<void()>& write) {
  std::lock_guard lock(writeMutex_);
  if (stopped_) throw Error(Error::Kind::Output, "", "interrupted");
  write();
}

void BatchRunner::stop() {
  stopped_ = true;
  std::lock_guard lock(writeMutex_);  // the write under way, if any, has finished
}

std::vector<std::vector<ViewResult>> BatchRunner::results() const {
  std::lock_guard lock(resultsMutex_);
  return results_;
}

Json batchReport(const std::vector<ModelJob>& jobs, const std::vector<std::vector<ViewResult>>& results) {
  Json report = Json::array();
  for (size_t j = 0; j < jobs.size() && j < results.size(); ++j) {
    for (const ViewResult& r : results[j]) {
      const ViewJob& view = jobs[j].views[r.view];
      Json record = Json::object();
      record["input"] = jobs[j].input;
      Json angles = Json::object();
      angles["azimuth"] = view.azimuthDeg;
      angles["elevation"] = view.elevationDeg;
      record["view"] = angles;
      Json outputs = Json::array();
      if (r.status != JobStatus::Failed)
        for (const std::string& out : view.outputs) outputs.push(out);
      record["outputs"] = outputs;
      record["status"] = statusName(r.status);
      record["error"] = r.status == JobStatus::Failed ? Json(r.error) : Json();
      record["stats"] = r.status == JobStatus::Ok ? r.stats : Json();
      report.push(record);
    }
  }
  return report;
}

}  // namespace hatch
