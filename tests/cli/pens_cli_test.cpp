// --pens-by through the real binary: pens per OBJ material, OBJ group and PLY face
// colour, on two unit spheres side by side (tests/data/parts/make_models.py: the
// first part is the left sphere, the second the right one).

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "cli_run.h"
#include "png_pixels.h"
#include "hatch/plot/split_ink.h"
#include "mesh_suite.h"
#include "svg_layers.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::hatch;
using test::Polyline;
using test::readPng;
using test::Rgb;
using test::slurp;
using test::SvgLayer;
using test::svgLayers;

const char* kArgs = " --paper a4,landscape --particles 1500 --steps 5";

std::string partsModel(const std::string& file) { return std::string(HATCH_TEST_DATA_DIR) + "/parts/" + file; }

std::vector<std::string> labels(const std::vector<SvgLayer>& layers) {
  std::vector<std::string> out;
  for (const SvgLayer& l : layers) out.push_back(l.label);
  return out;
}

// A part name as the labels write it: ASCII digits as fullwidth digits U+FF10..U+FF19.
std::string fullwidth(const std::string& name) {
  std::string out;
  for (char c : name) out += c >= '0' && c <= '9' ? std::string("\xEF\xBC") + char(0x90 + (c - '0')) : std::string(1, c);
  return out;
}

// The layer number vpype reads: every ASCII digit of the label (vpype/io.py,
// read_multilayer_svg); AxiDraw reads the leading number.
int vpypeLayer(const std::string& label) {
  std::string digits;
  for (char c : label)
    if (c >= '0' && c <= '9') digits += c;
  return std::stoi(digits);
}

struct XRange {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
};
XRange xRange(const SvgLayer& layer) {
  XRange r;
  for (const Polyline& s : layer.strokes)
    for (const auto& p : s.points) r.lo = std::min(r.lo, p[0]), r.hi = std::max(r.hi, p[0]);
  return r;
}

// Checks the drawing of a two-part model: outline, then hatch, cross, silhouette of
// the left part (pens 2-4) and of the right part (pens 5-7), pens in order and read the
// same by AxiDraw and vpype; every stroke of a part's layers lies on its sphere (all of
// the left part's ink left of all of the right part's), and no ink is lost to the cuts.
void expectTwoParts(const std::string& svg, const std::string& left, const std::string& right, double wholeInk) {
  const std::vector<SvgLayer> layers = svgLayers(svg);
  const std::vector<std::string> expected = {"1 outline",        "2 hatch " + left,  "3 cross " + left,
                                             "4 silhouette " + left, "5 hatch " + right, "6 cross " + right,
                                             "7 silhouette " + right};
  ASSERT_EQ(labels(layers), expected);
  XRange l, r;
  double ink = 0;
  for (size_t i = 0; i < layers.size(); ++i) {
    EXPECT_EQ(std::stoi(layers[i].label), static_cast<int>(i + 1));
    EXPECT_EQ(vpypeLayer(layers[i].label), static_cast<int>(i + 1)) << layers[i].label;
    ink += layers[i].ink();
    if (i == 0) continue;
    EXPECT_GT(layers[i].strokes.size(), 0u) << layers[i].label;
    const XRange x = xRange(layers[i]);
    XRange& side = i <= 3 ? l : r;
    side.lo = std::min(side.lo, x.lo), side.hi = std::max(side.hi, x.hi);
  }
  EXPECT_LT(l.hi, r.lo) << "the left part's strokes reach x = " << l.hi << ", the right part's start at " << r.lo;
  EXPECT_NEAR(ink, wholeInk, 1e-3 * wholeInk + 0.05);  // 3-decimal SVG rounding
}

double totalInk(const std::string& svg) {
  double ink = 0;
  for (const SvgLayer& l : svgLayers(svg)) ink += l.ink();
  return ink;
}

