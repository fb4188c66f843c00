// Runs the real `hatch` binary: exit codes, messages, no partial output, the
// --camera-out contract, determinism across thread counts.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::hatch;
using test::lines;
using test::slurp;
using test::writeText;

const char* kFast = " --particles 1500 --steps 5";

TEST(Cli, HelpDocumentsOptionsWithDefaults) {
  std::string dir = test::tempDir("cli");
  CliRun r = hatch("--help", dir);
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--view", "--up", "--eye", "--fov", "--ortho", "--size", "--dpi", "--threads", "--stats",
                          "--camera-out", "--particles", "--steps", "--dt", "--kernel", "--field", "--theta1",
                          "--style", "--tone-map", "--tone-out", "--layers", "--min-stroke", "--frames", "--light"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  EXPECT_NE(r.out.find("30,20"), std::string::npos);
  EXPECT_EQ(hatch("--version", dir).code, 0);
}

TEST(Cli, BadUsageExitsTwoWithOneLineAndNoFile) {
  std::string dir = test::tempDir("cli");
  std::string model = test::dataPath("spot.obj");
  for (const std::string& args : {std::string(""), model + " -o " + dir + "/a.svg --view nope",
                                  model + " -o " + dir + "/a.svg --bogus", model + " -o " + dir + "/a.svg --size 0,5mm",
                                  model + " -o " + dir + "/a.svg --layers hatch,paint",
                                  model + " -o " + dir + "/a.svg --theta1 0.2 --theta2 0.5",
                                  model + " -o " + dir + "/a.xyz"}) {
    CliRun r = hatch(args, dir);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/a.svg")) << args;
  }
}

TEST(Cli, BadInputExitsOneNamingTheFileAndKeepsExistingOutput) {
  std::string dir = test::tempDir("cli");
  writeText(dir + "/garbage.obj", "v 0 0 0\nv 1 0 x\nf 1 2 3\n");
  writeText(dir + "/keep.svg", "precious");
  for (const std::string& model : {dir + "/missing.obj", dir + "/garbage.obj", dir + "/model.abc"}) {
    CliRun r = hatch(model + " -o " + dir + "/keep.svg", dir);
    EXPECT_EQ(r.code, 1) << model << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(fs::path(model).filename().string()), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir + "/keep.svg"), "precious");
  }
  for (auto& e : fs::directory_iterator(dir))  // no temporary file left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// Every number of every `d="..."` path in the SVG, as points.
std::vector<std::array<double, 2>> svgPoints(const std::string& svg) {
  std::vector<std::array<double, 2>> pts;
  std::regex path("d=\"([^\"]*)\"");
  std::regex num("-?[0-9]*\\.?[0-9]+(e-?[0-9]+)?");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    std::string d = (*it)[1];
    std::vector<double> v;
    for (auto n = std::sregex_iterator(d.begin(), d.end(), num); n != std::sregex_iterator(); ++n)
      v.push_back(std::stod(n->str()));
    for (size_t k = 0; k + 1 < v.size(); k += 2) pts.push_back({v[k], v[k + 1]});
  }
  return pts;
}

std::vector<double> jsonArray(const std::string& json, const std::string& key) {
  size_t at = json.find("\"" + key + "\"");
  size_t open = json.find('[', at), close = json.find(']', open);
  std::stringstream in(json.substr(open + 1, close - open - 1));
  std::vector<double> v;
  for (std::string item; std::getline(in, item, ',');) v.push_back(std::stod(item));
  return v;
}

double jsonNumber(const std::string& json, const std::string& key) {
  size_t at = json.find("\"" + key + "\"");
  return std::stod(json.substr(json.find(':', at) + 1));
}

