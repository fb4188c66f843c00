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

// A folder of models: in/torus.obj, in/sub/spot.obj, in/sub/broken.obj, in/notes.txt.
std::string modelTree(const std::string& dir) {
  fs::create_directories(dir + "/in/sub");
  fs::copy_file(test::dataPath("torus.obj"), dir + "/in/torus.obj");
  fs::copy_file(test::dataPath("spot.obj"), dir + "/in/sub/spot.obj");
  test::writeText(dir + "/in/sub/broken.obj", "v 0 0 0\nv 1 0 x\nf 1 2 3\n");
  test::writeText(dir + "/in/notes.txt", "not a model");
  return dir + "/in";
}

void expectNoTemporaries(const std::string& dir) {
  for (auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Batch, FolderWithABrokenModelRendersTheRestAndReportsIt) {
  std::string dir = test::tempDir("batch");
  std::string in = modelTree(dir);
  CliRun r = hatch(in + " -o " + dir + "/out/ -j 2 --format svg,png --report " + dir + "/report.json" + kFast, dir);
  EXPECT_EQ(r.code, 1) << r.err;
  for (const char* f : {"/out/torus.svg", "/out/torus.png", "/out/sub/spot.svg", "/out/sub/spot.png"})
    EXPECT_TRUE(fs::exists(dir + f)) << f;
  EXPECT_FALSE(fs::exists(dir + "/out/sub/broken.svg"));
  EXPECT_FALSE(fs::exists(dir + "/out/notes.svg"));
  // One line for the failure (file and cause), then the summary and the failed file, last
  EXPECT_EQ(count(r.err, "broken.obj:2:"), 1) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no progress line when stderr is not a terminal
  std::string tail = r.err.substr(r.err.find("2 rendered"));
  EXPECT_EQ(tail, "2 rendered, 1 failed, 0 skipped\nhatch: failed: " + in + "/sub/broken.obj\n") << r.err;
  std::string report = slurp(dir + "/report.json");
  EXPECT_EQ(report.front(), '[');
  EXPECT_EQ(count(report, "\"input\": \""), 3);
  EXPECT_EQ(count(report, "\"status\": \"ok\""), 2);
  EXPECT_EQ(count(report, "\"status\": \"failed\""), 1);
  EXPECT_NE(report.find("'x' is not a number"), std::string::npos);
  EXPECT_EQ(count(report, "\"particles\": 1500"), 2);  // the --stats figures of each rendered view
  EXPECT_NE(report.find(dir + "/out/sub/spot.png"), std::string::npos);
  expectNoTemporaries(dir);
  // The bytes do not depend on -j
  fs::rename(dir + "/out", dir + "/two");
  CliRun one = hatch(in + " -o " + dir + "/out/ -j 1 --format svg,png --report " + dir + "/report.json" + kFast, dir);
  EXPECT_EQ(one.code, 1);
  for (const char* f : {"torus.svg", "torus.png", "sub/spot.svg", "sub/spot.png"})
    EXPECT_TRUE(slurp(dir + "/two/" + f) == slurp(dir + "/out/" + f)) << f;
}

TEST(Batch, ProgressRewritesOneLineOnATerminalAndClearsIt) {
  std::string dir = test::tempDir("batch");
  std::string in = modelTree(dir);
  std::string cmd = "script -qec '" + std::string(HATCH_BINARY) + " " + in + " -o " + dir + "/out/ -j 1" + kFast +
                    "' /dev/null >" + dir + "/tty.txt";
  std::system(cmd.c_str());
  std::string tty = slurp(dir + "/tty.txt");
  EXPECT_NE(tty.find("\r\x1b[Khatch: 1/3 broken.obj: load"), std::string::npos) << tty;
  EXPECT_NE(tty.find("elapsed, ETA"), std::string::npos) << tty;
  EXPECT_NE(tty.find("\r\x1b[Khatch: 2 rendered, 1 failed"), std::string::npos) << tty;  // cleared before the summary
  std::system(("script -qec '" + std::string(HATCH_BINARY) + " " + in + " -o " + dir + "/out/ -q" + kFast +
               "' /dev/null >" + dir + "/quiet.txt").c_str());
  EXPECT_EQ(slurp(dir + "/quiet.txt").find("1/3"), std::string::npos);
}

TEST(Batch, TurntableSharesTheModelAndMatchesSingleViews) {
  std::string dir = test::tempDir("batch");
  std::string model = test::dataPath("torus.obj");
  CliRun r = hatch(model + " -o " + dir + "/tt/ --turntable 4 --view 10,-5" + kFast, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"torus-az010-el-05.svg", "torus-az100-el-05.svg", "torus-az190-el-05.svg",
                        "torus-az280-el-05.svg"})
    EXPECT_TRUE(fs::exists(dir + "/tt/" + f)) << f;
  CliRun single = hatch(model + " -o " + dir + "/single.svg --view 190,-5" + kFast, dir);
  ASSERT_EQ(single.code, 0) << single.err;
  EXPECT_TRUE(test::svgBody(slurp(dir + "/tt/torus-az190-el-05.svg")) == test::svgBody(slurp(dir + "/single.svg")));
  CliRun views = hatch(model + " -o " + dir + "/v.svg --views '-30,20;45.5,0'" + kFast, dir);
  EXPECT_EQ(views.code, 0) << views.err;
  EXPECT_TRUE(fs::exists(dir + "/v-az330-el+20.svg"));
  EXPECT_TRUE(fs::exists(dir + "/v-az045.5-el+00.svg"));
}

