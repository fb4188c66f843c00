#pragma once
// The drawing model: the only thing the writers see.
// Coordinates are drawing units: the SVG viewBox units, which equal the page
// unit (--size 210,297mm gives a 210 x 297 viewBox, one unit = one millimetre).
// x grows to the right, y grows downward; (0,0) is the top-left corner.

#include <string>
#include <vector>

#include "hatch/core/types.h"

namespace hatch {

struct Stroke {
  std::vector<Vec2> points;   // a polyline, at least two points
  std::vector<double> widths; // empty: the layer's pen width; else one width per point
                              // (drawing units), used by PDF/PNG for tapering and thick
                              // strokes. SVG for plotters ignores it (one pen, one width).
};

// Roles, in pen order. The number is the pen a plotter tool (vpype, AxiDraw) reads.
enum class LayerRole { Outline = 1, Hatch = 2, Cross = 3, Silhouette = 4 };

struct Layer {
  LayerRole role = LayerRole::Outline;
  int pen = 1;              // leading number of the Inkscape label
  std::string name;         // "outline", "hatch", "cross", "silhouette"
  double width = 0.35;      // pen width, drawing units
  Vec3 color = Vec3::Zero();  // ink colour, RGB in [0, 1], for the PDF/PNG preview (the SVG stays black)
  std::vector<Stroke> strokes;
};

struct Drawing {
  double width = 800, height = 800;  // viewBox size, drawing units
  std::string unit = "px";           // "px", "mm" or "in": the physical unit of width/height
  std::string title;                 // model name (writers escape it)
  std::string description;           // e.g. the command line (writers escape it)
  std::vector<Layer> layers;         // in pen order
};

// "1 outline" etc.
std::string layerLabel(const Layer& layer);
// A layer with the conventional pen number and name for `role`.
Layer makeLayer(LayerRole role, double width);

// Arc length of a polyline (the sum of its segment lengths, in order); 0 for fewer
// than two points.
double polylineLength(const std::vector<Vec2>& points);

// Physical size of one drawing unit in inches (px: 1/96, mm: 1/25.4, in: 1).
double inchesPerUnit(const std::string& unit);

}  // namespace hatch
