// The plotter features through the real binary: --plotter and --paper checks, the
// "plot" estimate in --stats, HPGL read back against the SVG, --split-ink.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_run.h"
#include "hatch/plot/split_ink.h"
#include "svg_layers.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::hatch;
using test::lines;
using test::slurp;
using test::writeText;
using test::Polyline;
using test::SvgLayer;
using test::svgLayers;

const char* kFast = " --particles 1500 --steps 5";

// HPGL read back: strokes (PU start + PD points) in mm, pens selected in order.
struct Hpgl {
  std::vector<Polyline> strokes;
  std::vector<int> pens;
  bool initialised = false;
};
Hpgl parseHpgl(const std::string& text) {
  Hpgl h;
  std::array<double, 2> at{0, 0};
  std::stringstream in(text);
  for (std::string cmd; std::getline(in, cmd, ';');) {
    cmd.erase(0, cmd.find_first_not_of(" \n"));
    if (cmd.size() < 2) continue;
    const std::string op = cmd.substr(0, 2);
    std::vector<double> v;
    std::stringstream args(cmd.substr(2));
    for (std::string a; std::getline(args, a, ',');) v.push_back(std::stod(a) / 40.0);  // 40 units per mm
    if (op == "IN") h.initialised = true;
    if (op == "SP") h.pens.push_back(static_cast<int>(std::lround(v.at(0) * 40)));
    if (op == "PU" && v.size() >= 2) at = {v[v.size() - 2], v.back()};
    if (op == "PD") {
      Polyline p{{at}};
      for (size_t k = 0; k + 1 < v.size(); k += 2) p.points.push_back({v[k], v[k + 1]});
      at = p.points.back();
      h.strokes.push_back(p);
    }
  }
  return h;
}

// Every "plot" object of --stats, in order (layers first, the total last).
struct PlotStats {
  double seconds, drawn, travel;
  long lifts;
};
std::vector<PlotStats> plotStats(const std::string& json) {
  std::vector<PlotStats> all;
  auto number = [&](const std::string& key, size_t from) {
    return std::stod(json.substr(json.find("\"" + key + "\": ", from) + key.size() + 4));
  };
  for (size_t at = json.find("\"plot\": {"); at != std::string::npos; at = json.find("\"plot\": {", at + 1))
    all.push_back({number("seconds", at), number("drawn_mm", at), number("travel_mm", at),
                   static_cast<long>(number("lifts", at))});
  return all;
}

TEST(CliPlotter, PaperMustFitThePlotter) {
  const std::string dir = test::tempDir("cli-plotter");
  const std::string model = test::dataPath("spot.obj") + " -o " + dir + "/a.svg" + kFast;
  for (const std::string& bad : {std::string("--paper a4"), std::string("--paper a3,landscape"),
                                 std::string("--paper a4 --plotter grbl"), std::string("--paper a5"),
                                 std::string("--paper a4,landscape --size 100,100mm"),
                                 std::string("--plotter no-such-plotter"), std::string("--split-ink 50")}) {
    const CliRun r = hatch(model + " " + bad, dir);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << bad << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/a.svg")) << bad;
  }
  EXPECT_NE(hatch(model + " --paper a4", dir).err.find("landscape"), std::string::npos);  // says how to fix it
  for (const char* good : {"--paper a4,landscape", "--paper a3,landscape --plotter axidraw-a3",
                           "--paper 180x180mm --plotter grbl"}) {
    const CliRun r = hatch(model + " " + good, dir);
    EXPECT_EQ(r.code, 0) << good << "\n" << r.err;
  }
  const std::string svg = slurp(dir + "/a.svg");  // the last: 180 x 180 mm
  EXPECT_NE(svg.find("width=\"180mm\" height=\"180mm\" viewBox=\"0 0 180 180\""), std::string::npos);
  // A profile given as a file; a broken one fails with exit 1 naming the file
  writeText(dir + "/broken.toml", "draw_speed_mm_s = 50\n");
  const CliRun broken = hatch(model + " --plotter " + dir + "/broken.toml", dir);
  EXPECT_EQ(broken.code, 1) << broken.err;
  EXPECT_NE(broken.err.find("broken.toml"), std::string::npos) << broken.err;
}

