// Runs the real `hatch` binary on the work of a batch: several formats from one
// drawing, folders of models, views, shards, the report, configs and presets.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::hatch;
using test::slurp;

const char* kFast = " --particles 1500 --steps 5";

TEST(Batch, FormatsComeFromOneDrawing) {
  std::string dir = test::tempDir("batch");
  std::string model = test::dataPath("spot.obj");
  CliRun all = hatch(model + " -o " + dir + "/all.svg --format svg,pdf,png" + kFast, dir);
  ASSERT_EQ(all.code, 0) << all.err;
  CliRun svg = hatch(model + " -o " + dir + "/one.svg" + kFast, dir);
  CliRun png = hatch(model + " -o " + dir + "/one.png" + kFast, dir);
  ASSERT_EQ(svg.code, 0) << svg.err;
  ASSERT_EQ(png.code, 0) << png.err;
  EXPECT_TRUE(test::svgBody(slurp(dir + "/all.svg")) == test::svgBody(slurp(dir + "/one.svg")));
  EXPECT_TRUE(slurp(dir + "/all.png") == slurp(dir + "/one.png"));
  EXPECT_EQ(slurp(dir + "/all.pdf").substr(0, 5), "%PDF-");
  CliRun bad = hatch(model + " -o " + dir + "/bad.svg --format svg,gif", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(test::lines(bad.err), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.svg"));
}

}  // namespace
}  // namespace hatch