// A model vertex projected with --camera-out's matrices lands on the drawing's outline:
// a single triangle's boundary edges are drawn, so its corners are path vertices.
void checkCameraContract(const std::string& extra) {
  std::string dir = test::tempDir("cli");
  writeText(dir + "/tri.obj", "v -1 -0.5 0.2\nv 1.2 -0.3 -0.1\nv 0.1 1 0\nf 1 2 3\n");
  CliRun r = hatch(dir + "/tri.obj -o " + dir + "/tri.svg --layers outline --camera-out " + dir + "/cam.json " + extra +
                    " --particles 200 --steps 1",
                dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::string cam = slurp(dir + "/cam.json");
  auto view = jsonArray(cam, "view"), proj = jsonArray(cam, "projection");
  ASSERT_EQ(view.size(), 16u);
  ASSERT_EQ(proj.size(), 16u);
  double w = jsonNumber(cam, "width"), h = jsonNumber(cam, "height");
  auto pts = svgPoints(slurp(dir + "/tri.svg"));
  ASSERT_FALSE(pts.empty());
  const double corners[3][3] = {{-1, -0.5, 0.2}, {1.2, -0.3, -0.1}, {0.1, 1, 0}};
  for (auto& c : corners) {
    double e[4], clip[4];
    for (int i = 0; i < 4; ++i)
      e[i] = view[4 * i] * c[0] + view[4 * i + 1] * c[1] + view[4 * i + 2] * c[2] + view[4 * i + 3];
    for (int i = 0; i < 4; ++i)
      clip[i] = proj[4 * i] * e[0] + proj[4 * i + 1] * e[1] + proj[4 * i + 2] * e[2] + proj[4 * i + 3] * e[3];
    double x = (clip[0] / clip[3] + 1) * 0.5 * w, y = (1 - clip[1] / clip[3]) * 0.5 * h;
    double best = 1e9;
    for (auto& p : pts) best = std::min(best, std::hypot(p[0] - x, p[1] - y));
    EXPECT_LT(best, 0.02 * w) << extra << ": corner projects to " << x << "," << y;
  }
}

TEST(Cli, CameraOutMatchesTheDrawingPerspective) { checkCameraContract("--view 30,20"); }
TEST(Cli, CameraOutMatchesTheDrawingOrtho) { checkCameraContract("--ortho --view 10,50 --size 200,100mm"); }
TEST(Cli, CameraOutMatchesTheDrawingEye) { checkCameraContract("--eye 0.3,0.2,5 --target 0,0,0"); }

TEST(Cli, OutputDoesNotDependOnThreadsAndStatsIsJson) {
  std::string dir = test::tempDir("cli");
  std::string model = test::dataPath("spot.obj");
  CliRun one = hatch(model + " -o " + dir + "/t1.svg --threads 1 --stats" + kFast, dir);
  CliRun two = hatch(model + " -o " + dir + "/t2.svg --threads 2 --stats" + kFast, dir);  // the outline beside illustrate
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(two.code, 0) << two.err;
  // Everything but the recorded command line must be byte-identical.
  auto body = [](std::string svg) { return std::regex_replace(svg, std::regex("<desc>[^<]*</desc>"), ""); };
  EXPECT_TRUE(body(slurp(dir + "/t1.svg")) == body(slurp(dir + "/t2.svg"))) << "SVG differs between 1 and 2 threads";
  EXPECT_EQ(lines(one.out), 1);
  EXPECT_EQ(one.out.front(), '{');
  for (const char* key : {"\"input\"", "\"particles\"", "\"layers\"", "\"ink\"", "\"travel\"", "\"seconds\""})
    EXPECT_NE(one.out.find(key), std::string::npos) << key;
  for (const CliRun* run : {&one, &two})  // the outline's topology is timed on either path
    EXPECT_NE(run->out.find("\"topology\""), std::string::npos) << run->out;
}

// --tone-map chooses the tonal value map (recorded in the provenance), --tone-out
// writes the target tone as a PNG of the page's pixel size; bad maps are refused.
TEST(Cli, ToneMapAndToneOut) {
  std::string dir = test::tempDir("cli");
  std::string model = test::dataPath("spot.obj");
  CliRun triple = hatch(model + " -o " + dir + "/t.svg --tone-map triple --tone-out " + dir + "/t.png --stats" + kFast,
                        dir);
  ASSERT_EQ(triple.code, 0) << triple.err;
  EXPECT_NE(triple.out.find("\"diagonal\""), std::string::npos);  // the third family's pass
  const std::string png = slurp(dir + "/t.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) {
    return (unsigned char)png[at] << 24 | (unsigned char)png[at + 1] << 16 | (unsigned char)png[at + 2] << 8 |
           (unsigned char)png[at + 3];
  };
  EXPECT_EQ(be32(16), 800);  // IHDR width and height: the 800 x 800 px page
  EXPECT_EQ(be32(20), 800);
  EXPECT_NE(slurp(dir + "/t.svg").find("toneMap=triple;smooth"), std::string::npos);
  CliRun plain = hatch(model + " -o " + dir + "/p.svg" + kFast, dir);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(slurp(dir + "/p.svg").find("toneMap=smooth;smooth"), std::string::npos);
  EXPECT_NE(test::svgBody(slurp(dir + "/t.svg")), test::svgBody(slurp(dir + "/p.svg")));

  writeText(dir + "/bad.toml", "name = \"x\"\n[[level]]\ncosine = 0.5\ntone = 0\nfamilies = 0\n");
  CliRun bad = hatch(model + " -o " + dir + "/x.svg --tone-map " + dir + "/bad.toml", dir);
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("bad.toml"), std::string::npos) << bad.err;
  EXPECT_EQ(hatch(model + " -o " + dir + "/x.svg --tone-map sepia", dir).code, 2);
  EXPECT_EQ(hatch(model + " -o " + dir + "/x.svg --tone-out " + dir + "/x.svg", dir).code, 2);
  EXPECT_FALSE(fs::exists(dir + "/x.svg"));
}

TEST(Cli, WritesPdfPngAndFrames) {
  std::string dir = test::tempDir("cli");
  std::string model = test::dataPath("spot.obj");
  for (const char* ext : {"pdf", "png"}) {
    CliRun r = hatch(model + " -o " + dir + "/s." + ext + kFast, dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_GT(fs::file_size(dir + "/s." + ext), 1000u);
  }
  CliRun r = hatch(model + " -o " + dir + "/f.svg --frames 2 --particles 1500 --steps 4", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/f-0002.svg"));
  EXPECT_TRUE(fs::exists(dir + "/f-0004.svg"));
}

}  // namespace
}  // namespace hatch
