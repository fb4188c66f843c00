// Stroke emission shared by the paper and lines styles: tapering and thick passes.
#include "strokes.h"

#include <algorithm>
#include <cmath>

#include "hatch/illustrate/cast_shadow.h"

namespace hatch::detail {

Tone IllustrationContext::tone(const Vec3& p, const Vec3& normal) const {
  const Tone t = toneAt(p, normal, camera, params);
  return shadows ? withCastShadow(t, p, *shadows, params) : t;
}

std::vector<Vec2> offsetPolyline(const std::vector<Vec2>& points, double offset) {
  const size_t n = points.size();
  std::vector<Vec2> out(points);
  if (n < 2 || offset == 0.0) return out;
  auto normalOf = [&](size_t a, size_t b) {
    Vec2 d = points[b] - points[a];
    const double len = d.norm();
    return len > 0.0 ? Vec2(-d.y() / len, d.x() / len) : Vec2(0.0, 0.0);
  };
  for (size_t i = 0; i < n; ++i) {
    Vec2 nrm = Vec2::Zero();
    if (i > 0) nrm += normalOf(i - 1, i);
    if (i + 1 < n) nrm += normalOf(i, i + 1);
    const double len = nrm.norm();
    if (len > 1e-12) out[i] += offset * nrm / len;
  }
  return out;
}

std::vector<double> taperedWidths(const std::vector<Vec2>& points, double w, const IllustrationParams& p) {
  const size_t n = points.size();
  std::vector<double> arc(n, 0.0), widths(n, w);
  for (size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
  const double taper = kTaperLengthMm * p.unitsPerMm;
  if (!(taper > 0.0)) return widths;
  for (size_t i = 0; i < n; ++i) {
    const double t = std::clamp(std::min(arc[i], arc[n - 1] - arc[i]) / taper, 0.0, 1.0);
    widths[i] = w * (kTaperMin + (1.0 - kTaperMin) * t * t * (3.0 - 2.0 * t));
  }
  return widths;
}

void emitStroke(Layer& layer, const std::vector<Vec2>& points, bool thick, bool taper,
                const IllustrationParams& params) {
  if (points.size() < 2) return;
  const double pen = params.penWidth * params.unitsPerMm;
  const double wide = params.silhouetteWidth * params.unitsPerMm;
  const int passes = thick ? std::max(1, params.silhouettePasses) : 1;
  if (!thick || passes == 1) {
    const double w = thick ? std::max(wide, pen) : pen;
    Stroke s;
    s.points = points;
    if (taper) s.widths = taperedWidths(points, w, params);
    else if (thick) s.widths.assign(points.size(), w);
    layer.strokes.push_back(std::move(s));
    return;
  }
  // Passes of pen width whose union spans the thick width.
  const double spread = std::max(0.0, wide - pen);
  for (int k = 0; k < passes; ++k) {
    const double offset = spread * (static_cast<double>(k) / (passes - 1) - 0.5);
    Stroke s;
    s.points = offsetPolyline(points, offset);
    if (taper) s.widths = taperedWidths(s.points, pen, params);
    layer.strokes.push_back(std::move(s));
  }
}

}  // namespace hatch::detail