TEST(Batch, TurntableViewsSideBySideGiveTheSameBytesInViewOrder) {
  std::string dir = test::tempDir("batch");
  std::string model = test::dataPath("spot.obj");
  std::string run = model + " --turntable 5 --view 20,10 --format svg,png" + std::string(kFast);
  CliRun one = hatch(run + " -o " + dir + "/one/ -j 1", dir);
  ASSERT_EQ(one.code, 0) << one.err;
  CliRun three = hatch(run + " -o " + dir + "/three/ -j 3 --report " + dir + "/report.json", dir);
  ASSERT_EQ(three.code, 0) << three.err;
  int files = 0;
  for (auto& e : fs::directory_iterator(dir + "/one")) {
    if (e.path().filename().string()[0] == '.') continue;  // the stamps name their outputs' folder
    EXPECT_TRUE(slurp(e.path()) == slurp(dir + "/three/" + e.path().filename().string())) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 10);
  std::string report = slurp(dir + "/report.json");
  size_t at = 0;
  for (const char* az : {"\"azimuth\": 20", "\"azimuth\": 92", "\"azimuth\": 164", "\"azimuth\": 236",
                         "\"azimuth\": 308"}) {
    size_t found = report.find(az, at);
    EXPECT_NE(found, std::string::npos) << az << "\n" << report;
    at = found == std::string::npos ? at : found;
  }
}

TEST(Batch, ShardsSplitTheListDisjointly) {
  std::string dir = test::tempDir("batch");
  fs::create_directories(dir + "/in");
  const char* names[] = {"a", "b", "c", "d", "e"};
  for (const char* n : names) fs::copy_file(test::dataPath("torus.obj"), dir + "/in/" + n + ".obj");
  std::vector<int> seen(5, 0);
  for (int k = 1; k <= 3; ++k) {
    std::string out = dir + "/out" + std::to_string(k);
    CliRun r = hatch(dir + "/in -o " + out + "/ --particles 300 --steps 1 --shard " + std::to_string(k) + "/3", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    for (int i = 0; i < 5; ++i) seen[i] += fs::exists(out + "/" + names[i] + ".svg");
  }
  for (int i = 0; i < 5; ++i) EXPECT_EQ(seen[i], 1) << names[i];
  for (const char* bad : {"0/3", "4/3", "1/0", "x", "1/2/3"}) {
    CliRun r = hatch(dir + "/in -o " + dir + "/bad/ --shard " + bad, dir);
    EXPECT_EQ(r.code, 2) << bad;
  }
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

TEST(Batch, SkipExistingSkipsUntilAnOptionOrTheInputChanges) {
  std::string dir = test::tempDir("batch");
  std::string in = modelTree(dir);
  fs::remove(in + "/sub/broken.obj");
  std::string run = in + " -o " + dir + "/out/ --skip-existing --particles 300 --steps 1";
  CliRun first = hatch(run, dir);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.err.find("2 rendered, 0 failed, 0 skipped"), std::string::npos) << first.err;
  CliRun again = hatch(run, dir);
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.err.find("0 rendered, 0 failed, 2 skipped"), std::string::npos) << again.err;
  CliRun changed = hatch(run + " --pen-width 0.5", dir);
  EXPECT_NE(changed.err.find("2 rendered, 0 failed, 0 skipped"), std::string::npos) << changed.err;
  test::writeText(in + "/torus.obj", slurp(test::dataPath("torus.obj")) + "\n# touched\n");
  CliRun touched = hatch(run + " --pen-width 0.5", dir);
  EXPECT_NE(touched.err.find("1 rendered, 0 failed, 1 skipped"), std::string::npos) << touched.err;
}

TEST(Batch, NothingIsWrittenThroughALinkOutOfTheOutputFolder) {
  std::string dir = test::tempDir("batch");
  std::string in = modelTree(dir);
  fs::remove(in + "/sub/broken.obj");
  fs::create_directories(dir + "/out");
  fs::create_directories(dir + "/elsewhere");
  fs::create_directory_symlink(dir + "/elsewhere", dir + "/out/sub");
  CliRun r = hatch(in + " -o " + dir + "/out/ --particles 300 --steps 1", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir + "/elsewhere"));
  EXPECT_TRUE(fs::exists(dir + "/out/torus.svg"));
}

