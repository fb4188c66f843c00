// HPGL for older pen plotters (HP 7475A and its kin), from the same ordered
// strokes as the SVG.
//
// Coordinates: plotter units of 0.025 mm (40 per mm), integers. The HP 7475A takes
// its paper landscape only (A4, letter, A3 and tabloid all feed long edge along X)
// and puts its origin at the lower-left corner with X along the bottom edge and Y
// upward. A drawing point (x, y) in mm (y down from the top-left corner) goes to
//   landscape page (W >= H): X = round(40 x), Y = round(40 (H - y)), H the page height:
//                            the page as it is, its lower-left corner on the origin;
//   portrait page (H > W):   X = round(40 y), Y = round(40 x): the page turned a
//                            quarter turn counterclockwise onto the landscape sheet (its
//                            top edge along the sheet's left edge, its top-left corner
//                            on the origin), not mirrored; turn the sheet a quarter
//                            turn clockwise to read it upright.
//
// Commands: IN; then per layer SP<pen>; per stroke PU to its start and PD through
// its points (points that round to the same plotter unit are sent once; a dot is
// PD at its own position), and PU;SP0; at the end (pen back in the carousel).
#include <cmath>
#include <string>

#include "hatch/output/write.h"
#include "output_common.h"

namespace hatch {
namespace {

constexpr double kUnitsPerMm = 40.0;

struct PlotterPoint {
  long long x, y;
  bool operator==(const PlotterPoint& o) const { return x == o.x && y == o.y; }
};

void appendPoint(std::string& out, const PlotterPoint& p) {
  out += std::to_string(p.x);
  out += ',';
  out += std::to_string(p.y);
}

// Drawing point -> plotter units (the mapping above).
struct PlotterAxes {
  double unitsPerDrawingUnit, height;
  bool portrait;
  PlotterPoint operator()(const Vec2& q) const {
    if (portrait) return {std::llround(q.y() * unitsPerDrawingUnit), std::llround(q.x() * unitsPerDrawingUnit)};
    return {std::llround(q.x() * unitsPerDrawingUnit), std::llround((height - q.y()) * unitsPerDrawingUnit)};
  }
};

void appendStroke(std::string& out, const Stroke& s, const PlotterAxes& toPlotter) {
  PlotterPoint last = toPlotter(s.points.front());
  out += "PU";
  appendPoint(out, last);
  out += ";PD";
  size_t sent = 0;
  for (size_t i = 1; i < s.points.size(); ++i) {
    const PlotterPoint p = toPlotter(s.points[i]);
    if (p == last) continue;
    if (sent++ > 0) out += ',';
    appendPoint(out, p);
    last = p;
  }
  if (sent == 0) appendPoint(out, last);  // a dot: pen down where it is
  out += ";\n";
}

}  // namespace

std::string hpglString(const Drawing& drawing) {
  detail::checkPage(drawing);
  const PlotterAxes axes{inchesPerUnit(drawing.unit) * 25.4 * kUnitsPerMm, drawing.height,
                         drawing.height > drawing.width};
  std::string out = "IN;\n";
  for (const Layer& layer : drawing.layers) {
    out += "SP" + std::to_string(layer.pen) + ";\n";
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      detail::checkStroke(s, layer);
      appendStroke(out, s, axes);
    }
  }
  out += "PU;SP0;\n";
  return out;
}

}  // namespace hatch
