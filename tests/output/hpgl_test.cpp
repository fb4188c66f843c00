// HPGL: plotter units, the HP 7475A's lower-left origin, pens, dots.

#include <gtest/gtest.h>

#include "hatch/core/error.h"
#include "hatch/output/write.h"

namespace hatch {
namespace {

Drawing pageMm(double w, double h) {
  Drawing d;
  d.width = w;
  d.height = h;
  d.unit = "mm";
  return d;
}

TEST(Hpgl, UnitsOriginAndPens) {
  Drawing d = pageMm(100, 50);
  d.layers.push_back(makeLayer(LayerRole::Outline, 0.3));
  d.layers[0].strokes.push_back({{{0, 0}, {10, 0}, {10, 0.0001}, {10, 5}}, {}});  // a point repeated in plotter units
  d.layers.push_back(makeLayer(LayerRole::Hatch, 0.3));
  d.layers[1].strokes.push_back({{{1, 49}, {1, 49}}, {}});  // a dot
  d.layers[1].strokes.push_back({{{2, 2}}, {}});            // fewer than two points: skipped
  EXPECT_EQ(hpglString(d),
            "IN;\n"
            "SP1;\n"
            "PU0,2000;PD400,2000,400,1800;\n"
            "SP2;\n"
            "PU40,40;PD40,40;\n"
            "PU;SP0;\n");
}

// A portrait page is turned onto the 7475A's landscape axes: X along the page's
// height, Y along its width, the top-left corner on the origin, not mirrored.
TEST(Hpgl, PortraitPagesAreTurnedOntoTheLandscapeAxes) {
  Drawing d = pageMm(50, 100);
  d.layers.push_back(makeLayer(LayerRole::Outline, 0.3));
  d.layers[0].strokes.push_back({{{0, 0}, {50, 0}, {0, 100}}, {}});  // top edge, then to the bottom-left corner
  EXPECT_EQ(hpglString(d),
            "IN;\n"
            "SP1;\n"
            "PU0,0;PD0,2000,4000,0;\n"
            "PU;SP0;\n");
  // Not mirrored: the page's triangle turns clockwise as seen (y down: cross > 0) and so
  // does the plotter's (y up: cross of (0,2000) and (4000,0) < 0)
  // A square page keeps the landscape mapping (Y = H - y)
  Drawing sq = pageMm(50, 50);
  sq.layers.push_back(makeLayer(LayerRole::Outline, 0.3));
  sq.layers[0].strokes.push_back({{{0, 0}, {10, 0}}, {}});
  EXPECT_NE(hpglString(sq).find("PU0,2000;PD400,2000;"), std::string::npos);
}

TEST(Hpgl, InchesAndPixelsAreConverted) {
  Drawing d = pageMm(2, 1);
  d.unit = "in";
  d.layers.push_back(makeLayer(LayerRole::Outline, 0.01));
  d.layers[0].strokes.push_back({{{0, 1}, {1, 1}}, {}});
  EXPECT_NE(hpglString(d).find("PU0,0;PD1016,0;"), std::string::npos);  // 1 in = 25.4 mm = 1016 units
  d.unit = "px";
  d.width = 192, d.height = 96;
  d.layers[0].strokes[0].points = {{0, 96}, {96, 96}};
  EXPECT_NE(hpglString(d).find("PU0,0;PD1016,0;"), std::string::npos);  // 96 px = 1 in
  d.layers[0].strokes[0].points[1].x() = std::nan("");
  EXPECT_THROW(hpglString(d), Error);
  EXPECT_EQ(outputFormatFor("a/b.HPGL"), OutputFormat::Hpgl);
  EXPECT_EQ(outputFormatFor("b.plt"), OutputFormat::Hpgl);
}

}  // namespace
}  // namespace hatch
