#pragma once
// Internal to the SVG reader: affine maps, number lists, transform lists and path
// data, flattened into polylines on the page (mm).

#include <string>
#include <string_view>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

// x' = a x + c y + e, y' = b x + d y + f (the SVG matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(const Vec2& p) const { return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f}; }
  Affine operator*(const Affine& o) const {  // this after o
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
            a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  double scale() const;  // sqrt(|det|): how much the map scales lengths on average
};

// Polylines of one element, in page mm.
using Polylines = std::vector<std::vector<Vec2>>;

// Thrown as std::invalid_argument by the parsers below; the reader adds the file.
// Separated by white space and/or one comma; SVG number syntax ("1.5.5" is 1.5 .5).
std::vector<double> parseNumberList(std::string_view text);
// A transform attribute: matrix, translate, scale, rotate (with centre), skewX, skewY.
Affine parseTransform(std::string_view text);
// Path data (SVG 1.1 section 8.3): subpaths as polylines through `m`, curves and arcs
// flattened into pieces of at most about `stepMm` on the page.
void parsePathData(std::string_view d, const Affine& m, double stepMm, Polylines& out);
// The points of an ellipse (centre, radii in user units) through `m`, closed.
std::vector<Vec2> ellipsePoints(const Vec2& centre, double rx, double ry, const Affine& m, double stepMm);

}  // namespace hatch::detail
