// The SVG reader of hatch compare on SVGs hatch did not write: Inkscape layers,
// nested groups, every transform function, relative path commands, curves, units.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hatch/compare/plot_svg.h"
#include "hatch/core/error.h"

namespace hatch {
namespace {

const std::string kData = HATCH_COMPARE_DATA_DIR;

const PlotLayer& layer(const PlotDrawing& d, const std::string& name) {
  for (const PlotLayer& l : d.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

void expectPoint(const Vec2& p, double x, double y) {
  EXPECT_NEAR(p.x(), x, 1e-9) << p.transpose();
  EXPECT_NEAR(p.y(), y, 1e-9) << p.transpose();
}

PlotDrawing parse(const std::string& body, const std::string& root = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"") {
  return parsePlotSvg("<svg xmlns=\"http://www.w3.org/2000/svg\" " + root + ">" + body + "</svg>", "test.svg");
}

TEST(PlotSvg, InkscapeLayersNestedGroupsAndRelativeCommands) {
  const PlotDrawing d = readPlotSvg(kData + "/inkscape_layers.svg");
  EXPECT_DOUBLE_EQ(d.width, 210);
  EXPECT_DOUBLE_EQ(d.height, 148);
  ASSERT_EQ(d.layers.size(), 3u);  // the display:none layer and <defs> are not drawn
  EXPECT_EQ(d.layers[0].name, "frame");
  EXPECT_EQ(d.layers[1].name, "shading");
  EXPECT_EQ(d.layers[2].name, "curves");
  EXPECT_NEAR(inkLength(layer(d, "frame")), 636, 1e-9);
  const PlotLayer& shading = layer(d, "shading");
  ASSERT_EQ(shading.strokes.size(), 4u);
  // m 0,0 h 10 v 10 h -10 z under translate(20,30) scale(2): a closed 20 mm square at (20,30).
  ASSERT_EQ(shading.strokes[0].size(), 5u);
  expectPoint(shading.strokes[0][0], 20, 30);
  expectPoint(shading.strokes[0][2], 40, 50);
  expectPoint(shading.strokes[0][4], 20, 30);
  // A second M starts a second stroke.
  expectPoint(shading.strokes[2][1], 20 + 60, 30 + 20);
  EXPECT_NEAR(inkLength(shading), 80 + 4 * std::sqrt(50.0) + 20 + 3 * std::sqrt(125.0), 1e-9);
}

TEST(PlotSvg, CurvesAndArcsAreFlattenedToTheirLength) {
  const PlotDrawing d = readPlotSvg(kData + "/inkscape_layers.svg");
  const PlotLayer& curves = layer(d, "curves");
  ASSERT_EQ(curves.strokes.size(), 3u);
  const auto length = [](const std::vector<Vec2>& s) {
    double l = 0;
    for (size_t i = 1; i < s.size(); ++i) l += (s[i] - s[i - 1]).norm();
    return l;
  };
  EXPECT_NEAR(length(curves.strokes[0]), 2 * std::numbers::pi * 20, 0.01);
  EXPECT_NEAR(length(curves.strokes[2]), std::numbers::pi * 10, 0.01);
  expectPoint(curves.strokes[2].back(), 80, 120);
  // The half circle from (60,120) to (80,120), sweep 1 (clockwise on screen) passes over the top.
  double top = 1e9;
  for (const Vec2& p : curves.strokes[2]) top = std::min(top, p.y());
  EXPECT_NEAR(top, 110, 0.01);
  // C, S (reflected control), Q, T (reflected) end where the path data says.
  expectPoint(curves.strokes[1].front(), 100, 100);
  expectPoint(curves.strokes[1].back(), 180, 100);
}

TEST(PlotSvg, EveryTransformFunctionAndUnits) {
  const PlotDrawing d = readPlotSvg(kData + "/transforms.svg");
  EXPECT_NEAR(d.width, 101.6, 1e-9);
  EXPECT_NEAR(d.height, 50.8, 1e-9);
  ASSERT_EQ(d.layers.size(), 1u);
  EXPECT_EQ(d.layers[0].name, "");
  const auto& s = d.layers[0].strokes;
  ASSERT_EQ(s.size(), 6u);
  const double u = 0.254;  // mm per user unit: 4 in over 400
  expectPoint(s[0][0], 100 * u, 50 * u);
  expectPoint(s[0][1], 200 * u, 50 * u);
  expectPoint(s[1][1], 100 * u, 100 * u);   // rotate(90)
  expectPoint(s[2][0], 150 * u, 50 * u);    // rotate(90, 50, 0): the centre stays
  expectPoint(s[2][1], 150 * u, 100 * u);
  expectPoint(s[3][0], 200 * u, 150 * u);   // skewX(45): x + y
  expectPoint(s[4][1], 350 * u, 50 * u);    // matrix(...) scale(0.5, 2)
  expectPoint(s[4][2], 350 * u, 150 * u);
  expectPoint(s[4][3], 300 * u, 50 * u);    // polygon: closed
  EXPECT_NEAR(s[5][0].x(), 120 * u, 1e-9);  // ellipse: starts at cx + rx
}

TEST(PlotSvg, ViewBoxMeetCentresAndNoneStretches) {
  const std::string line = "<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"10\"/>";
  const PlotDrawing meet = parse(line, "width=\"200mm\" height=\"100mm\" viewBox=\"0 0 10 10\"");
  expectPoint(meet.layers[0].strokes[0][0], 50, 0);
  expectPoint(meet.layers[0].strokes[0][1], 150, 100);
  const PlotDrawing none = parse(line, "width=\"200mm\" height=\"100mm\" viewBox=\"0 0 10 10\" preserveAspectRatio=\"none\"");
  expectPoint(none.layers[0].strokes[0][1], 200, 100);
  const PlotDrawing px = parse(line, "width=\"96\" height=\"96\"");  // no viewBox: user units are px
  EXPECT_NEAR(px.width, 25.4, 1e-9);
  expectPoint(px.layers[0].strokes[0][1], 10 * 25.4 / 96, 10 * 25.4 / 96);
}

TEST(PlotSvg, PathSyntaxCornerCases) {
  // Implicit repeats, numbers run together ("-5-5", "1.5.5"), arc flags without separators.
  const PlotDrawing d = parse("<path d=\"M0,0 10,0 10,10 m5-5 l-5-5 M1.5.5 L2,2 M0 50 a5 5 0 015 5z\"/>");
  const auto& s = d.layers[0].strokes;
  ASSERT_EQ(s.size(), 4u);
  ASSERT_EQ(s[0].size(), 3u);
  expectPoint(s[0][2], 10, 10);
  expectPoint(s[1][0], 15, 5);
  expectPoint(s[1][1], 10, 0);
  expectPoint(s[2][0], 1.5, 0.5);
  expectPoint(s[3].back(), 0, 50);  // z closes back to the arc's start
}

TEST(PlotSvg, UseIsPlacedAndStrokesOutsideLayersKept) {
  const PlotDrawing d = parse(
      "<defs><path id=\"tick\" d=\"M0,0 L0,5\"/></defs><use href=\"#tick\" x=\"10\" y=\"20\"/>"
      "<g id=\"L\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" inkscape:groupmode=\"layer\""
      " inkscape:label=\"2 hatch\"><use xlink:href=\"#tick\" transform=\"translate(30,0)\"/></g>");
  ASSERT_EQ(d.layers.size(), 2u);
  EXPECT_EQ(d.layers[0].name, "");
  EXPECT_EQ(d.layers[1].name, "2 hatch");
  expectPoint(d.layers[0].strokes[0][1], 10, 25);
  expectPoint(d.layers[1].strokes[0][0], 30, 0);
}

TEST(PlotSvg, MalformedInputThrowsNamingTheFile) {
  for (const std::string& bad : {std::string("not xml at all"), std::string("<svg><path d=\"M0,0 L\"/></svg>"),
                                 std::string("<html/>"), std::string("<svg><g transform=\"spin(3)\"/></svg>"),
                                 std::string("<svg><path d=\"M0 0 X 3\"/></svg>"), std::string("<svg><polyline points=\"1,x\"/></svg>"),
                                 std::string("<svg><g transform=\"scale(1e300)\"><line x2=\"1e300\"/></g></svg>")}) {
    try {
      parsePlotSvg(bad, "bad.svg");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Input);
      EXPECT_NE(std::string(e.what()).find("bad.svg"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(readPlotSvg(kData + "/missing.svg"), Error);
}

// Levels 1..depth of groups, each holding ten <use> of the level below; level 0 is one short line.
std::string nestedUse(int depth) {
  std::string defs = "<defs><line id=\"l0\" x2=\"1\"/>";
  for (int level = 1; level <= depth; ++level) {
    defs += "<g id=\"l" + std::to_string(level) + "\">";
    for (int i = 0; i < 10; ++i)
      defs += "<use href=\"#l" + std::to_string(level - 1) + "\" y=\"" + std::to_string(i) + "\"/>";
    defs += "</g>";
  }
  return defs + "</defs><use href=\"#l" + std::to_string(depth) + "\"/>";
}

TEST(PlotSvg, NestedUseIsDrawnEveryTimeItIsPlaced) {
  const PlotDrawing d = parse(nestedUse(3));
  ASSERT_EQ(d.layers.size(), 1u);
  EXPECT_EQ(d.layers[0].strokes.size(), 1000u);
  EXPECT_NEAR(inkLength(d.layers[0]), 1000, 1e-9);
}

TEST(PlotSvg, UseThatMultipliesBeyondTheLimitIsRefused) {
  // 10^8 lines from a file of 2 kB (a "billion laughs" of <use>): refused with the cause, not drawn.
  const std::string svg = nestedUse(8);
  ASSERT_LT(svg.size(), 2100u);
  try {
    parse(svg);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Input);
    EXPECT_NE(std::string(e.what()).find("<use> references expand to more than 1000000 elements"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hatch
