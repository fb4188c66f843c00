#pragma once
// `hatch compare`: two plotter drawings compared layer by layer (names and order,
// stroke counts, ink length) and by their blurred ink density on a raster of the page.

#include <string>
#include <vector>

#include "hatch/compare/plot_svg.h"

namespace hatch {

struct CompareParams {
  // One knob, T: a layer is beyond tolerance when its ink length differs by more than
  // T (relative), its stroke count by more than 4 T (relative) and 2 strokes, or its
  // blurred ink density by more than T somewhere (max) or T / 10 on average over the page.
  double tolerance = 0.05;
  double pixelsPerMm = 4;   // raster resolution (lowered so the longer page side has <= kMaxRasterSide)
  double blurMm = 1.0;      // Gaussian sigma: wider than hatching's spacing, so the density is the tone
  double inkWidthMm = 0.35; // every stroke is drawn this wide (the SVG's stroke widths are ignored)
};

inline constexpr int kMaxRasterSide = 4096;
// Each layer's density is measured on its own raster, so the time grows with layers x
// pixels (about 2.5 s of CPU per layer of a 4096 px square): past kMaxRasterWork pixels
// in all (three layers of the largest page) the resolution is lowered, the blur keeping
// its width in mm, down to kMinPixelsPerMm; a comparison that needs more is refused.
inline constexpr double kMaxRasterWork = 3.0 * kMaxRasterSide * kMaxRasterSide;
inline constexpr double kMinPixelsPerMm = 1;

struct LayerComparison {
  std::string name;               // "" for strokes outside every layer
  bool inA = false, inB = false;
  size_t strokesA = 0, strokesB = 0;
  double inkA = 0, inkB = 0;      // mm
  double meanDiff = 0, maxDiff = 0;  // blurred ink density (0: no ink, 1: covered), |A - B| over the page
  std::string beyond;             // why the layer is beyond tolerance; "" when within
};

struct Comparison {
  double widthA = 0, heightA = 0, widthB = 0, heightB = 0;  // pages, mm
  bool samePage = true;           // sizes within 0.1%
  bool sameOrder = true;          // the common layers come in the same order
  std::vector<LayerComparison> layers;  // A's layers in order, then those only in B
  bool within() const;
};

// Throws Error(Usage) on a tolerance < 0 or non-positive raster parameters.
Comparison compareDrawings(const PlotDrawing& a, const PlotDrawing& b, const CompareParams& params = {});

// The report: a page line (when the pages differ), an order line (when the order
// differs), one line per layer, and a verdict line ("same within tolerance T" or
// "DIFFERENT: n of m layers beyond tolerance T").
std::string formatComparison(const Comparison& c, const CompareParams& params);

// A PNG of the page at params' resolution: ink only in A red, only in B blue, in both
// black. Written atomically; throws Error(Output) when it cannot be written.
void writeDifferencePng(const PlotDrawing& a, const PlotDrawing& b, const std::string& path,
                        const CompareParams& params = {});

}  // namespace hatch
