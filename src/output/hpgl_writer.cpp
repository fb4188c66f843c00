// HPGL for older pen plotters (HP 7475A and its kin), from the same ordered
// strokes as the SVG.
//
// Coordinates: plotter units of 0.025 mm (40 per mm), integers. The HP 7475A puts
// its origin at the lower-left corner of the paper with X along the bottom edge and
// Y upward, so a drawing point (x, y) in mm (y down from the top-left corner) goes
// to X = round(40 x), Y = round(40 (H - y)) with H the page height: the page keeps
// its orientation and its lower-left corner lands on the plotter's origin. (An A4
// or letter page is loaded landscape on a 7475A: give hatch a landscape page.)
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

void appendStroke(std::string& out, const Stroke& s, double unitsPerDrawingUnit, double height) {
  auto toPlotter = [&](const Vec2& q) {
    return PlotterPoint{std::llround(q.x() * unitsPerDrawingUnit),
                        std::llround((height - q.y()) * unitsPerDrawingUnit)};
  };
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
  const double unitsPerDrawingUnit = inchesPerUnit(drawing.unit) * 25.4 * kUnitsPerMm;
  std::string out = "IN;\n";
  for (const Layer& layer : drawing.layers) {
    out += "SP" + std::to_string(layer.pen) + ";\n";
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      detail::checkStroke(s, layer);
      appendStroke(out, s, unitsPerDrawingUnit, drawing.height);
    }
  }
  out += "PU;SP0;\n";
  return out;
}

}  // namespace hatch