TEST(Batch, BadUsageIsFoundBeforeAnyWork) {
  std::string dir = test::tempDir("batch");
  std::string in = modelTree(dir), model = test::dataPath("torus.obj");
  for (const std::string& args : {in + " -o " + dir + "/out/ --views 'x'",
                                  in + " -o " + dir + "/out/ --views '1,2' --turntable 3",
                                  in + " -o " + dir + "/out/ --views '10,20;370,20'",
                                  in + " -o " + dir + "/out/ --format svg,svg", in + " -o " + dir + "/out.svg",
                                  model + " " + model + " -o " + dir + "/out.svg", dir + "/nothing -o " + dir + "/out/",
                                  in + " -o " + dir + "/out/ --theta1 0.1 --theta2 0.5"}) {
    CliRun r = hatch(args, dir);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(test::lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out")) << args;
  }
}

// Runs hatch INPUT -o DIR/out/ ARGS and interrupts it as soon as its first drawing is
// written (a finished file: temporaries are dot files), or after 60 s; every drawing
// written is recorded as ok in the report, nothing else is left in the output folder.
// `views` must be far more than a fast machine finishes in the moment that takes.
void expectInterruptRecordsWhatFinished(const std::string& dir, const std::string& input, const std::string& args,
                                        int views) {
  std::string cmd = std::string("(") + HATCH_BINARY + " " + input + " -o " + dir + "/out/ " + args + " --report " +
                    dir + "/report.json 2>" + dir + "/err.txt & pid=$!; i=0; while [ $i -lt 1200 ] && ! ls " + dir +
                    "/out/*.svg >/dev/null 2>&1; do sleep 0.05; i=$((i+1)); done; kill -INT $pid; wait $pid; echo $? >" +
                    dir + "/code.txt)";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(std::stoi(slurp(dir + "/code.txt")), 130) << slurp(dir + "/err.txt");
  std::string report = slurp(dir + "/report.json");
  ASSERT_FALSE(report.empty());
  EXPECT_EQ(report.front(), '[');
  EXPECT_EQ(report.substr(report.size() - 2), "]\n");
  int ok = count(report, "\"status\": \"ok\"");
  EXPECT_GE(ok, 1);
  EXPECT_LT(ok, views);
  EXPECT_EQ(count(report, "\"status\": \"failed\""), 0) << report;  // a view cut short is not a failure
  int svgs = 0;
  for (auto& e : fs::directory_iterator(dir + "/out")) {
    if (e.path().extension() != ".svg") continue;
    ++svgs;
    EXPECT_NE(report.find("\"" + e.path().string() + "\""), std::string::npos) << e.path();
  }
  EXPECT_EQ(svgs, ok);  // every finished view recorded, nothing else written
  EXPECT_NE(slurp(dir + "/err.txt").find("interrupted"), std::string::npos);
  EXPECT_EQ(count(slurp(dir + "/err.txt"), " rendered, "), 1) << slurp(dir + "/err.txt");  // the run ended once
  expectNoTemporaries(dir);
}

TEST(Batch, AnInterruptedBatchRecordsWhatFinishedAndLeavesNoPartialFile) {
  std::string dir = test::tempDir("batch");
  fs::create_directories(dir + "/in");
  for (const char* n : {"a", "b", "c", "d", "e", "f"}) fs::copy_file(test::dataPath("spot.obj"), dir + "/in/" + n + ".obj");
  expectInterruptRecordsWhatFinished(dir, dir + "/in", "-j 1 --steps 60", 6);
}

// The interrupt comes while the drawing's PNG is being written (the SVG, written first, is what
// the poll waits for): the run waits for that write and still ends as interrupted (exit 130),
// not as finished by the worker that was writing (it used to win the end of the run, exit 0,
// or leave it to the watcher on a runner already destroyed: abort).
TEST(Batch, AnInterruptDuringAWriteStillEndsTheRunAsInterrupted) {
  std::string dir = test::tempDir("batch");
  fs::create_directories(dir + "/in");
  for (const char* n : {"a", "b", "c", "d", "e", "f"}) fs::copy_file(test::dataPath("spot.obj"), dir + "/in/" + n + ".obj");
  expectInterruptRecordsWhatFinished(dir, dir + "/in", "-j 1 --steps 60 --format svg,png --dpi 400", 6);
}

TEST(Batch, AnInterruptedTurntableRecordsEveryViewWrittenSideBySide) {
  std::string dir = test::tempDir("batch");
  expectInterruptRecordsWhatFinished(dir, test::dataPath("torus.obj"), "--turntable 120 -j 2 --particles 800 --steps 5",
                                     120);
}

}  // namespace
}  // namespace hatch
