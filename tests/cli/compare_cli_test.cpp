// `hatch compare` through the real binary, on SVGs hatch did not write: exit 0 for
// identical files, 1 with the changed layer named for a moved stroke, 2 with one
// line naming the file for unreadable input.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesh_suite.h"
#include "cli_run.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(HATCH_DATA_DIR) + "/../tests/compare/data/";

test::CliRun compare(const std::string& args, const std::string& dir) { return test::hatch("compare " + args, dir); }


TEST(CompareCli, IdenticalFilesExitZero) {
  const std::string dir = test::tempDir("compare-cli");
  for (const char* file : {"inkscape_layers.svg", "transforms.svg"}) {
    const auto r = compare(kData + file + " " + kData + file, dir);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("same within tolerance"), std::string::npos) << r.out;
  }
  const auto r = compare(kData + "inkscape_layers.svg " + kData + "inkscape_layers.svg", dir);
  EXPECT_EQ(test::lines(r.out), 4) << r.out;  // three layers and the verdict
  EXPECT_NE(r.out.find("layer \"shading\": strokes 4 / 4"), std::string::npos) << r.out;
}

TEST(CompareCli, AMovedStrokeExitsOneNamingItsLayer) {
  const std::string dir = test::tempDir("compare-cli");
  const std::string png = dir + "/diff.png";
  const auto r = compare(kData + "inkscape_layers.svg " + kData + "inkscape_moved.svg --diff-png " + png, dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  std::string shading, frame;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("layer \"shading\"", 0) == 0) shading = line;
    if (line.rfind("layer \"frame\"", 0) == 0) frame = line;
  }
  EXPECT_NE(shading.find("BEYOND"), std::string::npos) << r.out;
  EXPECT_NE(frame.find("within"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT: 1 of 3 layers"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_EQ(compare(kData + "inkscape_layers.svg " + kData + "inkscape_moved.svg --tolerance 0.6", dir).code, 0);
}

TEST(CompareCli, UnreadableInputExitsTwoWithOneLineNamingTheFile) {
  const std::string dir = test::tempDir("compare-cli");
  std::ofstream(dir + "/garbage.svg") << "\x89PNG this is not XML <<<";
  std::ofstream(dir + "/notsvg.svg") << "<html><body/></html>";
  std::ofstream(dir + "/badpath.svg") << "<svg><path d=\"M 0 0 L 1\"/></svg>";
  std::ofstream(dir + "/empty.svg");
  const std::string good = kData + "transforms.svg";
  for (const std::string& bad : {dir + "/garbage.svg", dir + "/notsvg.svg", dir + "/badpath.svg", dir + "/empty.svg",
                                 dir + "/missing.svg", dir}) {
    for (const std::string& args : {good + " " + bad, bad + " " + good}) {
      const auto r = compare(args, dir);
      EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
      EXPECT_EQ(test::lines(r.err), 1) << args << "\n" << r.err;
      EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    }
  }
  EXPECT_EQ(compare(good, dir).code, 2);                              // B missing: usage
  EXPECT_EQ(compare(good + " " + good + " --tolerance x", dir).code, 2);
}

TEST(CompareCli, UseThatMultipliesIsRefusedWithExitTwo) {
  // Nine levels of groups of ten <use> of the level below: 10^9 lines from 1.8 kB.
  const std::string dir = test::tempDir("compare-cli");
  const std::string laughs = std::string(HATCH_DATA_DIR) + "/../tests/fuzz_corpus/svg/use-billion-laughs.svg";
  const auto r = compare(laughs + " " + kData + "transforms.svg", dir);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(laughs + ": <use> references expand to more than 1000000 elements"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(CompareCli, AnUnwritableDiffPngExitsTwoAfterTheReport) {
  const std::string dir = test::tempDir("compare-cli");
  const std::string file = kData + "inkscape_layers.svg", moved = kData + "inkscape_moved.svg";
  for (const std::string& png : {dir + "/no-such-folder/diff.png", dir}) {
    for (const std::string& b : {file, moved}) {  // within and beyond: the trouble wins, as with diff(1)
      const auto r = compare(file + " " + b + " --diff-png " + png, dir);
      EXPECT_EQ(r.code, 2) << png << "\n" << r.err;
      EXPECT_EQ(test::lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find(png), std::string::npos) << r.err;
      EXPECT_EQ(test::lines(r.out), 4) << r.out;  // the report is printed before the image is written
    }
  }
  EXPECT_FALSE(fs::exists(dir + "/no-such-folder"));
  EXPECT_TRUE(fs::is_directory(dir));
}

}  // namespace
}  // namespace hatch