TEST(CliPlotter, StatsEstimateThePlotPerLayerAndInTotal) {
  const std::string dir = test::tempDir("cli-plotter");
  const std::string base = test::dataPath("spot.obj") + " --paper a4,landscape --stats" + std::string(kFast);
  const CliRun axi = hatch(base + " -o " + dir + "/s.svg", dir);
  ASSERT_EQ(axi.code, 0) << axi.err;
  EXPECT_NE(axi.out.find("\"plotter\": \"axidraw-v3\""), std::string::npos);  // the default
  const std::vector<PlotStats> plot = plotStats(axi.out);
  const std::vector<SvgLayer> layers = svgLayers(slurp(dir + "/s.svg"));
  ASSERT_EQ(plot.size(), layers.size() + 1) << axi.out;
  PlotStats sum{0, 0, 0, 0};
  for (size_t i = 0; i < layers.size(); ++i) {
    EXPECT_NEAR(plot[i].drawn, layers[i].ink(), 1e-3 * layers[i].ink() + 0.5) << layers[i].label;
    EXPECT_EQ(plot[i].lifts, static_cast<long>(layers[i].strokes.size())) << layers[i].label;
    // No faster than drawing all the ink at top speed and lifting once per stroke
    EXPECT_GE(plot[i].seconds, plot[i].drawn / 50.22 + plot[i].lifts * (0.131 + 0.146) - 1e-6) << layers[i].label;
    sum.seconds += plot[i].seconds, sum.drawn += plot[i].drawn, sum.travel += plot[i].travel;
    sum.lifts += plot[i].lifts;
  }
  const PlotStats& total = plot.back();
  EXPECT_GT(total.seconds, 0);
  EXPECT_NEAR(total.seconds, sum.seconds, 1e-6 * sum.seconds);
  EXPECT_NEAR(total.drawn, sum.drawn, 1e-6 * sum.drawn);
  EXPECT_NEAR(total.travel, sum.travel, 1e-6 * sum.travel);
  EXPECT_EQ(total.lifts, sum.lifts);
  // The same drawing on GRBL's slow defaults takes longer; time follows the profile only
  const CliRun grbl = hatch(base + " --plotter grbl -o " + dir + "/g.svg", dir);
  ASSERT_EQ(grbl.code, 2) << "A4 landscape must not fit GRBL's 200 x 200 mm: " << grbl.err;
  const CliRun a3 = hatch(base + " --plotter axidraw-a3 -o " + dir + "/a3.svg", dir);
  ASSERT_EQ(a3.code, 0) << a3.err;
  EXPECT_NEAR(plotStats(a3.out).back().seconds, total.seconds, 1e-9 * total.seconds);  // same figures, other envelope
  const std::string slow = test::dataPath("spot.obj") + " --paper 180x130mm --stats" + std::string(kFast);
  const CliRun g = hatch(slow + " --plotter grbl -o " + dir + "/g.svg", dir);
  const CliRun v3 = hatch(slow + " -o " + dir + "/v.svg", dir);
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_GT(plotStats(g.out).back().seconds, 3 * plotStats(v3.out).back().seconds);
}

