#pragma once
// Reading any plotter SVG as polylines on the page, for `hatch compare`: paths
// (M L H V Z and their relative forms; C S Q T A flattened), polyline, polygon, line,
// rect (square corners), circle, ellipse and <use>, in groups and Inkscape layers, with
// every transform attribute (matrix, translate, scale, rotate, skewX, skewY) composed
// through the tree and the root's width/height/viewBox (preserveAspectRatio "none" or
// centred "meet") applied, so coordinates come out in millimetres from the page's
// top-left corner. Not read: text, images, fills, clip paths and masks, <defs>,
// <symbol> (except through <use>), elements with display none.

#include <string>
#include <string_view>
#include <vector>

#include "hatch/core/types.h"

namespace hatch {

struct PlotLayer {
  std::string name;                         // inkscape:label, else id; "" for strokes outside every layer
  std::vector<std::vector<Vec2>> strokes;   // polylines in mm, each with at least one point
};

struct PlotDrawing {
  double width = 0, height = 0;             // page size, mm (from width/height, else viewBox at 96 px/in,
                                            // else the drawing's extent from the origin)
  std::vector<PlotLayer> layers;            // the outermost layer groups in document order; strokes
                                            // outside every layer in a layer named "" at its first place
};

// Throws Error(Input) naming `name` and the cause: malformed XML (with the byte
// offset), no <svg> root, malformed path data, points or transforms, a non-finite
// coordinate, more than kMaxPlotPoints points, more than kMaxUsePlacements elements
// placed through <use>.
PlotDrawing parsePlotSvg(std::string_view text, const std::string& name);
// The same on a file: also throws Error(Input) if it is missing or unreadable.
PlotDrawing readPlotSvg(const std::string& path);

inline constexpr size_t kMaxPlotPoints = 50'000'000;
// Elements drawn through <use>, counted at every placement: nested <use> multiply (ten
// <use> of a group of ten <use> of ... is 10^depth elements from a file of a few hundred
// bytes), so a file that expands beyond this is refused before the work is done.
inline constexpr size_t kMaxUsePlacements = 1'000'000;

// Sum of polyline lengths, mm.
double inkLength(const PlotLayer& layer);

}  // namespace hatch
