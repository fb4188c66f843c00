// compareDrawings: identical drawings are within tolerance, rounding noise is, a
// moved stroke or a changed spacing is not, and the layer that changed is named.

#include <gtest/gtest.h>

#include <cairo.h>

#include <random>

#include "hatch/compare/compare.h"
#include "hatch/core/error.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

// Hatching: horizontal lines `spacing` mm apart over a 60 x 40 mm patch of a 100 mm page.
PlotLayer hatching(const std::string& name, double spacing, double x0 = 20) {
  PlotLayer l{name, {}};
  for (double y = 30; y <= 70; y += spacing) l.strokes.push_back({Vec2(x0, y), Vec2(x0 + 30, y + 0.2), Vec2(x0 + 60, y)});
  return l;
}

PlotDrawing sample(double spacing = 1.2) {
  PlotDrawing d;
  d.width = d.height = 100;
  d.layers.push_back({"1 outline", {{Vec2(10, 10), Vec2(90, 10), Vec2(90, 90), Vec2(10, 90), Vec2(10, 10)}}});
  d.layers.push_back(hatching("2 hatch", spacing));
  d.layers.push_back(hatching("3 cross", 2 * spacing, 30));
  return d;
}

const LayerComparison& layer(const Comparison& c, const std::string& name) {
  for (const auto& l : c.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

TEST(Compare, IdenticalDrawingsAreWithinWithNoDifference) {
  const Comparison c = compareDrawings(sample(), sample());
  EXPECT_TRUE(c.within()) << formatComparison(c, {});
  for (const auto& l : c.layers) {
    EXPECT_EQ(l.maxDiff, 0);
    EXPECT_EQ(l.strokesA, l.strokesB);
  }
  EXPECT_NE(formatComparison(c, {}).find("same within tolerance 0.05"), std::string::npos);
}

TEST(Compare, RoundingNoiseIsWithin) {
  PlotDrawing b = sample();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);  // a hundredth of a millimetre
  for (auto& l : b.layers)
    for (auto& s : l.strokes)
      for (Vec2& p : s) p += Vec2(noise(rng), noise(rng));
  const Comparison c = compareDrawings(sample(), b);
  EXPECT_TRUE(c.within()) << formatComparison(c, {});
}

TEST(Compare, AMovedStrokeIsBeyondInItsLayerOnly) {
  PlotDrawing b = sample();
  for (Vec2& p : b.layers[1].strokes[5]) p.x() += 8;  // one hatching line, 8 mm to the right
  const Comparison c = compareDrawings(sample(), b);
  EXPECT_FALSE(c.within());
  EXPECT_NE(layer(c, "2 hatch").beyond, "") << formatComparison(c, {});
  EXPECT_EQ(layer(c, "1 outline").beyond, "");
  EXPECT_EQ(layer(c, "3 cross").beyond, "");
  EXPECT_NEAR(layer(c, "2 hatch").inkA, layer(c, "2 hatch").inkB, 1e-9);  // same ink: the raster saw it
  const std::string report = formatComparison(c, {});
  EXPECT_NE(report.find("layer \"2 hatch\": strokes 34 / 34"), std::string::npos) << report;
  EXPECT_NE(report.find("DIFFERENT: 1 of 3 layers"), std::string::npos) << report;
  // A tolerance wide enough lets it pass.
  CompareParams loose;
  loose.tolerance = 0.5;
  EXPECT_TRUE(compareDrawings(sample(), b, loose).within());
}

// `layers` copies of the sample's hatching on an A0 page, each its own layer.
PlotDrawing manyLayers(size_t layers) {
  PlotDrawing d;
  d.width = 841, d.height = 1189;
  for (size_t i = 0; i < layers; ++i) d.layers.push_back(hatching("pen " + std::to_string(i), 1.2, 20 + 0.7 * i));
  return d;
}

TEST(Compare, ManyLayersOnALargePageAreComparedAtALowerResolution) {
  // 20 layers of A0 at 3.4 px/mm: 20 x 12 Mpx of raster (about 50 s); at 1.6 px/mm a moved line is still seen.
  PlotDrawing b = manyLayers(20);
  for (Vec2& p : b.layers[7].strokes[5]) p.x() += 8;
  const Comparison c = compareDrawings(manyLayers(20), b);
  EXPECT_FALSE(c.within());
  for (const LayerComparison& l : c.layers) EXPECT_EQ(l.beyond.empty(), l.name != "pen 7") << formatComparison(c, {});
}

TEST(Compare, LayersBeyondTheRasterWorkAtOnePixelPerMmAreRefused) {
  try {
    compareDrawings(manyLayers(200), manyLayers(200));
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("200 layers on a 841 x 1189 mm page"), std::string::npos) << e.what();
  }
}

TEST(Compare, AChangedSpacingIsBeyond) {
  const Comparison c = compareDrawings(sample(1.2), sample(1.3));
  EXPECT_FALSE(c.within());
  EXPECT_NE(layer(c, "2 hatch").beyond, "");
}

TEST(Compare, MissingAndReorderedLayersAreBeyond) {
  PlotDrawing fewer = sample();
  fewer.layers.pop_back();
  const Comparison c = compareDrawings(sample(), fewer);
  EXPECT_FALSE(c.within());
  EXPECT_EQ(layer(c, "3 cross").beyond, "only in A");
  PlotDrawing swapped = sample();
  std::swap(swapped.layers[1], swapped.layers[2]);
  const Comparison s = compareDrawings(sample(), swapped);
  EXPECT_FALSE(s.sameOrder);
  EXPECT_FALSE(s.within());
  EXPECT_NE(formatComparison(s, {}).find("layer order: DIFFERENT"), std::string::npos);
  PlotDrawing bigger = sample();
  bigger.width = 120;
  EXPECT_FALSE(compareDrawings(sample(), bigger).within());
}

TEST(Compare, DifferencePngShowsEachSideInItsColour) {
  PlotDrawing b = sample();
  for (Vec2& p : b.layers[1].strokes[5]) p.x() += 8;
  const std::string path = test::tempDir("compare") + "/diff.png";
  writeDifferencePng(sample(), b, path);
  cairo_surface_t* img = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img), 400);  // 100 mm at 4 px/mm
  int red = 0, blue = 0, black = 0;
  const unsigned char* data = cairo_image_surface_get_data(img);
  for (int y = 0; y < cairo_image_surface_get_height(img); ++y)
    for (int x = 0; x < cairo_image_surface_get_width(img); ++x) {
      const uint32_t px = reinterpret_cast<const uint32_t*>(data + y * cairo_image_surface_get_stride(img))[x];
      const int r = (px >> 16) & 255, g = (px >> 8) & 255, b = px & 255;
      red += r > 200 && g < 128 && b < 128, blue += b > 200 && g < 128 && r < 128, black += r < 128 && g < 128 && b < 128;
    }
  cairo_surface_destroy(img);
  EXPECT_GT(red, 50);    // the line where it was (only in A)
  EXPECT_GT(blue, 50);   // where it went (only in B)
  EXPECT_GT(black, 500); // everything else
  EXPECT_THROW(compareDrawings(sample(), b, CompareParams{-1}), Error);
}

}  // namespace
}  // namespace hatch