TEST(CliPens, TwoMaterialsPlotWithTwoSetsOfPens) {
  const std::string dir = test::tempDir("cli-pens");
  const std::string model = partsModel("two_materials.obj") + kArgs;
  ASSERT_EQ(hatch(model + " -o " + dir + "/one.svg", dir).code, 0);
  const CliRun r = hatch(model + " --pens-by material --stats -o " + dir + "/m.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // "blue_2": its digit is written fullwidth in the label, so vpype reads pen 5, not 52
  expectTwoParts(slurp(dir + "/m.svg"), "red paint", fullwidth("blue_2"), totalInk(slurp(dir + "/one.svg")));
  EXPECT_NE(r.out.find("\"parts\": [\"red paint\", \"blue_2\"]"), std::string::npos) << r.out.substr(0, 400);
  // A material library that is not there is no error: the names still make the pens
  const CliRun missing = hatch(partsModel("missing_mtl.obj") + kArgs + " --pens-by material -o " + dir + "/x.svg", dir);
  ASSERT_EQ(missing.code, 0) << missing.err;
  expectTwoParts(slurp(dir + "/x.svg"), "red paint", fullwidth("blue_2"), totalInk(slurp(dir + "/one.svg")));
  // Unknown value: usage error
  const CliRun bad = hatch(model + " --pens-by texture -o " + dir + "/b.svg", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(fs::exists(dir + "/b.svg"));
}

TEST(CliPens, GroupsAndFaceColoursMakeTheParts) {
  const std::string dir = test::tempDir("cli-pens");
  const std::string groups = partsModel("groups.obj") + kArgs;
  ASSERT_EQ(hatch(groups + " -o " + dir + "/one.svg", dir).code, 0);
  const double ink = totalInk(slurp(dir + "/one.svg"));
  const CliRun g = hatch(groups + " --pens-by group -o " + dir + "/g.svg", dir);
  ASSERT_EQ(g.code, 0) << g.err;
  expectTwoParts(slurp(dir + "/g.svg"), fullwidth("Part.001"), fullwidth("Part.002"), ink);
  // Both groups use one material: by material, one set of pens
  const CliRun m = hatch(groups + " --pens-by material -o " + dir + "/m.svg", dir);
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(labels(svgLayers(slurp(dir + "/m.svg"))),
            (std::vector<std::string>{"1 outline", "2 hatch same", "3 cross same", "4 silhouette same"}));
  // A PLY triangle soup with uchar face colours (200,30,30) and (30,60,220)
  const std::string ply = partsModel("face_colors.ply") + kArgs;
  ASSERT_EQ(hatch(ply + " -o " + dir + "/ply.svg", dir).code, 0);
  const CliRun c = hatch(ply + " --pens-by color -o " + dir + "/c.svg", dir);
  ASSERT_EQ(c.code, 0) << c.err;
  expectTwoParts(slurp(dir + "/c.svg"), fullwidth("#c81e1e"), fullwidth("#1e3cdc"), totalInk(slurp(dir + "/ply.svg")));
}

// A model without materials (or an STL) has one part, "default": the drawing is the
// one without --pens-by, stroke for stroke, under pens 1-4.
TEST(CliPens, AModelWithoutMaterialsHasOnePart) {
  const std::string dir = test::tempDir("cli-pens");
  const std::string model = test::dataPath("spot.obj") + kArgs;
  ASSERT_EQ(hatch(model + " -o " + dir + "/one.svg", dir).code, 0);
  const CliRun r = hatch(model + " --pens-by material --stats -o " + dir + "/m.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"parts\": [\"default\"]"), std::string::npos);
  const std::vector<SvgLayer> one = svgLayers(slurp(dir + "/one.svg")), m = svgLayers(slurp(dir + "/m.svg"));
  EXPECT_EQ(labels(m), (std::vector<std::string>{"1 outline", "2 hatch default", "3 cross default",
                                                 "4 silhouette default"}));
  ASSERT_EQ(m.size(), one.size());
  for (size_t i = 0; i < m.size(); ++i) {
    ASSERT_EQ(m[i].strokes.size(), one[i].strokes.size()) << m[i].label;
    for (size_t k = 0; k < m[i].strokes.size(); ++k) EXPECT_EQ(m[i].strokes[k].points, one[i].strokes[k].points);
  }
}

// --split-ink on top: every part of a pen keeps the pen's number, labels in letters.
TEST(CliPens, InkBudgetsSplitEachPartsPensUnderTheirNumbers) {
  const std::string dir = test::tempDir("cli-pens");
  const CliRun r = hatch(partsModel("two_materials.obj") + kArgs +
                             " --pens-by material --layers hatch --split-ink 1m -o " + dir + "/s.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<SvgLayer> layers = svgLayers(slurp(dir + "/s.svg"));
  ASSERT_GE(layers.size(), 4u);
  int previous = 0;
  size_t index = 0;
  for (size_t i = 0; i < layers.size(); ++i) {
    const int pen = std::stoi(layers[i].label);
    EXPECT_TRUE(pen == 2 || pen == 5) << layers[i].label;
    EXPECT_GE(pen, previous);  // in pen order, the parts of one pen together
    index = pen == previous ? index + 1 : 0;
    previous = pen;
    EXPECT_EQ(vpypeLayer(layers[i].label), pen) << layers[i].label;
    const std::string name = pen == 2 ? "red paint" : fullwidth("blue_2");
    EXPECT_EQ(layers[i].label.rfind(std::to_string(pen) + " hatch " + name + " (" + partLetters(index) + " of ", 0), 0u)
        << layers[i].label;
    EXPECT_LE(layers[i].ink(), 1000.0 + 0.01 * layers[i].strokes.size());
  }
}

// The PNG preview inks each part's pens in the material's Kd colour: (0.8, 0.1, 0.1) on
// the left sphere, (0.1, 0.2, 0.9) on the right one; the outline stays black.
TEST(CliPens, ThePreviewInksEachPartInItsMaterialColour) {
  const std::string dir = test::tempDir("cli-pens");
  const CliRun r = hatch(partsModel("two_materials.obj") + kArgs + " --pens-by material --dpi 300 -o " + dir + "/m.png",
                         dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto png = readPng(dir + "/m.png");
  auto near = [](const Rgb& p, int r, int g, int b) {
    return std::abs(p.r - r) <= 3 && std::abs(p.g - g) <= 3 && std::abs(p.b - b) <= 3;
  };
  long red = 0, blue = 0;
  double redX = 0, blueX = 0, redMax = 0, blueMin = 1e9;
  for (size_t y = 0; y < png.size(); ++y)
    for (size_t x = 0; x < png[y].size(); ++x) {
      if (near(png[y][x], 204, 26, 26)) ++red, redX += x, redMax = std::max(redMax, double(x));
      if (near(png[y][x], 26, 51, 230)) ++blue, blueX += x, blueMin = std::min(blueMin, double(x));
    }
  ASSERT_GT(red, 1000);  // pens 0.35 mm = 4 pixels at 300 dpi: fully inked pixels in the pen's colour
  ASSERT_GT(blue, 1000);
  EXPECT_LT(redMax, blueMin);  // red only on the left sphere, blue only on the right one
}

}  // namespace
}  // namespace hatch
