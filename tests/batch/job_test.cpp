// runModelJob's hooks: what a shutdown leaves recorded.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "hatch/batch/job.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

// A shutdown refuses the first write (as BatchRunner::guardWrite does once stopped): the view
// cut short is not finished, so it gets no result, neither a failure nor anything else.
TEST(ModelJob, AViewCutShortByAShutdownIsNotRecorded) {
  const std::string dir = test::tempDir("job");
  ModelJob job;
  job.input = test::dataPath("torus.obj");
  job.outputRoot = dir;
  for (const char* name : {"a.svg", "b.svg"}) {
    ViewJob view;
    view.outputs = {dir + "/" + name};
    job.views.push_back(view);
  }
  RenderParams params;
  params.seed.particles = 800;
  params.sph.steps = 2;
  params.threads = 1;
  std::atomic<bool> stopped{false};
  JobHooks hooks;
  hooks.cancelled = [&] { return stopped.load(); };
  hooks.guardWrite = [&](const std::function<void()>&) {
    stopped = true;
    throw Error(Error::Kind::Output, "", "interrupted");
  };
  std::vector<size_t> recorded;
  hooks.onViewDone = [&](size_t view, const ViewResult&) { recorded.push_back(view); };
  const std::vector<ViewResult> results = runModelJob(job, params, OutputParams{}, false, nullptr, hooks, 1);
  EXPECT_TRUE(results.empty());
  EXPECT_TRUE(recorded.empty());
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace hatch
