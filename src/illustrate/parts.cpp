// Pens by model part: strokes cut where the surface under them changes part.
#include "hatch/illustrate/parts.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hatch {
namespace {

constexpr int kSearchPixels = 3;  // how far off the surface a stroke point still finds its part

// The part of the triangle under drawing point q, or of the nearest covered pixel
// within kSearchPixels (ties: the first in row-major order); -1 if none.
int partAt(const Vec2& q, const TriangleSoup& soup, const DepthBuffer& depth) {
  const int t = depth.triangleAt(q.x(), q.y());
  if (t >= 0) return soup.triangleParts[static_cast<size_t>(t)];
  const int i0 = static_cast<int>(std::floor(q.x() * depth.pixelsPerUnit()));
  const int j0 = static_cast<int>(std::floor(q.y() * depth.pixelsPerUnit()));
  int best = -1, bestDistance = kSearchPixels * kSearchPixels + 1;
  for (int dj = -kSearchPixels; dj <= kSearchPixels; ++dj)
    for (int di = -kSearchPixels; di <= kSearchPixels; ++di) {
      const int i = i0 + di, j = j0 + dj, d = di * di + dj * dj;
      if (i < 0 || j < 0 || i >= depth.cols() || j >= depth.rows() || d >= bestDistance) continue;
      const int pt = depth.pixelTriangle(i, j);
      if (pt < 0) continue;
      best = soup.triangleParts[static_cast<size_t>(pt)];
      bestDistance = d;
    }
  return best;
}

// The part of every point of `s`: looked up, unknown ones from their neighbours along
// the stroke (the previous known, else the next), all unknown: part 0.
std::vector<int> pointParts(const Stroke& s, const TriangleSoup& soup, const DepthBuffer& depth) {
  std::vector<int> part(s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i) part[i] = partAt(s.points[i], soup, depth);
  int last = -1;
  for (int& p : part) last = p = p >= 0 ? p : last;
  int next = 0;
  for (size_t i = part.size(); i-- > 0;) next = part[i] = part[i] >= 0 ? part[i] : next;
  return part;
}

struct Run {
  size_t begin, end;  // points [begin, end)
  double length;      // arc length over the run's points and the half segments beside it
};

std::vector<Run> runsOf(const std::vector<int>& part, const std::vector<Vec2>& points) {
  std::vector<Run> runs;
  for (size_t i = 0; i < part.size(); ++i) {
    if (i == 0 || part[i] != part[i - 1]) runs.push_back({i, i, 0.0});
    runs.back().end = i + 1;
    if (i > 0) {
      const double half = 0.5 * (points[i] - points[i - 1]).norm();
      runs.back().length += half;
      if (part[i] == part[i - 1]) runs.back().length += half;
      else runs[runs.size() - 2].length += half;
    }
  }
  return runs;
}

// Runs shorter than minRun take the part of the longer run beside them (one pass,
// shortest first so that a flicker between two long runs goes away whole).
void absorbShortRuns(std::vector<int>& part, const std::vector<Vec2>& points, double minRun) {
  std::vector<Run> runs = runsOf(part, points);
  if (runs.size() < 2) return;
  std::vector<size_t> order(runs.size());
  for (size_t r = 0; r < runs.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return runs[a].length < runs[b].length; });
  for (size_t r : order) {
    if (runs[r].length >= minRun) break;
    const double before = r > 0 ? runs[r - 1].length : -1, after = r + 1 < runs.size() ? runs[r + 1].length : -1;
    const size_t from = before >= after ? runs[r - 1].begin : runs[r + 1].begin;
    for (size_t i = runs[r].begin; i < runs[r].end; ++i) part[i] = part[from];
  }
}

// Cuts `s` where its part changes and appends each piece to out[part].
void cutByPart(const Stroke& s, const std::vector<int>& part, std::vector<std::vector<Stroke>>& out) {
  const bool widths = s.widths.size() == s.points.size();
  Stroke piece;
  for (size_t i = 0; i < s.points.size(); ++i) {
    if (i > 0 && part[i] != part[i - 1]) {
      const Vec2 mid = 0.5 * (s.points[i - 1] + s.points[i]);
      const double w = widths ? 0.5 * (s.widths[i - 1] + s.widths[i]) : 0.0;
      piece.points.push_back(mid);
      if (widths) piece.widths.push_back(w);
      out[static_cast<size_t>(part[i - 1])].push_back(std::move(piece));
      piece = Stroke{{mid}, widths ? std::vector<double>{w} : std::vector<double>{}};
    }
    piece.points.push_back(s.points[i]);
    if (widths) piece.widths.push_back(s.widths[i]);
  }
  if (piece.points.size() >= 2) out[static_cast<size_t>(part.back())].push_back(std::move(piece));
}

// Relative luminance (Rec. 709 weights) of a linear-ish RGB.
double luminance(const Vec3& c) { return 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z(); }

}  // namespace

std::string partLabel(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (c < '0' || c > '9') {
      out += c;
      continue;
    }
    out += "\xEF\xBC";  // U+FF10 + digit, UTF-8 EF BC 90..99
    out += static_cast<char>(0x90 + (c - '0'));
  }
  return out;
}

Vec3 partColor(const MeshPart& part, size_t index, size_t count) {
  static const Vec3 kPalette[] = {{0.00, 0.25, 0.80}, {0.80, 0.10, 0.10}, {0.05, 0.50, 0.10}, {0.60, 0.20, 0.70},
                                  {0.85, 0.45, 0.00}, {0.00, 0.55, 0.60}, {0.50, 0.30, 0.10}, {0.85, 0.20, 0.55}};
  if (!part.hasColor) return count <= 1 ? Vec3::Zero() : kPalette[index % std::size(kPalette)];
  const double l = luminance(part.color);
  return l > 0.6 ? Vec3(part.color * (0.6 / l)) : part.color;
}

std::vector<Layer> layersByPart(Illustration ill, const TriangleSoup& soup, const DepthBuffer& depth, double minRun) {
  const size_t n = soup.parts.size();
  std::vector<Layer> out;
  for (Layer* source : {&ill.hatch, &ill.cross, &ill.silhouette}) {
    std::vector<std::vector<Stroke>> byPart(n);
    for (const Stroke& s : source->strokes) {
      if (s.points.size() < 2) continue;
      std::vector<int> part = pointParts(s, soup, depth);
      absorbShortRuns(part, s.points, minRun);
      cutByPart(s, part, byPart);
    }
    for (size_t k = 0; k < n; ++k) {
      Layer layer = makeLayer(source->role, source->width);
      layer.pen = source->pen + 3 * static_cast<int>(k);
      layer.name = source->name + " " + partLabel(soup.parts[k].name);
      layer.color = partColor(soup.parts[k], k, n);
      layer.strokes = std::move(byPart[k]);
      out.push_back(std::move(layer));
    }
  }
  // In pen order: hatch, cross, silhouette of part 0, then of part 1, ...
  std::stable_sort(out.begin(), out.end(), [](const Layer& a, const Layer& b) { return a.pen < b.pen; });
  return out;
}

}  // namespace hatch