// One drawing written as SVG and as HPGL, both read back.
struct SvgAndHpgl {
  Hpgl hpgl;
  std::vector<SvgLayer> layers;
  std::vector<Polyline> svgStrokes;  // of every layer, in order
};
SvgAndHpgl svgAndHpgl(const std::string& args, const std::string& dir) {
  SvgAndHpgl out;
  EXPECT_EQ(hatch(args + " -o " + dir + "/d.svg", dir).code, 0);
  const CliRun r = hatch(args + " -o " + dir + "/d.hpgl", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  out.hpgl = parseHpgl(slurp(dir + "/d.hpgl"));
  out.layers = svgLayers(slurp(dir + "/d.svg"));
  for (const SvgLayer& l : out.layers) out.svgStrokes.insert(out.svgStrokes.end(), l.strokes.begin(), l.strokes.end());
  return out;
}

TEST(CliPlotter, HpglReadsBackAsTheSvgDrawing) {
  const std::string dir = test::tempDir("cli-plotter");
  const SvgAndHpgl d = svgAndHpgl(test::dataPath("spot.obj") + " --paper a4,landscape" + std::string(kFast), dir);
  const Hpgl& h = d.hpgl;
  const std::vector<Polyline>& svgStrokes = d.svgStrokes;
  EXPECT_TRUE(h.initialised);
  std::vector<int> pens;
  for (const SvgLayer& l : d.layers) pens.push_back(std::stoi(l.label));
  pens.push_back(0);  // SP0 at the end
  EXPECT_EQ(h.pens, pens);
  ASSERT_EQ(h.strokes.size(), svgStrokes.size());
  double svgInk = 0, hpglInk = 0;
  for (size_t i = 0; i < svgStrokes.size(); ++i) {
    const Polyline& s = svgStrokes[i];
    const Polyline& p = h.strokes[i];
    // Same start, with y flipped about the 210 mm page height (origin lower-left, y up)
    EXPECT_NEAR(p.points.front()[0], s.points.front()[0], 0.0126);
    EXPECT_NEAR(p.points.front()[1], 210.0 - s.points.front()[1], 0.0126);
    // Same length within the 0.025 mm rounding of each point
    EXPECT_NEAR(p.length(), s.length(), 0.036 * s.points.size() + 1e-9) << "stroke " << i;
    svgInk += s.length();
    hpglInk += p.length();
  }
  EXPECT_GT(svgInk, 1000);
  EXPECT_NEAR(hpglInk, svgInk, 1e-3 * svgInk);
}

// A portrait page goes onto the HP 7475A's landscape axes turned a quarter turn:
// X = 40 y, Y = 40 x (docs/plotting.md, HPGL), every point inside the sheet.
TEST(CliPlotter, HpglTurnsAPortraitPageOntoTheLandscapeAxes) {
  const std::string dir = test::tempDir("cli-plotter");
  const SvgAndHpgl d = svgAndHpgl(test::dataPath("spot.obj") + " --size 150,200mm" + std::string(kFast), dir);
  const Hpgl& h = d.hpgl;
  const std::vector<Polyline>& svgStrokes = d.svgStrokes;
  ASSERT_EQ(h.strokes.size(), svgStrokes.size());
  ASSERT_GT(h.strokes.size(), 10u);
  for (size_t i = 0; i < svgStrokes.size(); ++i) {
    const Polyline& s = svgStrokes[i];
    EXPECT_NEAR(h.strokes[i].points.front()[0], s.points.front()[1], 0.0126) << i;  // X along the page's height
    EXPECT_NEAR(h.strokes[i].points.front()[1], s.points.front()[0], 0.0126) << i;  // Y along its width
    EXPECT_NEAR(h.strokes[i].length(), s.length(), 0.036 * s.points.size() + 1e-9) << i;
    for (const auto& q : h.strokes[i].points) {
      EXPECT_GE(q[0], 0.0);
      EXPECT_LE(q[0], 200.0);  // the long side along X
      EXPECT_GE(q[1], 0.0);
      EXPECT_LE(q[1], 150.0);
    }
  }
}

TEST(CliPlotter, SplitInkCutsEachLayerIntoOrderedParts) {
  const std::string dir = test::tempDir("cli-plotter");
  const std::string args = test::dataPath("spot.obj") + " --paper a4,landscape --layers hatch" + std::string(kFast);
  ASSERT_EQ(hatch(args + " -o " + dir + "/whole.svg", dir).code, 0);
  const CliRun r = hatch(args + " --split-ink 1m --stats -o " + dir + "/split.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<SvgLayer> whole = svgLayers(slurp(dir + "/whole.svg"));
  const std::vector<SvgLayer> parts = svgLayers(slurp(dir + "/split.svg"));
  ASSERT_EQ(whole.size(), 1u);
  const int n = static_cast<int>(std::ceil(whole[0].ink() / 1000.0));
  ASSERT_GE(n, 2) << "the hatch layer should need several refills of 1 m";
  ASSERT_GE(static_cast<int>(parts.size()), n);
  std::vector<Polyline> joined;
  for (size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(parts[i].label, "2 hatch (" + partLetters(i) + " of " + partLetters(parts.size() - 1) + ")");
    EXPECT_LE(parts[i].ink(), 1000.0 + 0.01 * parts[i].strokes.size());  // 3-decimal SVG rounding
    joined.insert(joined.end(), parts[i].strokes.begin(), parts[i].strokes.end());
  }
  ASSERT_EQ(joined.size(), whole[0].strokes.size());  // cut at stroke boundaries, order kept
  for (size_t i = 0; i < joined.size(); ++i) EXPECT_EQ(joined[i].points, whole[0].strokes[i].points) << i;
  EXPECT_EQ(plotStats(r.out).size(), parts.size() + 1);  // one estimate per part
}

}  // namespace
}  // namespace hatch
